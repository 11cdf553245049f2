// The artificial terms of SPH pair forces, shared by SPHForce, BridgeForce and TLSPH: Monaghan
// artificial viscosity (docs/physics.md §3) and Gray-Monaghan artificial stress (§4). One set of
// parameters (alpha, beta; artificial_stress, eps_as, n_as), one schema, one evaluation; the
// pair physics itself is in sph_pair.hpp.
#pragma once

#include <cmath>
#include <string>

#include "engine/core/params.hpp"
#include "engine/core/tensor.hpp"
#include "engine/sph/sph_pair.hpp"

namespace mdsph::sph {

struct ArtificialTerms {
  double alpha = 0.0, beta = 0.0;  // viscosity, linear and quadratic terms (0 = off)
  bool stress = false;             // artificial stress switch (acts when eps > 0 too)
  double eps = 0.0, n = 4.0;       // artificial stress factor and exponent of f = W(r)/W(dp)

  // Schema entries alpha and beta with the engine's defaults. `pairs` names the pairs they act on
  // in the docs ("" = the engine's own SPH pairs).
  static void add_viscosity_params(ParamSchema& schema, double alpha, double beta,
                                   const std::string& pairs = "");
  // Schema entries artificial_stress (on by default), eps_as (0.3) and n_as (4). With `pairs`,
  // `note` says where R comes from.
  static void add_stress_params(ParamSchema& schema, const std::string& pairs = "",
                                const std::string& note = "");
  // From a table validated against a schema with the viscosity entries, and the stress entries
  // when `with_stress`.
  static ArtificialTerms from_params(const ParamTable& p, bool with_stress);

  bool viscous() const { return alpha > 0 || beta > 0; }
  bool stressed() const { return stress && eps > 0; }

  // Π_ij (Å⁵/(ps²·amu)) of a pair with relative velocity v_ij and separation x_ij; 0 when the
  // viscosity is off or the pair recedes.
  double viscosity(const Vec3& vij, const Vec3& xij, double r2, double h, double cbar,
                   double rhobar) const {
    return viscous() ? monaghan_viscosity(vij, xij, r2, h, cbar, rhobar, alpha, beta) : 0.0;
  }
  // R_i of a particle with stress sigma and density rho.
  Mat3 stress_tensor(const Mat3& sigma, double rho) const {
    return artificial_stress(sigma, rho, eps);
  }
  // f^n, f = W(r)/W(dp) (two multiplications for the default n = 4).
  double stress_weight(double w, double w_dp) const {
    const double q = w / w_dp;
    return n == 4.0 ? (q * q) * (q * q) : std::pow(q, n);
  }
};

}  // namespace mdsph::sph
