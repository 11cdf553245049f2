#include "engine/neighbor/cell_binner.hpp"

#include <cmath>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"

namespace mdsph {

ParamSchema CellBinner::schema() {
  return {p_real("skin", 1.0, 0.0, 10.0, "Å", "Verlet skin added to the largest cutoff")};
}

CellBinner::CellBinner(const ParamTable& p) : Engine(p), skin_(p.get_real("skin")) {}

void CellBinner::declare(FieldAccess& access) const {
  access.reads("position");
  access.writes("position");  // wrapped into the box at rebuilds
  access.writes("neighbors");
}

void CellBinner::setup(Scene& scene) {
  scene.neighbors.skin = skin_;
  const Vec3 L = scene.box.length();
  for (int a = 0; a < 3; ++a)
    if (!(L[a] > 0)) throw ConfigError("the box has zero or negative length along an axis");
}

void CellBinner::step(Scene& scene) {
  auto& x = scene.particles.x();
  if (!scene.neighbors.needs_rebuild(x)) return;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!x[i].allFinite())
      throw NumericalError(name(), scene.step, scene.particles.id()[i], "position is not finite");
  scene.neighbors.build(scene.box, x, omp_get_max_threads());
}

}  // namespace mdsph
