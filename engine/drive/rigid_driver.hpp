// RigidDriver: moves a group of particles as a rigid body with a prescribed angular velocity about
// an axis through a centre, and optionally a translation (e.g. the rigid core inside a rotating
// cylinder, docs/physics.md §6). Positions and velocities are set each step before the forces: x_i
// = c + R(omega t) (x_i0 - c0), v_i = v + omega x (x_i - c). List the group in the Integrator's
// `fixed` so that nothing else moves it. History: NAME_torque_{x,y,z}[eV], the torque the driver
// applies to the rest of the system about its centre (minus the torque of the forces on its
// particles), and NAME_angle[rad].
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"

namespace mdsph {

class RigidDriver : public Engine {
 public:
  static constexpr const char* kDoc =
      "Rigid driver: a group moved as a rigid body, rotating at `omega` (rad/ps) about the "
      "`axis` through the centre (x, y, z) while the centre moves at (vx, vy, vz). Sets "
      "positions and velocities before the forces; list the group in Integrator{fixed}. "
      "History: NAME_torque_x/y/z[eV] (torque applied to the rest of the system about the "
      "centre) and NAME_angle[rad].";
  static ParamSchema schema();
  explicit RigidDriver(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void pre_step(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;
  void reordered(Scene& scene, const std::vector<std::int32_t>& new_index_of_old) override;

  // Torque applied by the driver at the last step (eV), for tests.
  const Vec3& torque() const { return torque_; }

 private:
  void place(Scene& scene);

  Vec3 axis_ = Vec3::UnitZ(), centre0_, velocity_;
  double omega_ = 0;
  std::uint32_t mask_ = 0;
  std::vector<std::size_t> members_;  // particle indices of the group
  std::vector<Vec3> r0_;              // their positions relative to the centre at setup (Å)
  std::vector<Vec3> placed_;          // where this engine put them last (to detect others)
  double t0_ = 0;                     // scene time at setup (ps)
  Vec3 torque_ = Vec3::Zero();
  std::size_t obs_[4] = {0, 0, 0, 0};
};

}  // namespace mdsph
