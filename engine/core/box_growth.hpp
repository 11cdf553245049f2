// Shrink-wrapped box axes (LAMMPS boundary `m`): along an axis marked in Box::grows, the box
// follows the particles outward instead of stopping the run when one leaves it. It never becomes
// smaller than the box the scene set. The pipeline calls grow_box after every engine that moves
// particles, so the watchdog's box check sees every particle inside.
#pragma once

#include <string>

namespace mdsph {

struct Scene;

// Grows scene.box along its `grows` axes to hold every particle, with a pad of 5 % of the box
// length (at least 1 Å) beyond the outermost one, so that a particle flying off grows the box
// every few hundred steps, not every step. Returns a message for the log ("step N: particle
// id I at y = ... Å left the box ...; the box grows along y to lo .. hi Å") or "" when the box
// already held every particle. Counts the growths in scene.box_growths.
std::string grow_box(Scene& scene);

}  // namespace mdsph
