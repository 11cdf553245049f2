#include "engine/sph/sph_force.hpp"

#include <cmath>
#include <sstream>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/units.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/artificial_terms.hpp"
#include "engine/sph/sph_pair.hpp"
#include "engine/sph/sph_pairs.hpp"
#include "engine/sph/sph_setup.hpp"

namespace mdsph {

ParamSchema SPHForce::schema() {
  ParamSchema s;
  sph::ArtificialTerms::add_viscosity_params(s, 1.0, 1.0);
  sph::ArtificialTerms::add_stress_params(s);
  s.push_back(
      p_real("hourglass", 0.0, 0.0, {}, "1/ps",
             "zero-energy-mode damping gamma (0 = off): each SPH pair gets -gamma mu w dv, with "
             "dv = v_i - v_j - (L_i + L_j)/2 (x_i - x_j) the part of the relative velocity the "
             "particles' velocity gradients do not explain, mu = m_i m_j/(m_i + m_j), w = "
             "W(r)/W(dp). Zero for any linear velocity field (rigid rotation included), higher "
             "order for smooth ones; a zig-zag mode decays at gamma times the sum of w over the "
             "counter-moving neighbours (6.8 gamma on a simple cubic lattice, h = 1.3 dp). "
             "Damps dynamic zero-energy modes; does not hold a statically loaded one (docs/"
             "results.md). Needs hourglass * dt <= 0.1. Equal and opposite."));
  s.push_back(p_bool(
      "correction", false,
      "angular-momentum-conserving corrected form (docs/physics.md §6.3): F_ij = V_i V_j (sigma_i "
      "B_i + sigma_j B_j) grad_i W_ij with the kernel correction B of SPHStress{correction "
      "= true}, so the internal torque vanishes (exactly with artificial_stress = false; "
      "the artificial stress term keeps the standard form)"));
  sph::TimeStepGuard::add_params(s);
  return s;
}

SPHForce::SPHForce(const ParamTable& p)
    : Engine(p),
      terms_(sph::ArtificialTerms::from_params(p, true)),
      hourglass_(p.get_real("hourglass")),
      correction_(p.get_bool("correction")),
      guard_(p) {}

void SPHForce::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("kind");
  access.reads("density");
  access.reads("stress");
  access.reads("neighbors");
  access.reads("force");
  access.accumulates("force");
  if (correction_) access.reads("kernel_correction");
  if (hourglass_ > 0) {
    access.reads("strain_rate");
    access.reads("spin");
  }
  access.reads("sph_wave_speed");      // viscosity and time-step guard
  access.provides("sph_pair_forces");  // on steps where a reader (TorqueScaling) runs
  access.needs_neighbors(access.sph().support(), "the kernel support 2h of sph{}");
  access.computes_pairs("SPH forces of the SPH-SPH pairs");
}

void SPHForce::setup(Scene& scene) {
  kernel_ = sph::scene_kernel(scene, name());
  sph::require_uniform_resolution(scene, name());
  sph::require_sph_pairs(scene, name());
  w_dp_ = kernel_.w(scene.sph.spacing);
  guard_.at_setup(scene, kernel_.h, name());
  if (hourglass_ * scene.dt > 0.1)
    throw ConfigError("SPHForce: hourglass = " + std::to_string(hourglass_) +
                      " 1/ps with dt = " + std::to_string(scene.dt) +
                      " ps damps zig-zag modes faster than the explicit step resolves (needs "
                      "hourglass * dt <= 0.1)");
}

