#include "engine/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "engine/neighbor/thread_range.hpp"

namespace mdsph {

namespace {

int floor_div(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

bool lex_positive(const std::array<int, 3>& w) {
  for (int a = 0; a < 3; ++a)
    if (w[a] != 0) return w[a] > 0;
  return false;
}

}  // namespace

void NeighborList::rescale(const Box& box) {
  const Vec3 L = box.length();
  for (std::size_t k = 0; k < images.size(); ++k)
    for (int a = 0; a < 3; ++a) shift[k][a] = images[k][a] * L[a];
}

void cap_cell_grid(std::array<int, 3>& cells, std::size_t n) {
  const double cap = std::max(double(1 << 21), 16.0 * double(n));
  while (double(cells[0]) * cells[1] * cells[2] > cap) {
    const int a = int(std::max_element(cells.begin(), cells.end()) - cells.begin());
    cells[a] = std::max(1, cells[a] / 2);
  }
}

void NeighborList::build(const Box& box, std::vector<Vec3>& x, int threads) {
  const std::size_t n = x.size();
  const double rl = list_radius();
  const double rl2 = rl * rl;
  const Vec3 L = box.length();

  // Cell grid per axis. Periodic: the box, split into cells no smaller than rl where possible;
  // a box shorter than rl gets one cell and a stencil reaching several images. Non-periodic: the
  // extent of the particles; no images.
  std::array<int, 3> nc{}, reach{};
  Vec3 lo, cs, ext;
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) {
      for (auto& p : x) p = box.wrap(p);
      lo[a] = box.lo[a];
      nc[a] = static_cast<int>(std::clamp(std::floor(L[a] / rl), 1.0, 1024.0));
    } else {
      double mn = 0, mx = 0;
      if (n) {
        mn = mx = x[0][a];
        for (const auto& p : x) mn = std::min(mn, p[a]), mx = std::max(mx, p[a]);
      }
      lo[a] = mn;
      ext[a] = mx - mn;
      nc[a] = static_cast<int>(std::clamp(std::floor(ext[a] / rl), 1.0, 1024.0));
    }
  }
  cap_cell_grid(nc, n);
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) {
      cs[a] = L[a] / nc[a];
      reach[a] = static_cast<int>(std::ceil(rl / cs[a]));
    } else {
      cs[a] = std::max(ext[a] / nc[a], rl);
      reach[a] = 1;
    }
  }
  // Image table: every integer shift the stencil can produce, (0,0,0) first.
  images.assign(1, {0, 0, 0});
  std::array<int, 3> wmax{};
  for (int a = 0; a < 3; ++a) wmax[a] = box.periodic[a] ? (reach[a] + nc[a] - 1) / nc[a] + 1 : 0;
  auto image_index = [&](const std::array<int, 3>& w) {
    return ((w[0] + wmax[0]) * (2 * wmax[1] + 1) + (w[1] + wmax[1])) * (2 * wmax[2] + 1) +
           (w[2] + wmax[2]);
  };
  const int nimg = (2 * wmax[0] + 1) * (2 * wmax[1] + 1) * (2 * wmax[2] + 1);
  std::vector<int> image_of(nimg, -1);
  image_of[image_index({0, 0, 0})] = 0;
  for (int w0 = -wmax[0]; w0 <= wmax[0]; ++w0)
    for (int w1 = -wmax[1]; w1 <= wmax[1]; ++w1)
      for (int w2 = -wmax[2]; w2 <= wmax[2]; ++w2) {
        const std::array<int, 3> w{w0, w1, w2};
        if (image_of[image_index(w)] < 0) {
          image_of[image_index(w)] = static_cast<int>(images.size());
          images.push_back(w);
        }
      }
  shift.resize(images.size());
  for (std::size_t k = 0; k < images.size(); ++k)
    for (int a = 0; a < 3; ++a) shift[k][a] = images[k][a] * L[a];

  // Counting sort of particles into cells.
  const std::size_t ncell = std::size_t(nc[0]) * nc[1] * nc[2];
  std::vector<std::array<int, 3>> cell_of(n);
  std::vector<std::size_t> start(ncell + 1, 0);
  std::vector<std::int32_t> members(n);
  auto flat = [&](const std::array<int, 3>& c) {
    return (std::size_t(c[0]) * nc[1] + c[1]) * nc[2] + c[2];
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a)
      cell_of[i][a] =
          std::clamp(static_cast<int>(std::floor((x[i][a] - lo[a]) / cs[a])), 0, nc[a] - 1);
    ++start[flat(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[flat(cell_of[i])]++] = std::int32_t(i);
  }

  // Rows, built in parallel over contiguous ranges of i, then concatenated.
  threads = std::max(1, threads);
  const std::vector<int>* kinds = skip_sph_pairs_of;
  struct Entry {
    std::int32_t j, image;
  };
  std::vector<std::vector<Entry>> buf(threads);
  std::vector<std::size_t> count(n, 0);
  parallel_ranges(n, threads, [&](int t, std::size_t i0, std::size_t i1) {
    auto& out = buf[t];
    out.clear();
    for (std::size_t i = i0; i < i1; ++i) {
      const Vec3 xi = x[i];
      const auto ci = cell_of[i];
      const bool sph_i = kinds && (*kinds)[i] == 1;
      const std::size_t before = out.size();
      for (int d0 = -reach[0]; d0 <= reach[0]; ++d0)
        for (int d1 = -reach[1]; d1 <= reach[1]; ++d1)
          for (int d2 = -reach[2]; d2 <= reach[2]; ++d2) {
            const std::array<int, 3> d{d0, d1, d2};
            std::array<int, 3> tc{}, w{};
            bool skip = false;
            for (int a = 0; a < 3; ++a) {
              const int c = ci[a] + d[a];
              if (box.periodic[a]) {
                w[a] = floor_div(c, nc[a]);
                tc[a] = c - w[a] * nc[a];
              } else {
                if (c < 0 || c >= nc[a]) skip = true;
                tc[a] = c;
                w[a] = 0;
              }
            }
            if (skip) continue;
            const int img = image_of[image_index(w)];
            const Vec3& s = shift[img];
            const bool self_ok = lex_positive(w);
            const std::size_t cell = flat(tc);
            for (std::size_t k = start[cell]; k < start[cell + 1]; ++k) {
              const std::size_t j = std::size_t(members[k]);
              if (j < i || (j == i && !self_ok)) continue;
              if (sph_i && (*kinds)[j] == 1) continue;
              const Vec3 dx = xi - x[j] - s;
              if (dx.squaredNorm() < rl2) out.push_back({std::int32_t(j), std::int32_t(img)});
            }
          }
      // Unshifted partners first, each part ascending: the scatter to f[j] walks forwards.
      std::sort(out.begin() + std::ptrdiff_t(before), out.end(),
                [](const Entry& a, const Entry& b) {
                  return (a.image != 0) != (b.image != 0) ? a.image == 0 : a.j < b.j;
                });
      count[i] = out.size() - before;
    }
  });
  row.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) row[i + 1] = row[i] + count[i];
  partner.resize(row[n]);
  image.resize(row[n]);
  {
    std::size_t pos = 0;
    for (int t = 0; t < threads; ++t)
      for (const Entry& e : buf[t]) partner[pos] = e.j, image[pos++] = e.image;
  }
  shifted.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = row[i];
    while (k < row[i + 1] && image[k] == 0) ++k;
    shifted[i] = k;
  }
  x_at_build_ = x;
  ++builds_;
}

