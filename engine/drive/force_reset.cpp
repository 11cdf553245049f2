#include "engine/drive/force_reset.hpp"

#include "engine/core/scene.hpp"

namespace mdsph {

void ForceReset::step(Scene& scene) {
  auto& f = scene.particles.f();
  const std::size_t n = f.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) f[i].setZero();
}

}  // namespace mdsph
