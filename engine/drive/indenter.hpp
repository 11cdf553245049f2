// Indenter: a rigid sphere moving at constant velocity, repulsive on every particle it overlaps
// (LAMMPS fix indent, sphere style; docs/physics.md §10.1): F = K (R - r)^2 along +r_hat for
// r < R. Reports depth, centre height and reaction force as history observables.
#pragma once

#include <cstddef>

#include "engine/core/box.hpp"
#include "engine/core/engine.hpp"

namespace mdsph {

class Indenter : public Engine {
 public:
  static constexpr const char* kDoc =
      "Rigid spherical indenter: force K (R - r)^2 pushing every particle within R of the "
      "centre outwards; the centre starts at `centre` and moves with `velocity`. History: "
      "indenter_y[A] (centre), indenter_depth[A] (surface - (y_c - R), surface = the highest "
      "particle at setup), indenter_force[eV/A] (reaction on the sphere along +y, P = -sum F_y "
      "of the particles). Energy K/3 (R - r)^3 is not counted in the potential energy.";
  static ParamSchema schema();
  explicit Indenter(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

  // Force on a particle at distance vector d = x - centre (eV/Å), for tests.
  Vec3 force_on(const Vec3& d) const;

 private:
  double radius_, k_;
  Vec3 centre0_, velocity_;
  double surface_ = 0;
  std::size_t obs_y_ = 0, obs_depth_ = 0, obs_force_ = 0;
};

}  // namespace mdsph
