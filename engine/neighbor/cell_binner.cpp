#include "engine/neighbor/cell_binner.hpp"

#include <cmath>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/neighbor/list_memory.hpp"
#include "engine/neighbor/spatial_sort.hpp"

namespace mdsph {

ParamSchema CellBinner::schema() {
  return {p_real("skin", 1.0, 0.0, 10.0, "Å",
                 "Verlet skin added to the largest cutoff. 0 is valid: the list is then rebuilt "
                 "at every step in which any particle moved (exact, but a rebuild per step), and "
                 "the Watchdog's displacement check measures in 1 Å instead of the skin"),
          p_int("sort_every", 0, 0, {}, "rebuilds",
                "put the particles in Morton (spatial) order at setup and before every N-th "
                "neighbour-list rebuild, the first one included (0 = never: particles keep the "
                "order the scene created them in; the default, because the lattice builders create "
                "them in a raster order that is as fast: Morton order cost 8-11 % there). Use 1 "
                "for particles read from a file in unknown order or that diffuse or flow "
                "(a shuffled crystal ran 2-8x faster sorted). Results change at the rounding "
                "level only (summation order); outputs identify particles by id"),
          p_bool("sph_pairs", true,
                 "list pairs of two SPH particles; false leaves them out, for scenes whose SPH "
                 "solid is TLSPH (it keeps its own reference pairs): the list then holds the "
                 "MD-MD and MD-SPH pairs only. SPHDensity (for SPH particles), SPHStress and "
                 "SPHForce refuse such a list")};
}

CellBinner::CellBinner(const ParamTable& p)
    : Engine(p),
      skin_(p.get_real("skin")),
      sort_every_(p.get_int("sort_every")),
      sph_pairs_(p.get_bool("sph_pairs")) {}

void CellBinner::declare(FieldAccess& access) const {
  access.reads("position");
  access.writes_part("position");  // wrapped into the box at rebuilds
  access.writes("neighbors");
}

void CellBinner::setup(Scene& scene) {
  scene.neighbors.skin = skin_;
  scene.neighbors.skip_sph_pairs_of = sph_pairs_ ? nullptr : &scene.particles.kind();
  const Vec3 L = scene.box.length();
  for (int a = 0; a < 3; ++a)
    if (!(L[a] > 0)) throw ConfigError("the box has zero or negative length along an axis");
  // Before anything is allocated: the list's cells, images and pairs must fit in memory.
  check_list_memory(scene.box, scene.particles.x(), scene.neighbors.cutoff, skin_,
                    scene.neighbors.cutoff_source, scene.neighbors.cutoff_origin,
                    physical_memory_bytes());
  // Sorted before the engines after this one set up, so that what they derive at setup (TLSPH's
  // reference pairs) is in spatial order too.
  if (sort_every_ > 0) sort(scene);
}

// Morton order; nothing happens when the particles are in it already. The pipeline calls every
// engine's reordered() after a permutation.
void CellBinner::sort(Scene& scene) {
  const std::vector<std::size_t> order = morton_order(scene.box, scene.particles.x());
  for (std::size_t k = 0; k < order.size(); ++k)
    if (order[k] != k) {
      scene.particles.permute(order);
      return;
    }
}

void CellBinner::step(Scene& scene) {
  auto& x = scene.particles.x();
  if (!scene.neighbors.needs_rebuild(x)) return;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!x[i].allFinite())
      throw NumericalError(name(), scene.step, scene.particles.id()[i], "position is not finite");
  if (sort_every_ > 0 && rebuilds_ % sort_every_ == 0) sort(scene);
  ++rebuilds_;
  scene.neighbors.build(scene.box, x, omp_get_max_threads());
}

void CellBinner::persist(Scene&, StateIO& io) {
  io("rebuilds", rebuilds_);
}

}  // namespace mdsph
