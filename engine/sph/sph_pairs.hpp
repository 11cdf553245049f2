// Kernel values of a step, computed once and shared: SPHDensity, SPHStress and SPHForce each need
// W and grad W for every neighbour pair closer than the kernel support 2h. pair_cache() computes
// them, per neighbour-list entry, on the first call after the particles moved (the pipeline
// bumps Scene::position_version after every engine that writes positions) or the list was
// rebuilt, and returns the stored ones otherwise; so a coupled step takes each pair's square
// root and kernel polynomials once, not once per engine. The separation x_ij and r² are not
// stored: the pair loop recomputes them from the positions (three subtractions, cheaper to redo
// than to reload). The values are those the engines computed themselves before (the same
// expressions on the same operands), so results do not change.
#pragma once

#include "engine/core/scene.hpp"
#include "engine/sph/sph_kernel.hpp"

namespace mdsph::sph {

const Scene::SPHPairs& pair_cache(Scene& scene, const KernelTable& k);

}  // namespace mdsph::sph
