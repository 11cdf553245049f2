// The pair traversals, kept apart from pair physics: engines supply only a small kernel. Every
// loop over particle pairs goes through one of these, and every parallel one splits its work with
// thread_range (thread_range.hpp).
//
// Pairs of the neighbour list (its rows are the particles it was built for; a partner may be any
// particle the position array holds, a halo copy included):
//   for_each_list_entry(list, body)               body(k, i, j) for every entry k, serial, no
//                                                 distance test (candidate and reference lists)
//   for_each_listed_pair(list, x, rc2, t, body)   body(thread, k, i, j, dx, r2) for entries with
//                                                 r2 < rc2, dx = x_i - (x_j + shift), parallel
//   for_each_pair(list, x, rc2, t, body)          the same without k
//   central_pair_forces(...)                      central pair potentials, Newton's third law
// Explicit pair lists (pair_list.hpp: TLSPH's reference pairs, BridgeForce's MD-SPH pairs):
//   for_each_pair_in(pairs, threads, body)        body(thread, p, i, j), parallel
//   for_each_pair_in(pairs, body)                 body(p, i, j), serial, in list order
// Rows or pairs are split over OpenMP threads in contiguous ranges. A body that scatters to
// particle j (Newton's third law) must write through a ScatterBuffer, which gives each thread
// beyond the first a private copy and sums them after.
#pragma once

#include <algorithm>
#include <type_traits>
#include <vector>

#include "engine/neighbor/neighbor_list.hpp"
#include "engine/neighbor/pair_list.hpp"
#include "engine/neighbor/thread_range.hpp"

namespace mdsph {

template <class Body>
void for_each_list_entry(const NeighborList& list, Body&& body) {
  const std::size_t n = list.rows();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = list.row[i]; k < list.row[i + 1]; ++k)
      body(k, i, std::size_t(list.partner[k]));
}

// The list entry k of each pair is passed for engines that keep per-pair data (SPHForce's pair
// forces for TorqueScaling); for_each_pair is written on it.
template <class Body>
void for_each_listed_pair(const NeighborList& list, const std::vector<Vec3>& x, double rc2,
                          int threads, Body&& body) {
  const std::size_t n = list.rows();
  const std::int32_t* partner = list.partner.data();
  const std::int32_t* image = list.image.data();
  const std::size_t* row = list.row.data();
  const Vec3* shift = list.shift.data();
  parallel_row_ranges(row, n, threads, [&](int t, std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) {
      const Vec3 xi = x[i];
      for (std::size_t k = row[i]; k < row[i + 1]; ++k) {
        const std::size_t j = std::size_t(partner[k]);
        const Vec3 dx = xi - x[j] - shift[image[k]];
        const double r2 = dx.squaredNorm();
        if (r2 < rc2) body(t, k, i, j, dx, r2);
      }
    }
  });
}

template <class Body>
void for_each_pair(const NeighborList& list, const std::vector<Vec3>& x, double rc2, int threads,
                   Body&& body) {
  for_each_listed_pair(list, x, rc2, threads,
                       [&](int t, std::size_t, std::size_t i, std::size_t j, const Vec3& dx,
                           double r2) { body(t, i, j, dx, r2); });
}

// Per-thread accumulation into a particle array. Thread 0 writes into the target directly; each
// further thread gets a private zeroed copy, summed into the target in thread order by reduce()
// (so a result depends on the thread count, never on timing). Engines keep a ScatterScratch as a
// member and pass it in: the copies are then allocated once, not at every step.
template <class T>
using ScatterScratch = std::vector<std::vector<T>>;

// Pass kZeroTarget to start from a zeroed target (zeroed together with the copies, in parallel).
enum ScatterStart { kKeepTarget, kZeroTarget };

