#include "engine/sph/sph_pairs.hpp"

#include <cmath>

#include <omp.h>

#include "engine/neighbor/pair_loop.hpp"

namespace mdsph::sph {

const Scene::SPHPairs& pair_cache(Scene& scene, const KernelTable& k) {
  Scene::SPHPairs& c = scene.sph_pairs;
  const NeighborList& list = scene.neighbors;
  const auto& x = scene.particles.x();
  if (c.version == scene.position_version && c.builds == list.builds() && c.step == scene.step &&
      c.particles == x.size() && c.h == k.h)
    return c;
  // Every entry is written: 0 beyond the support, the kernel within (as the pair loops test it).
  c.w.resize(list.pairs());
  c.dwr.resize(list.pairs());
  double *w = c.w.data(), *dwr = c.dwr.data();
  const std::size_t* row = list.row.data();
  const double rc2 = k.support() * k.support();
  parallel_ranges(list.rows(), omp_get_max_threads(), [&](int, std::size_t i0, std::size_t i1) {
    for (std::size_t e = row[i0]; e < row[i1]; ++e) w[e] = 0.0, dwr[e] = 0.0;
  });
  for_each_listed_pair(list, x, rc2, omp_get_max_threads(),
                       [&](int, std::size_t e, std::size_t, std::size_t, const Vec3&, double r2) {
                         const double r = std::sqrt(r2);
                         w[e] = k.w(r);
                         dwr[e] = r < 1e-12 ? 0.0 : k.dw_dr(r) / r;  // KernelTable::grad
                       });
  c.version = scene.position_version;
  c.builds = list.builds();
  c.step = scene.step;
  c.particles = x.size();
  c.h = k.h;
  return c;
}

}  // namespace mdsph::sph
