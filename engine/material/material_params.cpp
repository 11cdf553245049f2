#include "engine/material/material_params.hpp"

#include "engine/core/errors.hpp"

namespace mdsph::material {

ParamSchema j2_schema() {
  return {
      p_real("E", std::nullopt, 1e-9, {}, "eV/Å³", "Young's modulus (GPa: multiply by units.GPa)"),
      p_real("nu", std::nullopt, -0.99, 0.4999, "", "Poisson ratio"),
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

J2Material j2_from_params(const ParamTable& p, const std::string& owner) {
  J2Material m;
  m.E = p.get_real("E");
  m.nu = p.get_real("nu");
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
