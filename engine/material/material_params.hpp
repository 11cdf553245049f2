// The material parameters shared by the SPH stress engines (SPHStress, TLSPH): one schema and one
// parser, so every engine that takes `SPHStress(materials.saitoh2010)`-style tables checks them
// the same way. Stresses in eV/Å³ (Lua: multiply GPa by units.GPa).
#pragma once

#include <string>

#include "engine/core/params.hpp"
#include "engine/material/constitutive.hpp"
#include "engine/material/cubic.hpp"

namespace mdsph::material {

// E, nu (or C11, C12, C44, orientation), hardening, sigma_y, n, F, H, sigma_max, eos, tait_n.
ParamSchema j2_schema();
// Reads a table validated against j2_schema(); throws ConfigError naming `owner` when the
// hardening law lacks its parameters.
// A cubic material (C11, C12, C44 given instead of E, nu) gets E, nu of its isotropic equivalent
// (bulk modulus (C11 + 2 C12)/3, Voigt shear modulus (C11 - C12 + 3 C44)/5).
J2Material j2_from_params(const ParamTable& p, const std::string& owner);
// True, with `out` filled and checked (check_cubic), when the table gives C11, C12, C44; false
// for an isotropic table (E, nu). ConfigError naming `owner` for a mixed or incomplete one.
bool cubic_from_params(const ParamTable& p, const std::string& owner, CubicElastic& out);

}  // namespace mdsph::material
