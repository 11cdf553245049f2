#include "engine/drive/integrator.hpp"
#include "engine/neighbor/thread_range.hpp"

#include <cmath>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/units.hpp"

namespace mdsph {

ParamSchema Integrator::schema() {
  return {p_list("fixed", {}, "groups whose particles keep position and velocity"),
          p_list("moving", {},
                 "groups whose particles keep their velocity and move with it "
                 "(prescribed motion, e.g. driven grips)"),
          p_real("damping", 0.0, 0.0, {}, "1/ps",
                 "viscous damping gamma: free particles' velocities are scaled by exp(-gamma dt) "
                 "each step while time < damping_until (relaxing a structure before loading)"),
          p_real("damping_until", 0.0, 0.0, {}, "ps", "time at which damping stops"),
          p_real("moving_until", 0.0, 0.0, {}, "ps",
                 "time at which the `moving` groups stop and are then held where they are, "
                 "as `fixed` groups (a grip that strains and then holds); 0 = they move for the "
                 "whole run")};
}

Integrator::Integrator(const ParamTable& p)
    : Engine(p),
      damping_(p.get_real("damping")),
      damping_until_(p.get_real("damping_until")),
      moving_until_(p.get_real("moving_until")) {
  if (damping_ > 0 && !(damping_until_ > 0))
    throw ConfigError(
        "Integrator: damping needs damping_until > 0 (ps), the end of the relaxation");
  if (moving_until_ > 0 && p.get_list("moving").empty())
    throw ConfigError("Integrator: moving_until = " + std::to_string(moving_until_) +
                      " ps needs `moving` groups to stop");
}

void Integrator::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("force");
  access.reads("mass");
  access.reads("group");
  access.writes("position");
  access.writes("velocity");
  access.integrates_all_but(params().get_list("fixed"));
  if (!params().get_list("moving").empty()) access.does_work();  // driven grips
}

void Integrator::setup(Scene& scene) {
  fixed_mask_ = moving_mask_ = 0;
  for (const auto& g : params().get_list("fixed")) {
    const std::uint32_t bit = scene.find_nonempty_group(
        g, "Integrator{fixed} would hold nothing; select particles into it or remove it");
    if (bit == 0) throw ConfigError("Integrator: fixing group 'all' would freeze everything");
    fixed_mask_ |= bit;
  }
  for (const auto& g : params().get_list("moving")) {
    const std::uint32_t bit = scene.find_nonempty_group(
        g, "Integrator{moving} would drive nothing; select particles into it or remove it");
    if (bit == 0) throw ConfigError("Integrator: group 'all' cannot be 'moving'");
    moving_mask_ |= bit;
  }
  if (fixed_mask_ & moving_mask_)
    throw ConfigError("Integrator: a group cannot be both fixed and moving");
  const auto& m = scene.particles.m();
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!(m[i] > 0))
      throw ConfigError("Integrator: particle id " + std::to_string(scene.particles.id()[i]) +
                        " has mass " + std::to_string(m[i]) + " amu; masses must be positive");
}

// Second half kick, with a check that every velocity is finite (one pass over memory).
double Integrator::kick(Scene& scene) {
  auto& ps = scene.particles;
  auto& v = ps.v();
  const auto& f = ps.f();
  const auto& m = ps.m();
  const auto& g = ps.group();
  const double half = 0.5 * scene.dt * units::kFtm2v;
  const std::size_t n = v.size();
  const std::uint32_t mask = fixed_mask_ | moving_mask_;
  // Viscous damping during the relaxation phase (scene.time is already the end of this step).
  const double scale = damping_ > 0 && scene.time <= damping_until_ + 0.5 * scene.dt
                           ? std::exp(-damping_ * scene.dt)
                           : 1.0;
  return parallel_sum(n, 0.0, [&](std::size_t i) {
    if (!(g[i] & mask)) v[i] = scale * (v[i] + (half / m[i]) * f[i]);
    return v[i].squaredNorm();
  });
}

void Integrator::pre_step(Scene& scene) {
  auto& ps = scene.particles;
  auto& x = ps.x();
  auto& v = ps.v();
  const auto& f = ps.f();
  const auto& m = ps.m();
  const auto& g = ps.group();
  const double half = 0.5 * scene.dt * units::kFtm2v;
  const double dt = scene.dt;
  const std::size_t n = x.size();
  // After moving_until the moving groups stop and are held (scene.time is already the end of
  // this step: the step that ends at moving_until still moves them).
  const bool stopped = moving_until_ > 0 && scene.time > moving_until_ + 0.5 * dt;
  const std::uint32_t fixed = stopped ? fixed_mask_ | moving_mask_ : fixed_mask_;
  const std::uint32_t moving = moving_mask_;
  parallel_for(n, [&](std::size_t i) {
    if (g[i] & fixed) {
      if (stopped && (g[i] & moving)) v[i] = Vec3::Zero();
      return;
    }
    if (!(g[i] & moving)) v[i] += (half / m[i]) * f[i];
    x[i] += dt * v[i];
  });
  kicked_ = true;
}

void Integrator::step(Scene& scene) {
  if (!kicked_) return;  // the initial pass (step 0) only computes forces
  kicked_ = false;
  if (std::isfinite(kick(scene))) return;
  const auto& v = scene.particles.v();
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!v[i].allFinite() || !scene.particles.x()[i].allFinite())
      throw NumericalError(name(), scene.step, scene.particles.id()[i],
                           "velocity is not finite (force " +
                               std::to_string(scene.particles.f()[i].norm()) +
                               " eV/Å); the time step may be too large or particles overlap");
  throw NumericalError(name(), scene.step, -1, "kinetic energy overflowed");
}

void Integrator::persist(Scene&, StateIO& io) {
  io("kicked", kicked_);
}

}  // namespace mdsph
