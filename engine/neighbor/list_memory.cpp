#include "engine/neighbor/list_memory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <unistd.h>

#include "engine/core/errors.hpp"
#include "engine/neighbor/neighbor_list.hpp"

namespace mdsph {

namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
constexpr double kPi = 3.14159265358979323846;
// NeighborList::build: an Entry {j, image} in a thread's buffer and partner + image in the list.
constexpr double kBytesPerPair = 8 + 8;
// cell_of (3 int), members (int32), count, row, shifted (size_t), x_at_build (Vec3).
constexpr double kBytesPerParticle = 12 + 4 + 8 + 8 + 8 + 24;
constexpr double kBytesPerCell = 8 + 8;         // start, fill
constexpr double kBytesPerImage = 4 + 12 + 24;  // image_of, images, shift

std::string gib(double bytes) {
  std::ostringstream os;
  os.precision(3);
  os << bytes / kGiB << " GiB";
  return os.str();
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// v rounded down to 3 significant digits: a cutoff said to fit does fit.
double round_down(double v) {
  if (!(v > 0)) return v;
  const double scale = std::pow(10.0, std::floor(std::log10(v)) - 2);
  return std::floor(v / scale) * scale;
}

}  // namespace

ListEstimate estimate_list(const Box& box, const std::vector<Vec3>& x, double radius) {
  ListEstimate e;
  const double n = double(x.size());
  const double rl = std::max(radius, 1e-300);
  const Vec3 L = box.length();
  double depth = 1;  // product over the axes of the length the density is taken over
  double images = 1;
  std::array<int, 3> nc{};
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) {
      nc[a] = int(std::clamp(std::floor(L[a] / rl), 1.0, 1024.0));
      depth *= L[a];
    } else {
      double mn = 0, mx = 0;
      if (!x.empty()) {
        mn = mx = x[0][a];
        for (const auto& p : x) mn = std::min(mn, p[a]), mx = std::max(mx, p[a]);
      }
      nc[a] = int(std::clamp(std::floor((mx - mn) / rl), 1.0, 1024.0));
      depth *= std::max(mx - mn, 2 * rl);
    }
  }
  cap_cell_grid(nc, x.size());  // build()'s grid
  for (int a = 0; a < 3; ++a) {
    e.cells[a] = nc[a];
    if (!box.periodic[a]) continue;
    const double reach = std::ceil(rl / (L[a] / e.cells[a]));
    images *= 2 * (std::floor((reach + e.cells[a] - 1) / e.cells[a]) + 1) + 1;
  }
  const double ncell = e.cells[0] * e.cells[1] * e.cells[2];
  e.cell_bytes = (ncell + 1) * kBytesPerCell;
  e.images = images;
  e.image_bytes = images * kBytesPerImage;
  e.neighbours = n > 0 ? n * (4.0 / 3.0 * kPi * rl * rl * rl) / depth : 0.0;
  e.pairs = 0.5 * n * e.neighbours;
  e.pair_bytes = e.pairs * kBytesPerPair;
  e.particle_bytes = n * kBytesPerParticle;
  return e;
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 0.0;
}

void check_list_memory(const Box& box, const std::vector<Vec3>& x, double cutoff, double skin,
                       const std::string& cutoff_source, const std::string& cutoff_origin,
                       double limit_bytes) {
  if (!(limit_bytes > 0)) return;
  const double rl = cutoff + skin;
  const ListEstimate e = estimate_list(box, x, rl);
  if (e.total() <= limit_bytes) return;
  const Vec3 L = box.length();
  std::ostringstream msg;
  msg.precision(4);
  msg << "the neighbour list would need about " << gib(e.total()) << ", more than this machine's "
      << gib(limit_bytes) << " of physical memory: " << x.size() << " particles, list radius "
      << num(rl) << " Å (cutoff " << num(cutoff) << " Å + skin " << num(skin) << " Å), box "
      << num(L[0]) << " x " << num(L[1]) << " x " << num(L[2]) << " Å; pairs ≈ " << num(e.pairs)
      << " (" << num(e.neighbours) << " neighbours per particle) x " << kBytesPerPair
      << " bytes = " << gib(e.pair_bytes) << ", cell grid " << e.cells[0] << " x " << e.cells[1]
      << " x " << e.cells[2] << " = " << gib(e.cell_bytes) << ", periodic image tables "
      << num(e.images) << " entries = " << gib(e.image_bytes);
  const bool grid = e.cell_bytes >= e.pair_bytes + e.image_bytes;
  if (grid) {
    // build(): one cell per list radius along each axis, at most 1024, and at most
    // max(2^21, 16 n) cells in all (cap_cell_grid).
    msg << "; the box is too large: the cell grid has one cell per list radius (" << num(rl)
        << " Å) along each axis, at most 1024 and at most 16 per particle in all; give a "
           "smaller box";
    throw ConfigError(msg.str());
  }
  // The largest radius that fits (the estimate grows with the radius), by bisection.
  double lo = 0, hi = rl;
  for (int k = 0; k < 200 && hi - lo > 1e-6 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (estimate_list(box, x, mid).total() <= limit_bytes ? lo : hi) = mid;
  }
  msg << "; the pairs grow with the radius cubed: ";
  if (lo > skin)
    msg << "a cutoff of at most about " << num(round_down(lo - skin)) << " Å (with skin "
        << num(skin) << " Å) would fit";
  else
    msg << "no cutoff would fit with these particles (list radius at most " << num(lo) << " Å)";
  throw ConfigError(
      cutoff_source.empty() ? msg.str() : cutoff_source + " = " + num(cutoff) + " Å: " + msg.str(),
      cutoff_origin);
}

}  // namespace mdsph
