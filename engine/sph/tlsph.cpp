#include "engine/sph/tlsph.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/units.hpp"
#include "engine/neighbor/neighbor_list.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/artificial_terms.hpp"
#include "engine/sph/sph_pair.hpp"
#include "engine/sph/sph_setup.hpp"

namespace mdsph {

ParamSchema TLSPH::schema() {
  ParamSchema s = material::SolidMaterial::schema();
  s.push_back(p_real("hourglass", 10.0, 0.0, 1000.0, "",
                     "hourglass-control coefficient gamma (Ganzenmueller 2015; 0 = off)"));
  s.push_back(p_bool("midpoint", true,
                     "velocity gradient L = dF/dt F^-1 with F at mid-step (exact for rigid "
                     "rotation increments; false: F at the end of the step, a spurious strain "
                     "rate -omega^2 dt/2 under rotation)"));
  sph::ArtificialTerms::add_viscosity_params(s, 0.0, 0.0);
  sph::TimeStepGuard::add_params(s);
  return s;
}

TLSPH::TLSPH(const ParamTable& p)
    : Engine(p),
      solid_(material::SolidMaterial::from_params(p, "TLSPH")),
      midpoint_(p.get_bool("midpoint")),
      hourglass_(p.get_real("hourglass")),
      terms_(sph::ArtificialTerms::from_params(p, false)),
      guard_(p) {}

void TLSPH::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("kind");
  access.reads("force");
  access.writes("force");
  access.writes("density");
  access.writes("deviatoric_stress");
  access.writes("plastic_strain");
  access.writes("yielded");
  access.writes("pressure");
  access.writes("stress");
  access.writes("sph_wave_speed");  // c0, cL from the material, at setup
  // The reference configuration (setup) and the per-particle state of each step.
  access.writes("reference_position");
  access.writes("reference_volume");
  access.writes("reference_correction");
  access.writes("deformation_gradient");
  access.writes("deformation_rate");
  access.writes("velocity_gradient");
  access.writes("piola_stress_corrected");
  // TLSPH keeps its own reference pairs; a CellBinner listed with it (coupled engines) builds
  // at least the kernel support.
  access.needs_neighbors(access.sph().support());
}

void TLSPH::setup(Scene& scene) {
  kernel_ = sph::scene_kernel(scene, name());
  solid_.publish_wave_speeds(scene.sph);
  auto& ps = scene.particles;
  X_ = &ps.get<Vec3>("reference_position");
  V0_ = &ps.get<double>("reference_volume");
  B_ = &ps.get<Mat3>("reference_correction");
  F_ = &ps.get<Mat3>("deformation_gradient");
  Fdot_ = &ps.get<Mat3>("deformation_rate");
  L_ = &ps.get<Mat3>("velocity_gradient");
  A_ = &ps.get<Mat3>("piola_stress_corrected");
  build_reference(scene);
  auto& rho = scene.particles.get<double>("density");
  const auto& kind = scene.particles.kind();
  for (std::size_t i = 0; i < rho.size(); ++i)
    if (kind[i] == int(Kind::SPH)) rho[i] = scene.sph.rho0;
  guard_.at_setup(scene, kernel_.h, name());
}

// The reference configuration: X = the positions at setup, V0 = m / rho0, the reference pairs,
// and the correction B = M^-1.
void TLSPH::build_reference(Scene& scene) {
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  const int* kind = ps.kind().data();
  n_ref_ = n;
  std::vector<Vec3>& X = *X_;
  std::vector<double>& V0 = *V0_;
  std::vector<Mat3>& B = *B_;
  X = ps.x();
  rebuild_reference_pairs(scene);
  for (std::size_t i = 0; i < n; ++i)
    V0[i] = kind[i] == int(Kind::SPH) ? ps.m()[i] / scene.sph.rho0 : 0.0;
  std::vector<Mat3> M(n, Mat3::Zero());
  for_each_pair_in(ref_, [&](std::size_t p, std::size_t i, std::size_t j) {
    const Mat3 xg = ref_.X[p] * ref_.grad[p].transpose();  // (X_j - X_i) (x) grad_i W: same for j
    M[i] += V0[j] * xg;
    M[j] += V0[i] * xg;
  });
  for (std::size_t i = 0; i < n; ++i) {
    B[i] = Mat3::Identity();
    if (kind[i] != int(Kind::SPH)) continue;
    const double det = M[i].determinant();
    if (!(std::abs(det) > 1e-3)) {
      std::ostringstream os;
      os << "the reference neighbourhood is too incomplete for the gradient correction (det M = "
         << det << ", " << ref_.size() << " pairs in all); check the spacing and h_factor";
      throw NumericalError(name(), scene.step, ps.id()[i], os.str());
    }
    B[i] = M[i].inverse();
  }
}

