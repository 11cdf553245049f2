#include "engine/sph/sph_stress.hpp"

#include <cmath>
#include <type_traits>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/units.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/sph_pairs.hpp"
#include "engine/sph/sph_setup.hpp"

namespace mdsph {

ParamSchema SPHStress::schema() {
  ParamSchema s = material::SolidMaterial::schema();
  s.push_back(
      p_bool("correction", true,
             "first-order kernel gradient correction (Randles-Libersky) of the velocity gradient: "
             "exact for linear velocity fields, also at free surfaces (false: the plain SPH "
             "gradient of the paper, which gives a rigidly rotating body a spurious strain rate)"));
  s.push_back(
      p_bool("atoms", true,
             "MD-SPH coupling (docs/physics.md §7.2): MD atoms count as neighbours in the velocity "
             "gradient (volume m/rho from SPHDensity). Only acts when the scene has atoms"));
  return s;
}

SPHStress::SPHStress(const ParamTable& p)
    : Engine(p),
      solid_(material::SolidMaterial::from_params(p, "SPHStress")),
      correction_(p.get_bool("correction")),
      couple_atoms_(p.get_bool("atoms")) {}

void SPHStress::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("kind");
  access.reads("density");
  access.reads("neighbors");
  access.writes("deviatoric_stress");
  access.writes("plastic_strain");
  access.writes("yielded");
  access.writes("pressure");
  access.writes("stress");
  if (correction_) access.writes("kernel_correction");
  if (solid_.is_cubic) access.writes("crystal_orientation");
  access.provides("strain_rate");
  access.provides("spin");
  access.writes("sph_wave_speed");  // c0, cL from the material, at setup
  access.needs_neighbors(access.sph().support(), "the kernel support 2h of sph{}");
}

void SPHStress::setup(Scene& scene) {
  kernel_ = sph::scene_kernel(scene, name());
  sph::require_uniform_resolution(scene, name());
  sph::require_sph_pairs(scene, name());
  solid_.publish_wave_speeds(scene.sph);
  if (solid_.is_cubic) {
    // Every SPH particle starts with the material's orientation; one already set (a checkpoint's
    // field, never the zero matrix of a new field) is kept.
    auto& Q = scene.particles.get<Mat3>("crystal_orientation");
    const auto& kind = scene.particles.kind();
    for (std::size_t i = 0; i < Q.size(); ++i)
      if (kind[i] == int(Kind::SPH) && Q[i].isZero(0.0)) Q[i] = solid_.cubic.Q0;
  }
  atoms_ = false;
  for (int k : scene.particles.kind()) atoms_ = atoms_ || (couple_atoms_ && k == int(Kind::MD));
  want_rate_ = scene.particles.has("strain_rate") ? scene.demand_flag("strain_rate") : nullptr;
}

void SPHStress::step(Scene& scene) {
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  const auto& m = ps.m();
  const auto& v = ps.v();
  const auto& rho = ps.get<double>("density");
  const int* kind = ps.kind().data();
  const int threads = omp_get_max_threads();
  const sph::KernelTable k(kernel_);
  const bool atoms = atoms_;

  // Pass 1: for each pair, grad_i W_ij = g; both partners get -(v_ij g^T) V_partner in the raw
  // velocity gradient and, with the correction, -(x_ij g^T) V_partner in the moment matrix.
  grad_.resize(n);
  if (correction_) moment_.resize(n);
  const double* pdwr = sph::pair_cache(scene, k).dwr.data();
  auto pass1 = [&](auto with_moment) {
    constexpr bool kMoment = decltype(with_moment)::value;
    ScatterBuffer<Mat3> grd(grad_, threads, scratch_grad_, kZeroTarget);
    ScatterBuffer<Mat3> mom(kMoment ? moment_ : grad_, kMoment ? threads : 1, scratch_moment_,
                            kMoment ? kZeroTarget : kKeepTarget);
    for_each_listed_pair(
        scene.neighbors, ps.x(), k.support() * k.support(), threads,
        [&](int t, std::size_t e, std::size_t i, std::size_t j, const Vec3& dx, double) {
          // SPH particles sum over SPH neighbours, and over atoms when coupled.
          const bool si = kind[i] == 1, sj = kind[j] == 1;
          if (!(si && sj) && !(atoms && (si || sj))) return;
          const Vec3 g = pdwr[e] * dx;
          const double vi = m[i] / rho[i], vj = m[j] / rho[j];
          const Mat3 vg = (v[i] - v[j]) * g.transpose();
          Mat3* gr = grd.for_thread(t);
          if (si) gr[i] -= vj * vg;
          if (sj) gr[j] -= vi * vg;
          if constexpr (kMoment) {
            const Mat3 xg = dx * g.transpose();
            Mat3* mo = mom.for_thread(t);
            if (si) mo[i] -= vj * xg;
            if (sj) mo[j] -= vi * xg;
          }
        });
    grd.reduce();
    if constexpr (kMoment) mom.reduce();
  };
  if (correction_)
    pass1(std::true_type{});
  else
    pass1(std::false_type{});

  // Pass 2: per particle, corrected gradient, constitutive update, stress.
  const material::SolidFields fields = material::SolidFields::of(ps);
  const material::SolidMaterial& solid = solid_;
  const double rho0 = scene.sph.rho0, dt = scene.dt;
  const bool advance = !scene.initial_pass;
  std::vector<Sym6>* correction = correction_ ? &ps.get<Sym6>("kernel_correction") : nullptr;
  L_.resize(n);
  std::vector<Mat3>* orientation = solid.is_cubic ? &ps.get<Mat3>("crystal_orientation") : nullptr;
  parallel_for(n, threads, [&](std::size_t i) {
    if (kind[i] != 1) {
      L_[i] = Mat3::Zero();
      return;
    }
    Mat3 L = grad_[i];
    if (correction_) {
      // Fall back to the uncorrected gradient where the neighbourhood is too incomplete.
      const double det = moment_[i].determinant();
      Mat3 B = Mat3::Identity();
      if (std::abs(det) > 1e-3) B = moment_[i].inverse();
      L = L * B;
      (*correction)[i] = to_sym6(B);
    }
    L_[i] = L;
    if (orientation) {  // cubic: the stiffness in the current axes, which then turn with W
      Mat3& Q = (*orientation)[i];
      solid.update_cubic(fields, i, L, rho[i], rho0, dt, advance, Q);
      if (advance) Q = material::rotate_with_spin(Q, L, dt);
    } else {
      solid.update(fields, i, L, rho[i], rho0, dt, advance);
    }
  });
  if (want_rate_ && *want_rate_) {  // L = D + W, W x = w x x
    auto& D = ps.get<Sym6>("strain_rate");
    auto& w = ps.get<Vec3>("spin");
    parallel_for(n, threads, [&](std::size_t i) {
      if (kind[i] != 1) return;
      const Mat3& L = L_[i];
      D[i] = to_sym6(0.5 * (L + L.transpose()));
      w[i] = 0.5 * Vec3(L(2, 1) - L(1, 2), L(0, 2) - L(2, 0), L(1, 0) - L(0, 1));
    });
  }
}

}  // namespace mdsph
