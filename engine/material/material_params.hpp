// The material parameters shared by the SPH stress engines (SPHStress, TLSPH): one schema and one
// parser, so every engine that takes `SPHStress(materials.saitoh2010)`-style tables checks them
// the same way. Stresses in eV/Å³ (Lua: multiply GPa by units.GPa).
#pragma once

#include <string>

#include "engine/core/params.hpp"
#include "engine/material/constitutive.hpp"

namespace mdsph::material {

// E, nu, hardening, sigma_y, n, F, H, sigma_max, eos, tait_n.
ParamSchema j2_schema();
// Reads a table validated against j2_schema(); throws ConfigError naming `owner` when the
// hardening law lacks its parameters.
J2Material j2_from_params(const ParamTable& p, const std::string& owner);

}  // namespace mdsph::material
