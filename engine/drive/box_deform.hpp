// BoxDeform: strains a periodic box along one axis at a constant engineering strain rate and maps
// the particles affinely with it (LAMMPS fix deform, remap x), for tension tests of a periodic
// crystal. The lateral axes stay fixed (uniaxial strain) or follow the box stress to zero
// (uniaxial stress: each step the lateral strain moves by -sigma_lat / lateral_modulus, the
// box stress being the mean per-atom stress of LJForce with atomic_volume = 0). History:
// strain_xx, strain_yy, strain_zz [1] (engineering, L/L0 - 1).
#pragma once

#include <cstddef>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"

namespace mdsph {

class BoxDeform : public Engine {
 public:
  static constexpr const char* kDoc =
      "Strains the periodic box along `axis` at the engineering rate `rate` (1/ps), particles "
      "mapped affinely (fix deform, remap x). lateral = fixed: uniaxial strain; zero_stress: "
      "the lateral strains follow the box stress (mean per-atom stress; use LJForce "
      "atomic_volume = 0) to zero, uniaxial stress. History: strain_xx/yy/zz[1].";
  static ParamSchema schema();
  explicit BoxDeform(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void pre_step(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

 private:
  int axis_ = 1;
  double rate_ = 0, modulus_ = 0, t0_ = 0;
  bool zero_stress_ = false;
  Vec3 length0_ = Vec3::Ones(), strain_ = Vec3::Zero();
  std::size_t obs_[3] = {0, 0, 0};
};

}  // namespace mdsph
