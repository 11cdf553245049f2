#include "engine/material/solid.hpp"

#include <cmath>

#include "engine/core/units.hpp"

namespace mdsph::material {

SolidMaterial SolidMaterial::from_params(const ParamTable& p, const std::string& owner) {
  SolidMaterial m;
  m.j2 = j2_from_params(p, owner);
  m.is_cubic = cubic_from_params(p, owner, m.cubic);
  m.tait = p.get_string("eos") == "tait";
  m.tait_n = p.get_real("tait_n");
  return m;
}

double SolidMaterial::bulk_sound_speed(double rho0) const {
  return std::sqrt(units::kFtm2v * (is_cubic ? cubic.K() : j2.K()) / rho0);
}

double SolidMaterial::longitudinal_wave_speed(double rho0) const {
  if (is_cubic) return std::sqrt(units::kFtm2v * cubic.max_longitudinal_modulus() / rho0);
  return std::sqrt(units::kFtm2v * (j2.K() + 4.0 * j2.G() / 3.0) / rho0);
}

}  // namespace mdsph::material
