#include "engine/drive/force_reset.hpp"
#include "engine/neighbor/thread_range.hpp"

#include "engine/core/scene.hpp"

namespace mdsph {

void ForceReset::step(Scene& scene) {
  auto& f = scene.particles.f();
  const std::size_t n = f.size();
  parallel_for(n, [&](std::size_t i) { f[i].setZero(); });
}

}  // namespace mdsph
