// Calibration of the SPH J2 material to a tension curve (the paper's Table 1 fit; docs/physics.md
// §5.2, §8; docs/results.md "Calibration"). Pure functions; `mdsph calibrate` is the command.
//
// The curve is sigma_yy(eps_yy) of a tension test along y with its lateral stresses (uniaxial
// strain) or lateral strain (uniaxial stress). The fit reads it the way the paper's numbers read:
//   yield: the first drop of sigma_yy (the LJ cutoff event), or where the tangent first falls
//          below 90 % of the initial slope when it does not drop (a J2 curve). Without a drop
//          the curve must leave its slope at a kink: if it bends gradually (the secant over the
//          last fifth of the elastic branch is under 95 % of the initial slope) it was cut
//          before yield, and the fit refuses it (ConfigError);
//   E    = sigma_yy / eps_yy at yield (the secant modulus; the slope for a linear elastic branch);
//   nu   = sigma_xx / (sigma_xx + sigma_yy) (uniaxial strain) or -eps_xx / eps_yy (uniaxial
//          stress), averaged over the first tenth of the elastic branch;
//   sigma_y = sigma_yy at yield;
//   hardening: least squares of sigma_f(eps_p) = sigma_yy over the points after yield up to
//          max_strain, with the 1D plastic strain eps_p = eps_yy - sigma_yy / E (exact for J2 in
//          uniaxial stress; the paper's reading of its uniaxial-strain curve):
//          swift sigma_y-continuous F (eps0 + eps_p)^n, ludwik sigma_y + F eps_p^n, linear
//          sigma_y + H eps_p.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace mdsph::calibration {

struct Curve {
  std::vector<double> eps, syy, sxx, szz, eps_lat;  // strain (1), stress (GPa), lateral strain
};

struct Options {
  std::string mode = "uniaxial_strain";  // uniaxial_strain | uniaxial_stress
  std::string hardening = "swift";       // swift | ludwik | linear
  double max_strain = 0.2;               // last strain used in the hardening fit
  // paper: the reading above (Table 1's convention). consistent (uniaxial strain only): the
  // isotropic 3D J2 material that reproduces the curve in the same test, i.e. P-wave modulus
  // M = sigma_yy/eps and lambda = sigma_xx/eps at yield give G = (M - lambda)/2, E and nu;
  // sigma_y = the von Mises stress q = sigma_yy - (sigma_xx + sigma_zz)/2 at yield; hardening
  // fitted to q = sigma_f(eps_p) with eps_p = (2/3) eps - q/(3G).
  std::string convention = "paper";  // paper | consistent
};

struct Fit {
  double E = 0, nu = 0, sigma_y = 0;  // GPa, 1, GPa
  double n = 0, F = 0, H = 0;         // exponent, GPa, GPa
  double eps_y = 0;                   // strain at yield
  double rms = 0;                     // rms misfit of the hardening fit (GPa)
  std::size_t yield_index = 0, points = 0;
  std::string hardening, mode, convention;
  bool dropped = false;  // yield found at a drop of the curve (not at a kink)
};

// Read a history.csv: columns strain_yy, strain_xx and box_yy, box_xx, box_zz (names without the
// [unit]; `prefix` replaces "box"). ConfigError naming the file and the missing column, or the
// file:row of a cell that is not a finite number (NaN, inf, text) or of a short row. Blank lines
// are skipped.
Curve read_history(const std::string& path, const std::string& prefix = "box");
// The same from a stream; `path` names it in the messages.
Curve read_history(std::istream& in, const std::string& path, const std::string& prefix = "box");

// The fit above. ConfigError if the curve is too short, never yields, is cut before yield or
// never hardens.
Fit fit(const Curve& c, const Options& o);

// The paper's Table 1 layout, this fit next to the paper's numbers.
std::string table(const Fit& f);

// A Lua material file for scenes: `return { E = ... * units.GPa, ... }` (SPHStress keys).
std::string material_lua(const Fit& f, const std::string& source);

}  // namespace mdsph::calibration