void SPHForce::step(Scene& scene) {
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  const auto& m = ps.m();
  const auto& v = ps.v();
  const auto& rho = ps.get<double>("density");
  const auto& sigma = ps.get<Sym6>("stress");
  const int* kind = ps.kind().data();
  a_.resize(n);
  r_.resize(n);
  tensile_.resize(n);
  const sph::ArtificialTerms art = terms_;
  const bool as = art.stressed();
  const std::vector<Sym6>* correction = correction_ ? &ps.get<Sym6>("kernel_correction") : nullptr;
  parallel_for(n, [&](std::size_t i) {
    tensile_[i] = 0;
    if (kind[i] != 1) return;
    const Mat3 s = to_mat3(sigma[i]);
    a_[i] =
        correction_ ? Mat3(s * to_mat3((*correction)[i]) / rho[i]) : Mat3(s / (rho[i] * rho[i]));
    r_[i] = as ? art.stress_tensor(s, rho[i]) : Mat3::Zero();
    tensile_[i] = r_[i].squaredNorm() > 0;  // the artificial stress term is zero otherwise
  });
  const bool hg = hourglass_ > 0;
  if (hg) {  // L = D + W from SPHStress's strain rate and spin
    const auto& D = ps.get<Sym6>("strain_rate");
    const auto& w = ps.get<Vec3>("spin");
    L_.resize(n);
    parallel_for(n, [&](std::size_t i) {
      if (kind[i] != 1) return;
      Mat3 W;
      W << 0, -w[i][2], w[i][1], w[i][2], 0, -w[i][0], -w[i][1], w[i][0], 0;
      L_[i] = to_mat3(D[i]) + W;
    });
  }
  const double gamma = hourglass_ / units::kFtm2v;  // force = gamma mu w dv (eV/Å)
  const int threads = omp_get_max_threads();
  const sph::KernelTable k(kernel_);
  const double c0 = scene.sph.c0, w_dp = w_dp_;
  ScatterBuffer<Vec3> force(ps.f(), threads, scratch_);
  const bool corrected = correction_;
  Vec3* pair_log = nullptr;
  if (scene.demanded("sph_pair_forces")) {
    scene.sph_pair_forces.f.assign(scene.neighbors.pairs(), Vec3::Zero());
    pair_log = scene.sph_pair_forces.f.data();
  }
  const Scene::SPHPairs& pc = sph::pair_cache(scene, k);
  const double* pw = pc.w.data();
  const double* pdwr = pc.dwr.data();
  for_each_listed_pair(
      scene.neighbors, ps.x(), k.support() * k.support(), threads,
      [&](int t, std::size_t e, std::size_t i, std::size_t j, const Vec3& dx, double r2) {
        if (kind[i] != 1 || kind[j] != 1) return;
        const double w = pw[e];
        const Vec3 g = pdwr[e] * dx;
        const double pi = art.viscosity(v[i] - v[j], dx, r2, k.h, c0, 0.5 * (rho[i] + rho[j]));
        auto pair_force = [&](const Mat3& ai, const Mat3& aj) {
          if (!as) return sph::momentum_pair_force(m[i], m[j], ai, aj, Mat3::Zero(), pi, g);
          const double fn = art.stress_weight(w, w_dp);
          return sph::momentum_pair_force(m[i], m[j], ai, aj, fn * (r_[i] + r_[j]), pi, g);
        };
        // Corrected (docs/physics.md §6.3): V_i V_j (sigma_i B_i + sigma_j B_j) g, with a_ = sigma
        // B / rho.
        Vec3 fij = corrected ? pair_force(Mat3(a_[i] / rho[j]), Mat3(a_[j] / rho[i]))
                             : pair_force(a_[i], a_[j]);
        if (hg) {  // damp what the two velocity gradients do not explain
          const Vec3 dv = v[i] - v[j] - 0.5 * ((L_[i] + L_[j]) * dx);
          fij -= (gamma * m[i] * m[j] / (m[i] + m[j]) * w / w_dp) * dv;
        }
        if (pair_log) pair_log[e] = fij;
        Vec3* f = force.for_thread(t);
        f[i] += fij;
        f[j] -= fij;
      });
  force.reduce();
  guard_.after_forces(scene, kernel_.h, name());
}

}  // namespace mdsph