double NeighborList::mean_neighbors(const std::vector<Vec3>& x, double r) const {
  if (rows() == 0 || x.size() != rows()) return 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < rows(); ++i)
    for (std::size_t k = row[i]; k < row[i + 1]; ++k)
      if ((x[i] - x[std::size_t(partner[k])] - shift[std::size_t(image[k])]).squaredNorm() < r * r)
        ++count;
  return 2.0 * double(count) / double(rows());
}

bool NeighborList::needs_rebuild(const std::vector<Vec3>& x) const {
  if (builds_ == 0 || x.size() != x_at_build_.size()) return true;
  const double limit2 = 0.25 * skin * skin;
  const double worst = parallel_reduce(
      x.size(), omp_get_max_threads(), 0.0,
      [&](std::size_t i) { return (x[i] - x_at_build_[i]).squaredNorm(); },
      [](double a, double b) { return std::max(a, b); });
  return worst > limit2;
}

void NeighborList::persist(StateIO& io) {
  io.check("cutoff", cutoff, "the neighbour-list cutoff");
  io.check("skin", skin, "the neighbour-list skin");
  io("builds", builds_);
  io("x_at_build", x_at_build_);
  io("row", row);
  io("shifted", shifted);
  io("partner", partner);
  io("image", image);
  io("images", images);
  io("shift", shift);
}

}  // namespace mdsph