// Reference pairs from a one-off neighbour list of the reference positions (periodic images
// explicit, so boxes shorter than the kernel support are exact).
void TLSPH::rebuild_reference_pairs(const Scene& scene) {
  const auto& ps = scene.particles;
  const int* kind = ps.kind().data();
  const sph::KernelTable k(kernel_);
  const double rc = k.support();
  NeighborList list;
  list.cutoff = rc;
  list.skin = 1e-6 * rc;
  std::vector<Vec3> x = ps.get<Vec3>("reference_position");  // a copy: build() wraps it
  list.build(scene.box, x, omp_get_max_threads());
  ref_.clear();
  for_each_list_entry(list, [&](std::size_t e, std::size_t i, std::size_t j) {
    if (kind[i] != int(Kind::SPH) || kind[j] != int(Kind::SPH)) return;
    const Vec3 X = x[j] + list.shift[list.image[e]] - x[i];
    const double r = X.norm();
    if (!(r < rc) || r == 0.0) return;
    ref_.add(i, j, X, k.grad(-X, r), k.w(r));  // grad_i W(X_i - X_j)
  });
  index_rows(ps.size());  // the pairs come in list-row order
  // Per-pair constants of the force pass: the hourglass weight W(|X|)/|X|^2 and |grad W|.
  hg_weight_.resize(ref_.size());
  grad_norm_.resize(ref_.size());
  for (std::size_t p = 0; p < ref_.size(); ++p) {
    hg_weight_[p] = ref_.w[p] / ref_.X[p].squaredNorm();
    grad_norm_[p] = ref_.grad[p].norm();
  }
}

// After a spatial sort: the reference pairs get the new indices, keep their orientation and data,
// and are regrouped by row (stable: a row keeps its pairs' order).
void TLSPH::reordered(Scene& scene, const std::vector<std::int32_t>& new_index_of_old) {
  for (auto& i : ref_.i) i = new_index_of_old[std::size_t(i)];
  for (auto& j : ref_.j) j = new_index_of_old[std::size_t(j)];
  std::vector<std::size_t> order(ref_.size());
  for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ref_.i[a] < ref_.i[b]; });
  auto apply = [&](auto& v) {
    auto copy = v;
    for (std::size_t p = 0; p < order.size(); ++p) v[p] = copy[order[p]];
  };
  apply(ref_.i), apply(ref_.j), apply(ref_.X), apply(ref_.grad), apply(ref_.w);
  apply(hg_weight_), apply(grad_norm_);
  index_rows(scene.particles.size());
}

void TLSPH::index_rows(std::size_t n) {
  // Row offsets: the pairs of particle i are ref_row_[i] .. ref_row_[i + 1].
  ref_row_.assign(n + 1, 0);
  for (std::size_t p = 0; p < ref_.size(); ++p) ++ref_row_[std::size_t(ref_.i[p]) + 1];
  for (std::size_t i = 0; i < n; ++i) ref_row_[i + 1] += ref_row_[i];
  for (std::size_t p = 1; p < ref_.size(); ++p)
    if (ref_.i[p] < ref_.i[p - 1])
      throw std::logic_error("TLSPH: reference pairs out of row order");
}