template <class T>
class ScatterBuffer {
 public:
  ScatterBuffer(std::vector<T>& target, int threads, ScatterScratch<T>& scratch,
                ScatterStart start = kKeepTarget)
      : target_(target), extra_(scratch), count_(std::size_t(std::max(threads, 1) - 1)) {
    if (extra_.size() < count_) extra_.resize(count_);
    const std::size_t n = target.size();
    for (std::size_t e = 0; e < count_; ++e) extra_[e].resize(n);
    const bool zero_target = start == kZeroTarget;
    if (count_ > 0 || zero_target)
      parallel_for(n, int(count_) + 1, [&](std::size_t i) {
        if (zero_target) target_[i] = zero();
        for (std::size_t e = 0; e < count_; ++e) extra_[e][i] = zero();
      });
  }
  // With copies of its own (allocated at each construction; for code that runs once).
  ScatterBuffer(std::vector<T>& target, int threads) : ScatterBuffer(target, threads, own_) {}
  ScatterBuffer(const ScatterBuffer&) = delete;
  ScatterBuffer& operator=(const ScatterBuffer&) = delete;
  T* for_thread(int t) { return t == 0 ? target_.data() : extra_[std::size_t(t) - 1].data(); }
  void reduce() {
    if (count_ == 0) return;
    parallel_for(target_.size(), int(count_) + 1, [&](std::size_t i) {
      for (std::size_t e = 0; e < count_; ++e) target_[i] += extra_[e][i];
    });
  }

 private:
  static T zero() {
    if constexpr (std::is_arithmetic_v<T>)
      return T(0);
    else
      return T::Zero();
  }
  ScatterScratch<T> own_;  // constructed before the members below
  std::vector<T>& target_;
  ScatterScratch<T>& extra_;
  std::size_t count_;
};

// Central pair forces f_ij = fpair(i, j, r2) * dx with Newton's third law, the common case of
// pair potentials. The force on i is kept in registers over its row; `extra(t, i, j, dx, r2, fp)`
// adds optional per-pair outputs (energy, virial) and is empty when none is asked for.
// Pass as `extra` when a pair loop needs no per-pair outputs.
struct NoExtra {
  void operator()(int, std::size_t, std::size_t, const Vec3&, double, double) const {}
};

template <class Fpair, class Extra>
void central_pair_forces(const NeighborList& list, const std::vector<Vec3>& x, double rc2,
                         int threads, ScatterBuffer<Vec3>& force, Fpair&& fpair, Extra&& extra) {
  const std::size_t n = list.rows();
  const std::int32_t* partner = list.partner.data();
  const std::int32_t* image = list.image.data();
  const std::size_t* row = list.row.data();
  const std::size_t* shifted = list.shifted.data();
  const Vec3* shift = list.shift.data();
  const Vec3* xp = x.data();
  parallel_row_ranges(row, n, threads, [&](int t, std::size_t i0, std::size_t i1) {
    Vec3* f = force.for_thread(t);
    for (std::size_t i = i0; i < i1; ++i) {
      double fx = 0, fy = 0, fz = 0;
      auto pair = [&](std::size_t j, double dx, double dy, double dz) {
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= rc2) return;
        const double fp = fpair(i, j, r2);
        fx += fp * dx;
        fy += fp * dy;
        fz += fp * dz;
        f[j][0] -= fp * dx;
        f[j][1] -= fp * dy;
        f[j][2] -= fp * dz;
        if constexpr (!std::is_same_v<std::decay_t<Extra>, NoExtra>)
          extra(t, i, j, Vec3(dx, dy, dz), r2, fp);
      };
      const double xi = xp[i][0], yi = xp[i][1], zi = xp[i][2];
      // Unshifted partners (almost all pairs in a large box), then partners seen through a
      // periodic image.
      for (std::size_t k = row[i]; k < shifted[i]; ++k) {
        const std::size_t j = std::size_t(partner[k]);
        pair(j, xi - xp[j][0], yi - xp[j][1], zi - xp[j][2]);
      }
      for (std::size_t k = shifted[i]; k < row[i + 1]; ++k) {
        const std::size_t j = std::size_t(partner[k]);
        const Vec3& s = shift[image[k]];
        pair(j, xi - xp[j][0] - s[0], yi - xp[j][1] - s[1], zi - xp[j][2] - s[2]);
      }
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
    }
  });
}

template <class Body>
void for_each_pair_in(const PairList& pairs, int threads, Body&& body) {
  const std::int32_t* pi = pairs.i.data();
  const std::int32_t* pj = pairs.j.data();
  parallel_ranges(pairs.size(), threads, [&](int t, std::size_t p0, std::size_t p1) {
    for (std::size_t p = p0; p < p1; ++p) body(t, p, std::size_t(pi[p]), std::size_t(pj[p]));
  });
}

template <class Body>
void for_each_pair_in(const PairList& pairs, Body&& body) {
  const std::size_t n = pairs.size();
  for (std::size_t p = 0; p < n; ++p) body(p, std::size_t(pairs.i[p]), std::size_t(pairs.j[p]));
}

}  // namespace mdsph
