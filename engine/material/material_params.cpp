#include "engine/material/material_params.hpp"

#include "engine/core/errors.hpp"
#include "engine/material/cubic.hpp"

namespace mdsph::material {

namespace {

// E and nu: required unless the material is cubic (C11, C12, C44 given instead).
ParamSpec isotropic(ParamSpec s) {
  s.optional = true;
  return s;
}
const char* const kEDoc = "Young's modulus (GPa: multiply by units.GPa)";
const char* const kNuDoc = "Poisson ratio";
const char* const kCubicKeys[] = {"C11", "C12", "C44"};

}  // namespace

ParamSchema j2_schema() {
  return {
      isotropic(p_real("E", std::nullopt, 1e-9, {}, "eV/Å³", kEDoc)),
      isotropic(p_real("nu", std::nullopt, -0.99, 0.4999, "", kNuDoc)),
      isotropic(p_real("C11", std::nullopt, {}, {}, "eV/Å³",
                       "cubic crystal: elastic constant C11 (GPa: multiply by units.GPa); C11, "
                       "C12, C44 replace E, nu (docs/physics.md §5.7)")),
      isotropic(p_real("C12", std::nullopt, {}, {}, "eV/Å³",
                       "cubic crystal: C12 (GPa: multiply by units.GPa)")),
      isotropic(p_real("C44", std::nullopt, {}, {}, "eV/Å³",
                       "cubic crystal: C44 (GPa: multiply by units.GPa)")),
      isotropic(p_string("orientation", std::nullopt,
                         "cubic crystal: the crystal axes [100], [010], [001] in the box frame, "
                         "three orthonormal rows (a rotation, det +1): {{1, 0, 0}, {0, 1, 0}, "
                         "{0, 0, 1}} (the default)")),
      p_choice("hardening", "swift", {"swift", "ludwik", "linear", "none"},
               "hardening law; none = elastic (no yield)"),
      p_real("sigma_y", 0.0, 0.0, {}, "eV/Å³", "initial yield stress (required unless none)"),
      p_real("n", 0.0, 0.0, 1.0, "", "hardening exponent (swift, ludwik)"),
      p_real("F", 0.0, 0.0, {}, "eV/Å³", "strength coefficient (swift, ludwik)"),
      p_real("H", 0.0, 0.0, {}, "eV/Å³", "hardening modulus (linear)"),
      p_real("sigma_max", 0.0, 0.0, {}, "eV/Å³", "cap on the flow stress (0 = none)"),
      p_choice("eos", "linear", {"linear", "tait"}, "equation of state"),
      p_real("tait_n", 7.0, 1e-3, 20.0, "", "exponent of the Tait/Murnaghan EOS"),
  };
}

bool cubic_from_params(const ParamTable& p, const std::string& owner, CubicElastic& out) {
  const auto& v = p.values();
  int given = 0;
  for (const char* k : kCubicKeys) given += int(v.count(k));
  const bool iso = v.count("E") || v.count("nu");
  if (given == 0) {
    if (v.count("orientation"))
      throw ConfigError(owner + ": orientation is for a cubic crystal; give C11, C12, C44 with it");
    for (const auto& [key, doc] : {std::pair{"E", kEDoc}, std::pair{"nu", kNuDoc}})
      if (!v.count(key))
        throw ConfigError(owner + ": parameter '" + key + "' (" +
                          std::string(type_name(ParamType::Real)) + ") is required: " + doc);
    return false;
  }
  if (iso)
    throw ConfigError(owner + ": give either E, nu (isotropic) or C11, C12, C44 (cubic), not both");
  for (const char* k : kCubicKeys)
    if (!v.count(k))
      throw ConfigError(owner + ": a cubic crystal needs C11, C12 and C44; " + k + " is missing");
  out.C11 = p.get_real("C11");
  out.C12 = p.get_real("C12");
  out.C44 = p.get_real("C44");
  out.Q0 = v.count("orientation") ? parse_orientation(p.get_string("orientation"), owner)
                                  : Mat3::Identity();
  check_cubic(out, owner);
  return true;
}

J2Material j2_from_params(const ParamTable& p, const std::string& owner) {
  J2Material m;
  CubicElastic c;
  if (cubic_from_params(p, owner, c)) {
    // The isotropic equivalent: bulk modulus K and the Voigt shear modulus G_V.
    const double K = c.K(), G = c.G_voigt();
    m.E = 9.0 * K * G / (3.0 * K + G);
    m.nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  } else {
    m.E = p.get_real("E");
    m.nu = p.get_real("nu");
  }
  hardening_from_name(p.get_string("hardening"), m.hardening);
  m.sigma_y = p.get_real("sigma_y");
  m.n = p.get_real("n");
  m.F = p.get_real("F");
  m.H = p.get_real("H");
  m.sigma_max = p.get_real("sigma_max");
  const std::string law = p.get_string("hardening");
  if (m.hardening != Hardening::None && !(m.sigma_y > 0))
    throw ConfigError(owner + ": hardening " + law +
                      " needs sigma_y > 0 (or hardening = \"none\" for an elastic solid)");
  if ((m.hardening == Hardening::Swift || m.hardening == Hardening::Ludwik) &&
      !(m.n > 0 && m.F > 0))
    throw ConfigError(owner + ": hardening " + law + " needs n > 0 and F > 0");
  if (m.hardening == Hardening::Swift && m.F <= m.sigma_y)
    throw ConfigError(owner + ": swift hardening needs F > sigma_y");
  return m;
}

}  // namespace mdsph::material
