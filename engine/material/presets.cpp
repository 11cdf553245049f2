#include "engine/material/presets.hpp"

#include "engine/core/units.hpp"
#include "engine/material/cubic.hpp"

namespace mdsph::material {

J2Material MaterialPreset::material() const {
  J2Material m;
  m.E = E_GPa * units::kGPa;
  m.nu = nu;
  if (cubic) {
    const LatticeConstants& c = lj_aluminium_constants();
    const CubicElastic ce{c.C11, c.C12, c.C44, Mat3::Identity()};
    const double K = ce.K(), G = ce.G_voigt();
    m.E = 9.0 * K * G / (3.0 * K + G);
    m.nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  }
  m.sigma_y = sigma_y_GPa * units::kGPa;
  m.F = F_GPa * units::kGPa;
  m.n = n;
  m.hardening = hardening;
  return m;
}

const std::vector<MaterialPreset>& material_presets() {
  static const std::vector<MaterialPreset> presets = {kSaitoh2010, kLJConsistent, kLJCubic};
  return presets;
}

const MaterialPreset* find_material_preset(std::string_view name) {
  for (const MaterialPreset& p : material_presets())
    if (name == p.name) return &p;
  return nullptr;
}

std::vector<PresetField> preset_fields(const MaterialPreset& p) {
  if (p.cubic) {
    const LatticeConstants& c = lj_aluminium_constants();
    return {{"C11", c.C11 / units::kGPa, "GPa"},
            {"C12", c.C12 / units::kGPa, "GPa"},
            {"C44", c.C44 / units::kGPa, "GPa"},
            {"sigma_y", p.sigma_y_GPa, "GPa"},
            {"F", p.F_GPa, "GPa"},
            {"n", p.n, ""},
            {"hardening", std::string(hardening_name(p.hardening)), ""}};
  }
  return {{"E", p.E_GPa, "GPa"},
          {"nu", p.nu, ""},
          {"sigma_y", p.sigma_y_GPa, "GPa"},
          {"F", p.F_GPa, "GPa"},
          {"n", p.n, ""},
          {"hardening", std::string(hardening_name(p.hardening)), ""}};
}

J2Material saitoh2010() {
  return kSaitoh2010.material();
}
J2Material lj_consistent() {
  return kLJConsistent.material();
}

}  // namespace mdsph::material
