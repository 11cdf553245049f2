// SPHForce: the SPH momentum equation (Saitoh, Akagi, Okada eq. 3; docs/physics.md §2.2) with
// Monaghan artificial viscosity (§3) and Gray-Monaghan artificial stress (§4), plus the SPH
// time-step guard (§9.2).
#pragma once

#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/artificial_terms.hpp"
#include "engine/sph/sph_kernel.hpp"
#include "engine/sph/sph_setup.hpp"

namespace mdsph {

class SPHForce : public Engine {
 public:
  static constexpr const char* kDoc =
      "SPH pair forces F_ij = m_i m_j [sigma_i/rho_i^2 + sigma_j/rho_j^2 + (R_i + R_j) f^n - "
      "Pi_ij] "
      "grad_i W_ij between SPH particles, equal and opposite. Artificial viscosity (alpha, beta; "
      "approaching pairs only) and artificial stress (eps_as, n_as) can be switched off. Stops "
      "the run (exit 3) when dt exceeds the SPH limit cfl h/(c_L + |v|) or 0.25 sqrt(h/|a|), "
      "checked at setup and every check_every steps. hourglass > 0 damps the non-affine part of "
      "each pair's relative velocity (zero-energy modes). Needs SPHStress earlier in the list.";
  static ParamSchema schema();
  explicit SPHForce(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;

 private:
  sph::ArtificialTerms terms_;
  double hourglass_;
  bool correction_;
  sph::TimeStepGuard guard_;
  sph::Kernel kernel_;
  double w_dp_ = 1.0;             // W(Δp)
  std::vector<Mat3> a_, r_, L_;   // per particle sigma/rho^2, R and (hourglass) L = D + W
  std::vector<char> tensile_;     // per particle: R != 0
  ScatterScratch<Vec3> scratch_;  // per-thread copies of the forces, kept between steps
};

}  // namespace mdsph
