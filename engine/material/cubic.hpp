// Cubic anisotropic elasticity of the SPH solid (docs/physics.md §5.7): the stiffness of a cubic
// crystal (C11, C12, C44) in a given crystal orientation, its Jaumann-rate elastic predictor, its
// wave speeds (Christoffel equation) and the 0 K constants of the LJ aluminium crystal from the
// lattice sums of the pair potential. Metal units (stress eV/Å³).
#pragma once

#include <string>

#include "engine/core/tensor.hpp"

namespace mdsph::material {

struct CubicElastic {
  double C11 = 0, C12 = 0, C44 = 0;  // eV/Å³
  // Rows: the crystal axes [100], [010], [001] in the box frame (a rotation, det +1).
  Mat3 Q0 = Mat3::Identity();

  double K() const { return (C11 + 2.0 * C12) / 3.0; }  // bulk modulus (exact for cubic)
  // Voigt-average shear modulus (C11 - C12 + 3 C44)/5: the modulus of the radial return and of
  // the isotropic equivalents (E, nu) the engines use for hourglass control. mu in the isotropic
  // limit C44 = (C11 - C12)/2.
  double G_voigt() const { return (C11 - C12 + 3.0 * C44) / 5.0; }
  // The largest eigenvalue rho v^2 of the Christoffel matrix over all directions: max of C11
  // ([100]), (C11 + C12 + 2 C44)/2 ([110]), (C11 + 2 C12 + 4 C44)/3 ([111]).
  double max_longitudinal_modulus() const;
};

// sigma = C : eps for the crystal whose axes are the rows of Q (eps symmetric, box frame):
// eps_c = Q eps Q^T, sigma_c = C_cubic : eps_c, sigma = Q^T sigma_c Q.
Mat3 cubic_stress(const CubicElastic& c, const Mat3& Q, const Mat3& eps);

// Jaumann-rate elastic predictor with the cubic stiffness in the current orientation Q:
//   S* = S_n + dt [C(Q) : dev D + W S_n - S_n W],  D = sym L, W = skew L.
// C(Q) maps the deviator dev D to a deviator (cubic symmetry), so the pressure stays with the EOS
// (bulk modulus K). With C44 = (C11 - C12)/2 this is jaumann_trial with G = C44.
Mat3 cubic_jaumann_trial(const Mat3& S_n, const Mat3& L, const CubicElastic& c, const Mat3& Q,
                         double dt);

// The crystal axes carried by the spin over dt: Q_{n+1} = Q_n R^T with R the Cayley rotation
// (I - dt W/2)^-1 (I + dt W/2) of W = skew L (axes a' = R a; exactly orthogonal).
Mat3 rotate_with_spin(const Mat3& Q, const Mat3& L, double dt);

// The rotation R of the polar decomposition F = R U (det F > 0).
Mat3 polar_rotation(const Mat3& F);

// The Christoffel matrix Gamma_ik = C_ijkl n_j n_l (eV/Å³) of unit direction n; its eigenvalues
// are rho v^2 of the three plane waves along n.
Mat3 christoffel(const CubicElastic& c, const Vec3& n);

// Checks C11 - C12 > 0, C44 > 0, C11 + 2 C12 > 0 (positive definite stiffness) and that Q0 is a
// rotation (Q Q^T = I within 1e-9, det = +1); ConfigError naming `owner`, the key, the value and
// the valid range otherwise. Values in eV/Å³, messages in GPa.
void check_cubic(const CubicElastic& c, const std::string& owner);

// Parses "r11 r12 r13, r21 r22 r23, r31 r32 r33" (the Lua table {{...},{...},{...}} as the
// engine receives it): ConfigError naming `owner` and the key unless 9 numbers in 3 rows.
Mat3 parse_orientation(const std::string& text, const std::string& owner);
std::string format_orientation(const Mat3& Q);

// The 0 K elastic constants of an fcc crystal of the truncated LJ pair potential
// phi(r) = 4 eps [(sig/r)^12 - (sig/r)^6], r < rc: the zero-pressure lattice constant (root of
// sum r phi'(r) = 0, by bisection) and the Born lattice sums
//   C11 = 1/(2 Omega) sum (phi'' - phi'/r) x^4 / r^2,  C12 = C44 = 1/(2 Omega) sum (...) x^2 y^2 /
//   r^2
// (zero stress, no internal relaxation in fcc; the Cauchy relation C12 = C44 of a pair potential).
struct LatticeConstants {
  double a0 = 0;                     // Å
  double C11 = 0, C12 = 0, C44 = 0;  // eV/Å³
};
LatticeConstants lj_fcc_constants(double epsilon, double sigma, double rc);
// The LJ aluminium of presets.hpp (LJAluminium), computed once.
const LatticeConstants& lj_aluminium_constants();

}  // namespace mdsph::material
