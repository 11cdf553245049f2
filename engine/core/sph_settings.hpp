// The SPH discretisation shared by all SPH engines of a scene, set by the Lua call sph{...}.
// Engines see it at declare() time (FieldAccess::sph), so they can state their neighbour cutoff.
#pragma once

#include <string>

namespace mdsph {

struct SPHSettings {
  bool defined = false;
  std::string kernel = "cubic_spline";  // cubic_spline | wendland_c2
  double spacing = 0;                   // Δx, initial particle spacing (Å)
  double h = 0;                         // smoothing length = h_factor · Δx (Å)
  double rho0 = 0;                      // reference density (amu/Å³)
  double support() const { return 2.0 * h; }
  // The resource "sph_wave_speed": written at setup by the engine that owns the material
  // (SPHStress, TLSPH), read by SPHForce and BridgeForce (viscosity) and the time-step guard.
  double c0 = 0;  // bulk sound speed sqrt(K/ρ0), Å/ps
  double cL = 0;  // P-wave speed sqrt((K + 4G/3)/ρ0), Å/ps
};

}  // namespace mdsph
