#include "engine/drive/box_deform.hpp"

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"

namespace mdsph {

ParamSchema BoxDeform::schema() {
  return {
      p_choice("axis", "y", {"x", "y", "z"}, "the strained axis"),
      p_real("rate", std::nullopt, {}, {}, "1/ps", "engineering strain rate along the axis"),
      p_choice("lateral", "fixed", {"fixed", "zero_stress"},
               "fixed: lateral box lengths kept (uniaxial strain); zero_stress: lateral box stress "
               "driven to zero (uniaxial stress)"),
      p_real("lateral_modulus", 3.342, 1e-6, {}, "eV/Å³",
             "stiffness of the lateral stress update (default C11 + C12 of LJ Al, 535 GPa)"),
  };
}

BoxDeform::BoxDeform(const ParamTable& p)
    : Engine(p),
      rate_(p.get_real("rate")),
      modulus_(p.get_real("lateral_modulus")),
      zero_stress_(p.get_string("lateral") == "zero_stress") {
  const std::string& a = p.get_string("axis");
  axis_ = a == "x" ? 0 : a == "y" ? 1 : 2;
}

void BoxDeform::declare(FieldAccess& access) const {
  access.reads("position");
  access.writes_part("position");
  if (zero_stress_) access.samples("stress");
  access.accumulates("observables");  // strain_xx, strain_yy, strain_zz
  access.does_work();
}

void BoxDeform::setup(Scene& scene) {
  if (!(scene.box.periodic[0] && scene.box.periodic[1] && scene.box.periodic[2]))
    throw ConfigError("BoxDeform needs a box periodic along x, y and z");
  length0_ = scene.box.length();
  t0_ = scene.time;
  strain_ = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
    obs_[k] = scene.register_observable(std::string("strain_") + "xyz"[k] + "xyz"[k] + "[1]");
}

// Before the forces of the step: the box at the end of the step, particles remapped with it.
void BoxDeform::pre_step(Scene& scene) {
  strain_[axis_] = rate_ * (scene.time - t0_);
  const Vec3 old = scene.box.length();
  Vec3 now;
  for (int a = 0; a < 3; ++a) now[a] = length0_[a] * (1.0 + strain_[a]);
  if (!(now.minCoeff() > 0))
    throw NumericalError(name(), scene.step, -1, "the box length reached zero");
  const Vec3 lo = scene.box.lo, scale = now.cwiseQuotient(old);
  for (auto& x : scene.particles.x()) x = lo + (x - lo).cwiseProduct(scale);
  scene.box.hi = lo + now;
  scene.neighbors.rescale(scene.box);
}

void BoxDeform::step(Scene& scene) {
  if (zero_stress_ && !scene.initial_pass) {
    // Box stress = mean per-atom stress (LJForce atomic_volume = 0); one Newton-like step per
    // time step on each lateral strain.
    const auto& s = scene.particles.get<Sym6>("stress");
    Vec3 mean = Vec3::Zero();
    for (const auto& si : s) mean += Vec3(si[0], si[1], si[2]);
    mean /= double(s.size());
    for (int a = 0; a < 3; ++a)
      if (a != axis_) strain_[a] -= mean[a] / modulus_;
  }
  for (int k = 0; k < 3; ++k) scene.observables[obs_[k]].value = strain_[k];
}

void BoxDeform::persist(Scene&, StateIO& io) {
  io("length0", length0_);
  io("strain", strain_);
  io("t0", t0_);
}

}  // namespace mdsph