void TLSPH::step(Scene& scene) {
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  if (n_ref_ != n)
    throw ConfigError(name() + ": the particle count changed after setup (" +
                      std::to_string(n_ref_) + " -> " + std::to_string(n) +
                      "); total-Lagrangian SPH keeps its reference configuration");
  const auto& x = ps.x();
  const auto& v = ps.v();
  const auto& m = ps.m();
  const int* kind = ps.kind().data();
  const int threads = omp_get_max_threads();
  const std::vector<double>& V0 = *V0_;
  const std::vector<Mat3>& B = *B_;
  std::vector<Mat3>&F_s = *F_, &Fdot_s = *Fdot_, &L_s = *L_, &A_s = *A_;
  const std::vector<Vec3>& X0 = ref_.X;
  const std::vector<Vec3>& gw = ref_.grad;
  const Vec3 box_len = scene.box.length();
  const Vec3 inv_len = box_len.cwiseInverse();
  const std::array<bool, 3> periodic = scene.box.periodic;
  // Raw arrays for the pair loops (no reloads through the vectors between scattered writes).
  const Vec3 *xp = x.data(), *vp = v.data(), *X0p = X0.data(), *gp = gw.data();
  const double* V0p = V0.data();
  const std::size_t* rowp = ref_row_.data();
  const std::int32_t* pj = ref_.j.data();
  // Current separation x_j - x_i of reference pair p: the reference X plus the relative
  // displacement, taken as the nearest periodic image (positions may have been wrapped).
  auto current = [=](std::size_t p, std::size_t i, std::size_t j) {
    Vec3 d = xp[j] - xp[i] - X0p[p];
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) d[a] -= box_len[a] * std::nearbyint(d[a] * inv_len[a]);
    return Vec3(X0p[p] + d);
  };

  // Pass 1: raw deformation gradient and its rate (both partners get + V_partner x_ij (x) g).
  std::vector<Mat3>&Fraw = Fraw_, &Fdraw = Fdraw_;
  Fraw.resize(n);
  Fdraw.resize(n);
  {
    ScatterBuffer<Mat3> bf(Fraw, threads, scratch_mat_[0], kZeroTarget),
        bd(Fdraw, threads, scratch_mat_[1], kZeroTarget);
    // Rows of the reference pairs (all pairs of i together): i's sums stay in registers.
    parallel_ranges(n, threads, [&](int t, std::size_t i0, std::size_t i1) {
      Mat3* f = bf.for_thread(t);
      Mat3* fd = bd.for_thread(t);
      for (std::size_t i = i0; i < i1; ++i) {
        Mat3 fi = Mat3::Zero(), fdi = Mat3::Zero();
        const double vi = V0p[i];
        for (std::size_t p = rowp[i]; p < rowp[i + 1]; ++p) {
          const std::size_t j = std::size_t(pj[p]);
          const Vec3 g = gp[p];
          const Mat3 xg = current(p, i, j) * g.transpose();
          const Mat3 vg = (vp[j] - vp[i]) * g.transpose();
          const double vj = V0p[j];
          fi += vj * xg, fdi += vj * vg;
          f[j] += vi * xg, fd[j] += vi * vg;
        }
        f[i] += fi, fd[i] += fdi;
      }
    });
    bf.reduce();
    bd.reduce();
  }

  // Pass 2: per particle, F, L, constitutive update, Cauchy and Piola-Kirchhoff stress.
  auto& rho = ps.get<double>("density");
  const material::SolidFields fields{ps.get<Sym6>("deviatoric_stress"),
                                     ps.get<double>("plastic_strain"), ps.get<int>("yielded"),
                                     ps.get<double>("pressure"), ps.get<Sym6>("stress")};
  const material::SolidMaterial& solid = solid_;
  const double rho0 = scene.sph.rho0, dt = scene.dt;
  const bool advance = !scene.initial_pass;
  auto inverted = [&](std::size_t i) {
    const double J = (Fraw[i] * B[i]).determinant();
    return !(J > 0.0) || !std::isfinite(J);
  };
  const int bad = parallel_sum(n, threads, 0, [&](std::size_t i) {
    if (kind[i] != int(Kind::SPH) || inverted(i)) {  // atoms (and a failed particle): no state
      F_s[i] = Mat3::Identity(), Fdot_s[i] = Mat3::Zero(), L_s[i] = Mat3::Zero();
      A_s[i] = Mat3::Zero();
      return kind[i] == int(Kind::SPH) ? 1 : 0;
    }
    const Mat3 F = Fraw[i] * B[i];
    const double J = F.determinant();
    const Mat3 Finv = F.inverse();
    // L = dF/dt F^-1 with F at the middle of the step (the velocities are the mid-step ones):
    // a rigid rotation increment then gives an exactly antisymmetric L (the Cayley transform),
    // where F at the end of the step would give a spurious D of -omega^2 dt / 2.
    const Mat3 Fdot = Fdraw[i] * B[i];
    const Mat3 L =
        advance && midpoint_ ? Mat3(Fdot * (F - 0.5 * dt * Fdot).inverse()) : Mat3(Fdot * Finv);
    F_s[i] = F, Fdot_s[i] = Fdot, L_s[i] = L;
    rho[i] = rho0 / J;
    const Mat3 s = solid.update(fields, i, L, rho[i], rho0, dt, advance);
    A_s[i] = J * s * Finv.transpose() * B[i].transpose();
    return 0;
  });
  if (bad > 0)
    for (std::size_t i = 0; i < n; ++i)
      if (kind[i] == int(Kind::SPH) && inverted(i))
        throw NumericalError(name(), scene.step, ps.id()[i],
                             "det F = " + std::to_string(Fraw[i].determinant()) +
                                 " <= 0: the particle's neighbourhood is inverted (time step too "
                                 "large, or deformation too large for total-Lagrangian SPH)");

  // Pass 3: pair forces (stress, hourglass control, viscosity), equal and opposite.
  const double hg = 0.5 * hourglass_ * solid_.j2.E, h = kernel_.h, c0 = scene.sph.c0;
  const sph::ArtificialTerms art = terms_;
  const bool viscous = art.viscous();
  ScatterBuffer<Vec3> force(ps.f(), threads, scratch_vec_);
  const Mat3 *Ap = A_s.data(), *Fp = F_s.data();
  const double *hwp = hg_weight_.data(), *gnp = grad_norm_.data(), *mp = m.data(),
               *rhop = rho.data();
  parallel_ranges(n, threads, [&](int t, std::size_t i0, std::size_t i1) {
    Vec3* f = force.for_thread(t);
    for (std::size_t i = i0; i < i1; ++i) {
      Vec3 fi = Vec3::Zero();
      for (std::size_t p = rowp[i]; p < rowp[i + 1]; ++p) {
        const std::size_t j = std::size_t(pj[p]);
        const double vv = V0p[i] * V0p[j];
        Vec3 fij = vv * ((Ap[i] + Ap[j]) * gp[p]);
        if (hg > 0 || viscous) {
          const Vec3 xij = current(p, i, j);
          const double r2 = xij.squaredNorm();
          const double inv_r = 1.0 / std::sqrt(r2);
          const Vec3 e = inv_r * xij;
          if (hg > 0) {
            // Parts of x_ij that the linear fields of i and j do not predict, along the pair:
            // (x_ij - F_i X) . e + (x_ij - F_j X) . e, with x_ij . e = r.
            const double d = 2.0 * r2 * inv_r - ((Fp[i] + Fp[j]) * X0p[p]).dot(e);
            fij += (hg * vv * hwp[p] * d) * e;
          }
          if (viscous) {
            const double pv =
                art.viscosity(vp[i] - vp[j], -xij, r2, h, c0, 0.5 * (rhop[i] + rhop[j]));
            // grad_i W along the current separation, with the reference magnitude |W'(|X|)|.
            fij -= (mp[i] * mp[j] * units::kMvv2e * pv * gnp[p]) * e;
          }
        }
        fi += fij;
        f[j] -= fij;
      }
      f[i] += fi;
    }
  });
  force.reduce();
  guard_.after_forces(scene, kernel_.h, name());
}

}  // namespace mdsph
