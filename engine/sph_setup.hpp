// Set-up shared by the SPH engines: the scene's SPH settings must exist; the kernel they define;
// the neighbour cutoff raised to the kernel support.
#pragma once

#include <algorithm>
#include <string>

#include "engine/errors.hpp"
#include "engine/scene.hpp"
#include "engine/sph_kernel.hpp"

namespace mdsph::sph {

inline Kernel scene_kernel(Scene& scene, const std::string& engine) {
  if (!scene.sph.defined)
    throw ConfigError(engine + " needs the SPH settings: call sph{ spacing = ..., rho0 = ... }");
  KernelType type{};
  if (!kernel_from_name(scene.sph.kernel, type))
    throw ConfigError(engine + ": unknown kernel '" + scene.sph.kernel + "'");
  const Kernel k{type, scene.sph.h};
  scene.neighbors.cutoff = std::max(scene.neighbors.cutoff, k.support());
  return k;
}

}  // namespace mdsph::sph
