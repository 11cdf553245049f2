#include "engine/drive/indenter.hpp"
#include "engine/neighbor/thread_range.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"

namespace mdsph {

ParamSchema Indenter::schema() {
  return {
      p_real("radius", 20.0, 1e-6, {}, "Å", "sphere radius R"),
      p_real("K", 10.0, 0.0, {}, "eV/Å³", "force constant (force / distance^2)"),
      p_real("x", std::nullopt, {}, {}, "Å", "initial centre, x"),
      p_real("y", std::nullopt, {}, {}, "Å", "initial centre, y"),
      p_real("z", std::nullopt, {}, {}, "Å", "initial centre, z"),
      p_real("vy", -0.05, {}, {}, "Å/ps", "centre velocity along y (5 m/s down = -0.05)"),
  };
}

Indenter::Indenter(const ParamTable& p)
    : Engine(p),
      radius_(p.get_real("radius")),
      k_(p.get_real("K")),
      centre0_(p.get_real("x"), p.get_real("y"), p.get_real("z")),
      velocity_(0.0, p.get_real("vy"), 0.0) {}

void Indenter::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("force");
  access.accumulates("force");
  access.accumulates("observables");  // indenter_y, indenter_depth, indenter_force
  access.does_work();
}

void Indenter::setup(Scene& scene) {
  const auto& x = scene.particles.x();
  surface_ = x.empty() ? 0.0 : x[0][1];
  for (const auto& p : x) surface_ = std::max(surface_, p[1]);
  obs_y_ = scene.register_observable("indenter_y[A]");
  obs_depth_ = scene.register_observable("indenter_depth[A]");
  obs_force_ = scene.register_observable("indenter_force[eV/A]");
}

Vec3 Indenter::force_on(const Vec3& d) const {
  const double r = d.norm();
  if (r >= radius_ || r < 1e-12) return Vec3::Zero();
  const double dr = radius_ - r;
  return (k_ * dr * dr / r) * d;
}

void Indenter::step(Scene& scene) {
  const Vec3 c = centre0_ + scene.time * velocity_;
  auto& f = scene.particles.f();
  const auto& x = scene.particles.x();
  const double r2max = radius_ * radius_;
  // Reaction on the indenter: minus the y forces on the particles, summed in a fixed order.
  const double reaction = parallel_sum(x.size(), 0.0, [&](std::size_t i) {
    const Vec3 d = x[i] - c;
    if (d.squaredNorm() >= r2max) return 0.0;
    const Vec3 fi = force_on(d);
    f[i] += fi;
    return -fi[1];
  });
  scene.observables[obs_y_].value = c[1];
  scene.observables[obs_depth_].value = surface_ - (c[1] - radius_);
  scene.observables[obs_force_].value = reaction;
}

void Indenter::persist(Scene&, StateIO& io) {
  io("centre0", centre0_);
  io("surface", surface_);
}

}  // namespace mdsph
