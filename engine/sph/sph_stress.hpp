// SPHStress (the design's "SPHStress+J2"): velocity gradient, equation of state, Hooke's law in
// Jaumann rate form and J2 plasticity by radial return (docs/physics.md §2.3–§2.5, §5).
#pragma once

#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"
#include "engine/material/solid.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/sph_kernel.hpp"

namespace mdsph {

class SPHStress : public Engine {
 public:
  static constexpr const char* kDoc =
      "Stress of SPH particles: velocity gradient L_i = sum_j V_j (v_j - v_i) (x) grad W_ij "
      "(optionally with the Randles-Libersky correction), pressure from the equation of state, "
      "deviatoric stress by Hooke's law with the Jaumann rate and J2 radial return with "
      "isotropic hardening (swift, ludwik, linear, or none = elastic). Writes stress = -p I + S. "
      "Pass a material table: SPHStress(materials.saitoh2010).";
  static ParamSchema schema();
  explicit SPHStress(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;

  const material::J2Material& material() const { return solid_.j2; }
  // Velocity gradient L_ab = dv_a/dx_b of each particle at the last step (1/ps), for tests.
  const std::vector<Mat3>& velocity_gradient() const { return L_; }

 private:
  material::SolidMaterial solid_;
  bool correction_ = false, couple_atoms_ = true;
  bool atoms_ = false;               // coupling on and the scene has MD atoms
  const bool* want_rate_ = nullptr;  // demand flag of strain_rate and spin (SPHForce hourglass)
  sph::Kernel kernel_;
  // Per particle: sum V (x_j - x_i) (x) gradW, sum V (v_j - v_i) (x) gradW, and the result L.
  std::vector<Mat3> moment_, grad_, L_;
  ScatterScratch<Mat3> scratch_grad_, scratch_moment_;  // per-thread copies, kept between steps
};

}  // namespace mdsph
