// SPHDensity: density of SPH particles by the continuity equation (default) or by summation.
#pragma once

#include "engine/engine.hpp"
#include "engine/sph_kernel.hpp"

namespace mdsph {

class SPHDensity : public Engine {
 public:
  static constexpr const char* kDoc =
      "SPH density. continuity (default): drho_i/dt = sum_j m_j (v_i - v_j).grad_i W_ij, "
      "integrated with the step's mid-point velocities; summation: rho_i = sum_j m_j W_ij (self "
      "included). Needs sph{...} in the scene. Sets rho = rho0 at setup.";
  static ParamSchema schema();
  explicit SPHDensity(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;

 private:
  bool summation_;
  sph::Kernel kernel_;
};

}  // namespace mdsph
