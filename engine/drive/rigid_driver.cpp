#include "engine/drive/rigid_driver.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"

namespace mdsph {

ParamSchema RigidDriver::schema() {
  return {
      p_string("group", std::nullopt, "the particles moved as a rigid body"),
      p_choice("axis", "z", {"x", "y", "z"}, "rotation axis direction"),
      p_real("omega", 0.0, {}, {}, "rad/ps", "angular velocity about the axis (right-handed)"),
      p_real("x", std::nullopt, {}, {}, "Å", "centre at setup, x"),
      p_real("y", std::nullopt, {}, {}, "Å", "centre at setup, y"),
      p_real("z", std::nullopt, {}, {}, "Å", "centre at setup, z"),
      p_real("vx", 0.0, {}, {}, "Å/ps", "translation velocity of the centre, x"),
      p_real("vy", 0.0, {}, {}, "Å/ps", "translation velocity of the centre, y"),
      p_real("vz", 0.0, {}, {}, "Å/ps", "translation velocity of the centre, z"),
  };
}

RigidDriver::RigidDriver(const ParamTable& p)
    : Engine(p),
      centre0_(p.get_real("x"), p.get_real("y"), p.get_real("z")),
      velocity_(p.get_real("vx"), p.get_real("vy"), p.get_real("vz")),
      omega_(p.get_real("omega")) {
  const std::string& a = p.get_string("axis");
  axis_ = a == "x" ? Vec3::UnitX() : a == "y" ? Vec3::UnitY() : Vec3::UnitZ();
}

void RigidDriver::declare(FieldAccess& access) const {
  access.reads("group");
  access.reads("force");
  access.writes_part("position");
  access.writes_part("velocity");
  access.accumulates("observables");  // NAME_torque_x/y/z, NAME_angle
  access.places_group(params().get_string("group"));
  access.does_work();
}

void RigidDriver::setup(Scene& scene) {
  mask_ = scene.find_group(params().get_string("group"));
  if (mask_ == 0) throw ConfigError("RigidDriver: group 'all' would move everything rigidly");
  const auto& x = scene.particles.x();
  members_.clear(), r0_.clear();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (scene.particles.group()[i] & mask_) members_.push_back(i), r0_.push_back(x[i] - centre0_);
  if (members_.empty())
    throw ConfigError("RigidDriver: group '" + params().get_string("group") +
                      "' is empty (no particle selected at setup): there is no rigid body to "
                      "drive (its torque columns would read 0)");
  t0_ = scene.time;
  for (int k = 0; k < 3; ++k)
    obs_[k] = scene.register_observable(name() + "_torque_" + "xyz"[k] + "[eV]");
  obs_[3] = scene.register_observable(name() + "_angle[rad]");
  place(scene);
}

// Rigid placement at the scene's time (the end of the step in pre_step), wrapped into the box
// like every other particle so that the neighbour list sees no jumps.
void RigidDriver::place(Scene& scene) {
  auto& x = scene.particles.x();
  auto& v = scene.particles.v();
  const double t = scene.time - t0_;
  const Mat3 R = Eigen::AngleAxisd(omega_ * t, axis_).toRotationMatrix();
  const Vec3 c = centre0_ + t * velocity_, w = omega_ * axis_;
  placed_.resize(members_.size());
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const Vec3 r = R * r0_[k];
    const std::size_t i = members_[k];
    x[i] = scene.box.wrap(c + r);
    v[i] = velocity_ + w.cross(r);
    placed_[k] = x[i];
  }
}

void RigidDriver::pre_step(Scene& scene) {
  // Another engine moving the group (an Integrator that does not list it as fixed) would make
  // the driven body non-rigid: say so rather than silently overwrite.
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const Vec3& x = scene.particles.x()[members_[k]];
    if ((x - placed_[k]).norm() > 1e-9 * (1.0 + placed_[k].norm()))
      throw ConfigError("RigidDriver: particle id " +
                        std::to_string(scene.particles.id()[members_[k]]) + " of group '" +
                        params().get_string("group") +
                        "' was moved by another engine; list the group in Integrator{fixed = "
                        "{...}}");
  }
  place(scene);
}

// The members keep their order (r0_, placed_ and the torque sum stay as they were).
void RigidDriver::reordered(Scene&, const std::vector<std::int32_t>& new_index_of_old) {
  for (auto& i : members_) i = std::size_t(new_index_of_old[i]);
}

void RigidDriver::step(Scene& scene) {
  const double t = scene.time - t0_;
  const Mat3 R = Eigen::AngleAxisd(omega_ * t, axis_).toRotationMatrix();
  const auto& f = scene.particles.f();
  Vec3 on_driver = Vec3::Zero();
  for (std::size_t k = 0; k < members_.size(); ++k) on_driver += (R * r0_[k]).cross(f[members_[k]]);
  torque_ = -on_driver;
  for (int k = 0; k < 3; ++k) scene.observables[obs_[k]].value = torque_[k];
  scene.observables[obs_[3]].value = omega_ * t;
}

void RigidDriver::persist(Scene&, StateIO& io) {
  io("centre0", centre0_);
  io("r0", r0_);
  io("placed", placed_);
  io("t0", t0_);
}

}  // namespace mdsph
