// Named material presets and the Lennard-Jones aluminium model: the one place these constants
// live. C++ code and tests take them from here; the Lua prelude's `materials` and `lj_aluminium`
// tables are meant to be generated from material_presets() / preset_fields() and LJAluminium.
#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/material/constitutive.hpp"

namespace mdsph::material {

// An elastic-plastic preset in the units the papers quote: moduli and stresses in GPa.
struct MaterialPreset {
  const char* name;
  const char* doc;
  double E_GPa;        // Young's modulus (GPa)
  double nu;           // Poisson ratio
  double sigma_y_GPa;  // initial yield stress (GPa)
  double F_GPa;        // strength coefficient (GPa)
  double n;            // hardening exponent
  Hardening hardening;
  // A cubic crystal: E_GPa, nu unused (0); C11, C12, C44 of the LJ aluminium crystal computed from
  // the lattice (lj_aluminium_constants(), cubic.hpp), identity orientation.
  bool cubic = false;

  // In metal units (a cubic preset: E, nu of its isotropic equivalent, material_params.hpp):
  // stresses times units::kGPa (eV/Å³).
  J2Material material() const;
};

// Saitoh, Akagi, Okada, Table 1: fitted to MD uniaxial tension of LJ aluminium, Swift hardening.
inline constexpr MaterialPreset kSaitoh2010{
    "saitoh2010",    "Saitoh, Akagi, Okada, Table 1: fitted to MD uniaxial tension of LJ Al",
    311.1,   // E (GPa)
    0.361,   // nu
    7.002,   // sigma_y (GPa)
    56.47,   // F (GPa)
    0.3605,  // n
    Hardening::Swift};

// Elastic constants consistent with the LJ crystal's C11, C12 along [100]; the plastic constants
// of Table 1.
inline constexpr MaterialPreset kLJConsistent{
    "lj_consistent",
    "consistent with the LJ crystal's C11, C12 along [100]; the plastic constants of Table 1",
    200.3,  // E (GPa)
    0.363,  // nu
    kSaitoh2010.sigma_y_GPa,
    kSaitoh2010.F_GPa,
    kSaitoh2010.n,
    Hardening::Swift};

// The cubic LJ crystal: C11, C12, C44 from the lattice sums of the LJ pair potential at its 0 K
// lattice constant (C11 = 341.23, C12 = C44 = 194.26 GPa); the plastic constants of Table 1.
inline constexpr MaterialPreset kLJCubic{
    "lj_cubic",
    "cubic: the LJ crystal's C11, C12, C44 from the lattice sums (0 K); the plastic constants of "
    "Table 1",
    0.0,  // E: cubic (C11, C12, C44)
    0.0,  // nu: cubic
    kSaitoh2010.sigma_y_GPa,
    kSaitoh2010.F_GPa,
    kSaitoh2010.n,
    Hardening::Swift,
    true};

// Every preset, in the order the prelude lists them.
const std::vector<MaterialPreset>& material_presets();
// The preset called `name`, or nullptr.
const MaterialPreset* find_material_preset(std::string_view name);

// One entry of a preset as the material table SPHStress and TLSPH take (keys are their parameter
// names). Numbers come with their unit: "GPa" for stresses (to be multiplied by the unit, e.g. by
// units.GPa in Lua) or "" for dimensionless ones; the hardening law is a string.
struct PresetField {
  std::string key;
  std::variant<double, std::string> value;
  std::string unit;
};
// E, nu, sigma_y, F, n, hardening, in that order (a cubic preset: C11, C12, C44 for E, nu).
std::vector<PresetField> preset_fields(const MaterialPreset& preset);

// Aluminium in the Lennard-Jones model (Halicioglu & Pound 1975), metal units.
struct LJAluminium {
  static constexpr double epsilon = 0.392;  // eV
  static constexpr double sigma = 2.620;    // Å
  static constexpr double cutoff = 6.55;    // Å, 2.5 sigma
  static constexpr double mass = 26.9815;   // amu
  static constexpr double a0 = 4.05996;     // Å, 0 K lattice constant with rc = 2.5 sigma
  static constexpr double atomic_volume = a0 * a0 * a0 / 4.0;  // Å³, fcc a0³/4
  static double rho0() { return mass / atomic_volume; }        // amu/Å³, 1.61273
  // Å, equivalent particle spacing Omega0^(1/3) = 2.5576 (as pow, the way the prelude takes it)
  static double spacing() { return std::pow(atomic_volume, 1.0 / 3.0); }
};

}  // namespace mdsph::material
