// Unit system: LAMMPS "metal" units inside (Å, ps, eV, amu, K; stress eV/Å³). The one place the
// unit constants live: C++ code uses the k* constants, scenes the `units` table of the Lua prelude,
// which is unit_table() (docs/physics.md §0, docs/user-guide.md "Units").
#pragma once

#include <array>

namespace mdsph::units {

inline constexpr double kMvv2e = 1.0364269e-4;        // amu·Å²/ps² → eV
inline constexpr double kFtm2v = 1.0 / kMvv2e;        // (eV/Å)/amu → Å/ps²
inline constexpr double kBoltzmann = 8.617333262e-5;  // eV/K
// 1 eV/Å³ = 160.21766 GPa. Both directions are rounded to 7 digits (their product is
// 1 - 2.2e-7): outputs convert with kEvPerA3ToGPa, inputs (scenes, presets) with kGPa.
inline constexpr double kEvPerA3ToGPa = 160.2177;  // 1 eV/Å³ in GPa
inline constexpr double kGPa = 6.241509e-3;        // 1 GPa in eV/Å³
inline constexpr double kMetrePerSecond = 0.01;    // 1 m/s in Å/ps
inline constexpr double kFemtosecond = 1.0e-3;     // 1 fs in ps

// One unit of the scenes' `units` table: its value in metal units (5 * units.m_s = 0.05 Å/ps).
struct Unit {
  const char* name;
  double value;
};
inline constexpr std::array<Unit, 25> kUnitTable{{
    // length (Å)
    {"A", 1.0},
    {"nm", 10.0},
    {"um", 1.0e4},
    {"m", 1.0e10},
    // time (ps)
    {"ps", 1.0},
    {"fs", kFemtosecond},
    {"ns", 1.0e3},
    {"s", 1.0e12},
    // energy (eV), mass (amu), temperature (K)
    {"eV", 1.0},
    {"meV", 1.0e-3},
    {"amu", 1.0},
    {"K", 1.0},
    // stress / pressure (eV/Å³)
    {"eV_A3", 1.0},
    {"GPa", kGPa},
    {"MPa", 6.241509e-6},
    {"Pa", 6.241509e-12},
    {"bar", 6.241509e-7},
    // velocity (Å/ps)
    {"A_ps", 1.0},
    {"m_s", kMetrePerSecond},
    {"km_s", 10.0},
    // density (amu/Å³)
    {"amu_A3", 1.0},
    {"g_cm3", 1.0 / 1.660539},
    {"kg_m3", 1.0 / 1660.539},
    // force (eV/Å)
    {"eV_A", 1.0},
    {"nN", 1.0 / 1.602177},
}};

}  // namespace mdsph::units
