#include "engine/neighbor/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mdsph {

namespace {

// Spread the low 21 bits of v so that bit k lands at bit 3k.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffffu;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

}  // namespace

std::uint64_t morton_key(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return spread3(a) << 2 | spread3(b) << 1 | spread3(c);
}

std::vector<std::size_t> morton_order(const Box& box, const std::vector<Vec3>& x) {
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  if (n == 0) return order;
  // Extent per axis: the box where periodic, else the particles' bounding box.
  Vec3 lo = box.lo, hi = box.hi;
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) continue;
    lo[a] = hi[a] = x[0][a];
    for (const auto& p : x) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  constexpr double kLevels = double(1u << 21);
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double scale = kLevels / extent;
  auto cell = [&](double v) {
    const double c = std::floor(v * scale);
    return static_cast<std::uint32_t>(std::clamp(c, 0.0, kLevels - 1.0));
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = box.wrap(x[i]) - lo;
    keyed[i] = {morton_key(cell(d[0]), cell(d[1]), cell(d[2])), i};
  }
  std::sort(keyed.begin(), keyed.end());  // (key, index): ties in index order, i.e. stable
  for (std::size_t k = 0; k < n; ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace mdsph
