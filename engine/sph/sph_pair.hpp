// SPH pair physics (docs/physics.md §2.2–§4), apart from any pair loop so that the MD–SPH
// bridging (BridgeForce) reuses exactly the same terms. Metal units.
#pragma once

#include <Eigen/Eigenvalues>

#include "engine/core/tensor.hpp"
#include "engine/core/units.hpp"

namespace mdsph::sph {

// Monaghan artificial viscosity Π_ij (Å⁵/(ps²·amu)), zero for receding pairs (v_ij·x_ij ≥ 0).
// μ = h v_ij·x_ij / (r² + 0.01 h²); Π = (−α c̄ μ + β μ²) / ρ̄.
inline double monaghan_viscosity(const Vec3& vij, const Vec3& xij, double r2, double h, double cbar,
                                 double rhobar, double alpha, double beta) {
  const double vx = vij.dot(xij);
  // Evaluated for receding pairs too and then dropped: approaching and receding pairs alternate
  // at random, and a branch on the sign costs more in mispredictions than the arithmetic.
  const double mu = h * vx / (r2 + 0.01 * h * h);
  const double pi = (-alpha * cbar * mu + beta * mu * mu) / rhobar;
  return vx < 0.0 ? pi : 0.0;
}

// Gray–Monaghan artificial stress R_i (eV·Å³/amu²): −ε σ̄_a/ρ² on the tensile principal
// directions of σ, zero on compressive ones.
inline Mat3 artificial_stress(const Mat3& sigma, double rho, double eps) {
  // No principal stress is tensile when -sigma is positive definite (Sylvester: its leading
  // minors are positive): R = 0 without the eigen-decomposition (most of a compressed solid).
  const double m2 = sigma(0, 0) * sigma(1, 1) - sigma(0, 1) * sigma(1, 0);
  if (sigma(0, 0) < 0.0 && m2 > 0.0 && sigma.determinant() < 0.0) return Mat3::Zero();
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(sigma);
  Eigen::Vector3d r = es.eigenvalues();
  bool any = false;
  for (int a = 0; a < 3; ++a) {
    r[a] = r[a] > 0.0 ? -eps * r[a] / (rho * rho) : 0.0;
    any = any || r[a] != 0.0;
  }
  if (!any) return Mat3::Zero();
  return es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
}

// Force on i from j (eV/Å), the paper's eq. 3: m_i m_j [ (σ_i/ρ_i² + σ_j/ρ_j² + (R_i + R_j) f^n)
// − Π_ij I / FTM2V ] · ∇_i W_ij. `a_i` = σ_i/ρ_i², `a_j` = σ_j/ρ_j², `r_fn` = (R_i + R_j) f^n.
// The force on j is exactly the opposite (∇_j W_ji = −∇_i W_ij).
inline Vec3 momentum_pair_force(double mi, double mj, const Mat3& a_i, const Mat3& a_j,
                                const Mat3& r_fn, double pi, const Vec3& grad_i) {
  return (mi * mj) * ((a_i + a_j + r_fn) * grad_i - (units::kMvv2e * pi) * grad_i);
}

// The same with the symmetric sum b = a_i + a_j + r_fn given as Sym6 (the MD-SPH bridge).
inline Vec3 momentum_pair_force(double mi, double mj, const Sym6& b, double pi,
                                const Vec3& grad_i) {
  return (mi * mj) * (sym_times(b, grad_i) - (units::kMvv2e * pi) * grad_i);
}

}  // namespace mdsph::sph
