// The elastic-plastic solid of the SPH stress engines (SPHStress, TLSPH): one set-up from the
// material table (material_params.hpp) and one per-particle constitutive update, so both engines
// evaluate exactly the same law. Metal units (stress eV/Å³, density amu/Å³, speeds Å/ps).
#pragma once

#include <string>
#include <vector>

#include "engine/core/params.hpp"
#include "engine/core/particle_store.hpp"
#include "engine/core/sph_settings.hpp"
#include "engine/core/tensor.hpp"
#include "engine/material/constitutive.hpp"
#include "engine/material/cubic.hpp"
#include "engine/material/material_params.hpp"

namespace mdsph::material {

// The per-particle fields the update reads and writes: deviatoric stress S, equivalent plastic
// strain, yield flag (of the last increment), pressure and Cauchy stress sigma = -p I + S.
struct SolidFields {
  std::vector<Sym6>& S;
  std::vector<double>& eps_p;
  std::vector<int>& yielded;
  std::vector<double>& pressure;
  std::vector<Sym6>& stress;

  // The fields of the particle store (deviatoric_stress, plastic_strain, yielded, pressure,
  // stress), which the engine must have declared.
  static SolidFields of(ParticleStore& ps) {
    return {ps.get<Sym6>("deviatoric_stress"), ps.get<double>("plastic_strain"),
            ps.get<int>("yielded"), ps.get<double>("pressure"), ps.get<Sym6>("stress")};
  }
};

struct SolidMaterial {
  J2Material j2;  // a cubic material: E, nu of its isotropic equivalent (material_params.hpp)
  bool is_cubic = false;  // C11, C12, C44 given (docs/physics.md §5.7)
  CubicElastic cubic;
  bool tait = false;    // eos = "tait" (else linear)
  double tait_n = 7.0;  // exponent of the Tait/Murnaghan EOS

  // The material table (j2_schema: E, nu, hardening, ..., eos, tait_n), and the material read from
  // a table validated against it (ConfigError naming `owner` on a bad law).
  static ParamSchema schema() { return j2_schema(); }
  static SolidMaterial from_params(const ParamTable& p, const std::string& owner);

  // EOS pressure p(rho) (compression positive).
  double pressure(double rho, double rho0) const {
    const double K = is_cubic ? cubic.K() : j2.K();
    return tait ? pressure_tait(rho, rho0, K, tait_n) : pressure_linear(rho, rho0, K);
  }
  // Bulk sound speed c0 = sqrt(K/rho0) and longitudinal wave speed cL = sqrt((K + 4G/3)/rho0);
  // a cubic crystal: K = (C11 + 2 C12)/3 and the fastest wave of any direction,
  // cL = sqrt(CubicElastic::max_longitudinal_modulus() / rho0).
  double bulk_sound_speed(double rho0) const;
  double longitudinal_wave_speed(double rho0) const;
  // Set the scene's SPH wave speeds c0, cL (the resource sph_wave_speed) from this material.
  void publish_wave_speeds(SPHSettings& sph) const {
    sph.c0 = bulk_sound_speed(sph.rho0);
    sph.cL = longitudinal_wave_speed(sph.rho0);
  }

  // The constitutive update of particle i with velocity gradient L (1/ps) and density rho: when
  // `advance`, the Jaumann-rate Hooke predictor and J2 radial return over dt (S, eps_p, yielded
  // updated); then the EOS pressure and sigma = -p I + S. Returns sigma.
  Mat3 update(const SolidFields& f, std::size_t i, const Mat3& L, double rho, double rho0,
              double dt, bool advance) const {
    return advance_and_stress(f, i, rho, rho0, advance, [&](const Mat3& S_n, double eps_p_n) {
      return j2_update(S_n, eps_p_n, L, dt, j2);
    });
  }

  // The same for a cubic crystal whose axes are the rows of Q (the current orientation): the
  // cubic Jaumann predictor (cubic_jaumann_trial) and the J2 radial return with the Voigt shear
  // modulus G_V (j2.G()); then the EOS pressure with K = (C11 + 2 C12)/3 and sigma = -p I + S.
  Mat3 update_cubic(const SolidFields& f, std::size_t i, const Mat3& L, double rho, double rho0,
                    double dt, bool advance, const Mat3& Q) const {
    return advance_and_stress(f, i, rho, rho0, advance, [&](const Mat3& S_n, double eps_p_n) {
      return j2_return_map(cubic_jaumann_trial(S_n, L, cubic, Q, dt), eps_p_n, j2);
    });
  }

  // With `advance`, S, eps_p and yielded from `step(S_n, eps_p_n)` (a predictor and its return);
  // then the EOS pressure and sigma = -p I + S, stored and returned.
  template <class Step>
  Mat3 advance_and_stress(const SolidFields& f, std::size_t i, double rho, double rho0,
                          bool advance, Step&& step) const {
    Mat3 S = to_mat3(f.S[i]);
    if (advance) {
      const ReturnResult r = step(S, f.eps_p[i]);
      S = r.S;
      f.eps_p[i] += r.d_eps_p;
      f.yielded[i] = r.yielded ? 1 : 0;
      f.S[i] = to_sym6(S);
    }
    f.pressure[i] = pressure(rho, rho0);
    const Mat3 s = S - f.pressure[i] * Mat3::Identity();
    f.stress[i] = to_sym6(s);
    return s;
  }
};

}  // namespace mdsph::material
