// Unit system: LAMMPS "metal" units inside (Å, ps, eV, amu, K; stress eV/Å³).
// Constants are those of docs/physics.md §0.
#pragma once

namespace mdsph::units {

inline constexpr double kMvv2e = 1.0364269e-4;        // amu·Å²/ps² → eV
inline constexpr double kFtm2v = 1.0 / kMvv2e;        // (eV/Å)/amu → Å/ps²
inline constexpr double kBoltzmann = 8.617333262e-5;  // eV/K
inline constexpr double kEvPerA3ToGPa = 160.2177;     // 1 eV/Å³ in GPa
inline constexpr double kGPa = 1.0 / kEvPerA3ToGPa;   // 1 GPa in eV/Å³
inline constexpr double kMetrePerSecond = 0.01;       // 1 m/s in Å/ps
inline constexpr double kFemtosecond = 1.0e-3;        // 1 fs in ps

}  // namespace mdsph::units
