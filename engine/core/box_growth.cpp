#include "engine/core/box_growth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/core/scene.hpp"
#include "engine/neighbor/thread_range.hpp"

namespace mdsph {

namespace {

// The lowest and highest coordinate along each axis, with the particles that hold them.
struct Extent {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  std::array<std::size_t, 3> at_lo{0, 0, 0}, at_hi{0, 0, 0};
};

Extent combine(const Extent& a, const Extent& b) {
  Extent c = a;
  for (int k = 0; k < 3; ++k) {
    if (b.lo[k] < c.lo[k]) c.lo[k] = b.lo[k], c.at_lo[k] = b.at_lo[k];
    if (b.hi[k] > c.hi[k]) c.hi[k] = b.hi[k], c.at_hi[k] = b.at_hi[k];
  }
  return c;
}

}  // namespace

std::string grow_box(Scene& scene) {
  Box& box = scene.box;
  const auto& x = scene.particles.x();
  const Extent e = parallel_reduce(
      x.size(), omp_get_max_threads(), Extent{},
      [&](std::size_t i) {
        Extent one;
        one.lo = one.hi = x[i];
        one.at_lo = one.at_hi = {i, i, i};
        return one;
      },
      combine);
  std::ostringstream msg;
  msg.precision(6);
  const char* axis = "xyz";
  for (int k = 0; k < 3; ++k) {
    if (!box.grows[k] || box.periodic[k]) continue;
    const bool below = e.lo[k]<box.lo[k], above = e.hi[k]> box.hi[k];
    if (!below && !above) continue;
    const double pad = std::max(1.0, 0.05 * (box.hi[k] - box.lo[k]));
    const std::size_t i = below ? e.at_lo[k] : e.at_hi[k];
    if (!msg.str().empty()) msg << "; ";
    msg << "step " << scene.step << ": particle id " << scene.particles.id()[i] << " at " << axis[k]
        << " = " << x[i][k] << " Å left the box (" << axis[k] << " " << box.lo[k] << " .. "
        << box.hi[k] << " Å)";
    if (below) box.lo[k] = e.lo[k] - pad;
    if (above) box.hi[k] = e.hi[k] + pad;
    msg << "; the box grows along " << axis[k] << " to " << box.lo[k] << " .. " << box.hi[k]
        << " Å (box{shrink_wrap})";
    ++scene.box_growths;
  }
  return msg.str();
}

}  // namespace mdsph
