// Explicit pair lists: pairs (i, j), each listed once, in the order they were added, with the
// per-pair data of their owner in parallel arrays. The traversals over them are in pair_loop.hpp.
// Indices are particle indices; nothing assumes that i or j is owned by this process (a halo
// particle may be either partner), only that both index the arrays the traversal body reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/tensor.hpp"

namespace mdsph {

struct PairList {
  std::vector<std::int32_t> i, j;

  std::size_t size() const { return i.size(); }
  bool empty() const { return i.empty(); }
  void clear() { i.clear(), j.clear(); }
  void add(std::size_t a, std::size_t b) {
    i.push_back(std::int32_t(a));
    j.push_back(std::int32_t(b));
  }
};

// Pairs taken from a NeighborList: the partner of i is x_j + shift[image].
struct ImagePairs : PairList {
  std::vector<std::int32_t> image;

  void clear() { PairList::clear(), image.clear(); }
  void add(std::size_t a, std::size_t b, std::int32_t img) {
    PairList::add(a, b);
    image.push_back(img);
  }
  // x_i - x_j - shift[image] of pair p (Å).
  Vec3 separation(std::size_t p, const std::vector<Vec3>& x, const Vec3* shift) const {
    return x[std::size_t(i[p])] - x[std::size_t(j[p])] - shift[image[p]];
  }
};

// Pairs with their separation x_i - x_j (Å) and its square, fixed when the pair was added (the
// MD-SPH pairs of BridgeForce within reach at one step).
struct SeparatedPairs : PairList {
  std::vector<Vec3> dx;
  std::vector<double> r2;

  void clear() { PairList::clear(), dx.clear(), r2.clear(); }
  void add(std::size_t a, std::size_t b, const Vec3& d, double d2) {
    PairList::add(a, b);
    dx.push_back(d);
    r2.push_back(d2);
  }
};

// The reference pairs of total-Lagrangian SPH, taken once in the initial configuration:
// X = X_j + image shift - X_i (Å), grad = grad_i W(X_i - X_j) (1/Å⁴), w = W(|X|) (1/Å³).
struct ReferencePairs : PairList {
  std::vector<Vec3> X, grad;
  std::vector<double> w;

  void clear() { PairList::clear(), X.clear(), grad.clear(), w.clear(); }
  void add(std::size_t a, std::size_t b, const Vec3& X_ab, const Vec3& grad_ab, double w_ab) {
    PairList::add(a, b);
    X.push_back(X_ab);
    grad.push_back(grad_ab);
    w.push_back(w_ab);
  }
};

}  // namespace mdsph
