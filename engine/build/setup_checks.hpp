// Checks of a built scene before it runs (exit status 2 on failure, ConfigError): the particle
// cap of the builders, and the initial positions (inside the box along its non-periodic axes,
// no two atoms on top of each other after wrapping into the periodic box).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "engine/core/scene.hpp"

namespace mdsph {

// The most particles a scene may hold (lattice builders check it before allocating).
inline constexpr double kMaxParticles = 5e7;

// Two MD atoms closer than this (Å), after wrapping into the periodic box, are refused: LJ
// forces at such a distance are ~1e7 eV/Å and the run blows up at once.
inline constexpr double kMinAtomSeparation = 0.5;

// ConfigError when adding `added` particles (a double, so that absurd counts do not overflow)
// to the scene would exceed kMaxParticles. `what` names the builder call ("fcc: cells = ...").
void check_particle_cap(const Scene& scene, double added, const std::string& what);

// `origin(id)` names the scene call that created particle `id` ("fcc{} at scene.lua:12"), or "".
using ParticleOrigin = std::function<std::string(std::int64_t)>;

// Every particle inside [lo, hi] along the box's non-periodic axes; no two MD atoms closer than
// kMinAtomSeparation (minimum image along periodic axes). ConfigError naming the particle ids,
// positions, the box and where they were created.
void check_initial_positions(const Scene& scene, const ParticleOrigin& origin);

}  // namespace mdsph
