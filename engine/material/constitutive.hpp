// Constitutive laws of one material point, as pure functions (no scene, no particles), metal units
// (stress eV/Å³): J2 plasticity with isotropic hardening (docs/physics.md §5), the Jaumann-rate
// elastic predictor (§2.5) and the equations of state (§2.4). The SPH engines call these per
// particle; the tests drive them with a prescribed velocity gradient.
#pragma once

#include <string>

#include "engine/core/tensor.hpp"

namespace mdsph::material {

// Isotropic hardening law σ_f(ε̄p) of docs/physics.md §5.2/§5.3. None = purely elastic (never
// yields).
enum class Hardening { None, Linear, Swift, Ludwik };

// "none", "linear", "swift", "ludwik" (exact, lower case). Returns false and leaves `out` untouched
// for any other name.
bool hardening_from_name(const std::string& name, Hardening& out);
const char* hardening_name(Hardening h);

struct J2Material {
  double E = 0, nu = 0;  // Young's modulus (eV/Å³), Poisson ratio
  double sigma_y = 0;    // initial yield stress (eV/Å³)
  double n = 0, F = 0;   // hardening exponent and strength coefficient (eV/Å³) (Swift, Ludwik)
  double H = 0;          // linear hardening modulus (eV/Å³) (Linear)
  double sigma_max = 0;  // optional cap on the flow stress (0 = no cap)
  Hardening hardening = Hardening::Swift;

  double G() const { return E / (2.0 * (1.0 + nu)); }        // shear modulus
  double K() const { return E / (3.0 * (1.0 - 2.0 * nu)); }  // bulk modulus
  double lambda() const { return K() - 2.0 * G() / 3.0; }    // Lamé's first parameter
  double eps0() const;  // Swift ε0 = (σ_y/F)^(1/n) (0 unless σ_y, F, n > 0)
};

// Flow stress σ_f(ε̄p) (docs/physics.md §5.2), capped at sigma_max when that is > 0:
//   None: σ_y (unused: never yields), Linear: σ_y + H ε̄p, Swift: F (ε0 + ε̄p)^n,
//   Ludwik: σ_y + F ε̄p^n.
double flow_stress(const J2Material& m, double eps_p);
// H'(ε̄p) = dσ_f/dε̄p; 0 above the cap and for None. Ludwik: ε̄p is floored at 1e-6 here (H' → ∞
// at 0), but not in flow_stress.
double hardening_modulus(const J2Material& m, double eps_p);

// Equations of state (pressure, compression positive):
//   linear p = K(ρ/ρ0 − 1);  Murnaghan/Tait p = (K/nT)[(ρ/ρ0)^nT − 1]  (nT → 0: K ln(ρ/ρ0)).
double pressure_linear(double rho, double rho0, double K);
double pressure_tait(double rho, double rho0, double K, double nT);

// Elastic predictor in the Jaumann rate form (docs/physics.md §5.4 step 1, §2.5):
//   S* = S_n + dt [2G (D − tr D/3 I) + Ω S_n − S_n Ω],  D = (L + Lᵀ)/2, Ω = (L − Lᵀ)/2,
//   L_ab = ∂v_a/∂x_b.
Mat3 jaumann_trial(const Mat3& S_n, const Mat3& L, double G, double dt);

struct ReturnResult {
  Mat3 S = Mat3::Zero();  // deviatoric stress after the return
  double d_eps_p = 0;     // increment Δε̄p ≥ 0 of the equivalent plastic strain
  bool yielded = false;   // true when the trial state was outside the yield surface
};

// Radial return (docs/physics.md §5.4 steps 2–4) of a trial deviator S_trial at equivalent plastic
// strain eps_p_n: elastic if σ̄* ≤ σ_f(ε̄p_n); otherwise Δε̄p solves
//   g(Δε̄p) = σ̄* − 3G Δε̄p − σ_f(ε̄p_n + Δε̄p) = 0
// (closed form for linear hardening; else Newton from 0, |g| < 1e-10 σ_y, ≤ 50 iterations,
// safeguarded by the bracket [0, σ̄*/(3G)]: an iterate leaving it is replaced by the Illinois
// false-position point, or the midpoint) and S = σ_f(ε̄p_n + Δε̄p)/σ̄* · S_trial. Ludwik: Newton
// uses the exact H' for ε̄p > 0 and the floored one only at ε̄p = 0 (see constitutive.cpp).
// Hardening::None returns S_trial unchanged (never yields).
ReturnResult j2_return_map(const Mat3& S_trial, double eps_p_n, const J2Material& m);

// The whole deviatoric update of one material point over dt: jaumann_trial + j2_return_map.
// Pressure is separate (EOS).
ReturnResult j2_update(const Mat3& S_n, double eps_p_n, const Mat3& L, double dt,
                       const J2Material& m);

// The preset materials kSaitoh2010 and kLJConsistent of presets.hpp (docs/physics.md §5.6, §13),
// in metal units.
J2Material saitoh2010();
J2Material lj_consistent();

}  // namespace mdsph::material
