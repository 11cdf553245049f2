// Half Verlet neighbour list built from linked cells, periodic per axis.
//
// Every unordered pair {i, j} within cutoff + skin is listed once, as an entry in the row of i:
// partner[k] = j and image[k]; the partner's position is x_j + shift[image[k]]. Within a row the
// unshifted entries (image 0) come first, from row[i] to shifted[i], then the entries with an
// image shift up to row[i + 1]; each part sorted by j. Pair loops read only `partner` for the
// first part, which is nearly all pairs in a large box. Periodic images are explicit, so a box
// shorter than two cutoffs along an axis is handled exactly: an atom may list several images of
// the same partner, and images of itself (i == j, nonzero image), which minimum-image codes miss.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/core/state_io.hpp"

namespace mdsph {

// The cell grid of a list build: `cells` per axis (at most 1024 each, from the list radius),
// reduced for a sparse scene (a huge box, few particles) to at most max(2^21, 16 n) cells in all
// by halving the finest axis, so that the grid's memory follows the particle count; a dense
// scene's grid is left as it is. The list is exact for any grid whose cells are no smaller than
// the list radius (larger cells only widen the search).
void cap_cell_grid(std::array<int, 3>& cells, std::size_t n);

class NeighborList {
 public:
  double cutoff = 0.0;  // largest interaction cutoff any engine asked for (Å)
  double skin = 1.0;    // Å
  // Where the largest cutoff comes from, for messages: the parameter ("LJForce{cutoff}") and the
  // scene's file:line of its engine (set by the pipeline with `cutoff`).
  std::string cutoff_source, cutoff_origin;
  // When set (CellBinner{sph_pairs = false}): pairs of two SPH particles are left out (kind[i] ==
  // kind[j] == 1), for scenes whose SPH pairs are TLSPH's own reference pairs.
  const std::vector<int>* skip_sph_pairs_of = nullptr;
  bool has_sph_pairs() const { return skip_sph_pairs_of == nullptr; }

  double list_radius() const { return cutoff + skin; }

  // Bin, wrap positions into the box along periodic axes, and rebuild the list.
  void build(const Box& box, std::vector<Vec3>& x, int threads);
  // True when the list is stale: never built, particle count changed, or some particle moved
  // more than skin/2 since the last build (with skin 0: moved at all, so the list is rebuilt at
  // every step in which anything moves).
  bool needs_rebuild(const std::vector<Vec3>& x) const;

  // After the box lengths changed (BoxDeform): recompute the image shift vectors. The listed
  // pairs stay valid while displacements stay within the skin (needs_rebuild checks them).
  void rescale(const Box& box);

  // Mean number of neighbours per particle closer than r (each pair counted for both partners).
  double mean_neighbors(const std::vector<Vec3>& x, double r) const;

  std::size_t rows() const { return row.empty() ? 0 : row.size() - 1; }
  std::size_t pairs() const { return partner.size(); }
  long builds() const { return builds_; }
  // The list and its reference positions, for checkpoints: a restarted run rebuilds at the
  // same steps as the uninterrupted one and sums its pairs in the same order.
  void persist(StateIO& io);

  std::vector<std::size_t> row;            // CSR offsets, size n + 1
  std::vector<std::size_t> shifted;        // first entry of row i with a nonzero image, size n
  std::vector<std::int32_t> partner;       // j of each entry (half list)
  std::vector<std::int32_t> image;         // image index of each entry, into `shift`
  std::vector<std::array<int, 3>> images;  // integer box shift of each image; images[0] = 0
  std::vector<Vec3> shift;                 // Å, image shift vectors for the current box

 private:
  std::vector<Vec3> x_at_build_;
  long builds_ = 0;
};

}  // namespace mdsph
