#include "engine/sph/tlsph.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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

namespace {
// Current separation x_j - x_i of reference pair p: the reference X plus the relative
// displacement, taken as the nearest periodic image (positions may have been wrapped).
struct CurrentSeparation {
  const Vec3 *x, *X0;
  Vec3 box_len, inv_len;
  std::array<bool, 3> periodic;
  Vec3 operator()(std::size_t p, std::size_t i, std::size_t j) const {
    Vec3 d = x[j] - x[i] - X0[p];
    // nearbyint(d inv_len) is 0 for |d| < half the box: skip the rounding call there (same value).
    for (int a = 0; a < 3; ++a)
      if (periodic[a] && std::abs(d[a] * inv_len[a]) >= 0.5)
        d[a] -= box_len[a] * std::nearbyint(d[a] * inv_len[a]);
    return Vec3(X0[p] + d);
  }
};
// A one-off neighbour list of the reference positions x (wrapped by the build) within rc.
NeighborList reference_list(const Scene& scene, std::vector<Vec3>& x, double rc) {
  NeighborList list;
  list.cutoff = rc;
  list.skin = 1e-6 * rc;
  list.build(scene.box, x, omp_get_max_threads());
  return list;
}
}  // namespace

ParamSchema TLSPH::schema() {
  ParamSchema s = material::SolidMaterial::schema();
  s.push_back(p_real("hourglass", 10.0, 0.0, 1000.0, "",
                     "hourglass-control coefficient gamma (Ganzenmueller 2015; 0 = off)"));
  s.push_back(p_bool("midpoint", true,
                     "velocity gradient L = dF/dt F^-1 with F at mid-step (exact for rigid "
                     "rotation increments; false: F at the end of the step, a spurious strain "
                     "rate -omega^2 dt/2 under rotation)"));
  s.push_back(p_bool("mts", false,
                     "multiple time stepping: each particle's stress and pair forces every s_i "
                     "steps (s_i a power of two from its CFL limit mts_cfl h_i / c_L, no larger "
                     "than its neighbours'), applied as impulses of s_i dt (impulse r-RESPA; "
                     "momentum exact). false: every step"));
  s.push_back(
      p_int("max_stride", 16, 1, 1024, "steps", "mts: the largest stride s_i (a power of two)"));
  s.push_back(p_real("mts_cfl", 0.25, 0.01, 1.0, "",
                     "mts: Courant factor that sets the strides, s_i dt <= mts_cfl h_i / c_L "
                     "(the guard's cfl still checks s_i dt)"));
  s.push_back(p_bool("adapt_strides", true,
                     "mts: every max_stride steps a particle's stride halves where s_i dt > "
                     "cfl h_i / (c_L + 2 |v_i|) (its speed may double before the next choice) and "
                     "doubles back, up to its rest stride, where twice its stride would pass; "
                     "each change is logged. false: the strides of the setup throughout"));
  s.push_back(
      p_bool("atom_partners", false,
             "MD-SPH interfaces: the MD atoms within 2h of an SPH particle in the reference "
             "configuration are neighbours of its deformation gradient (kinematics only: "
             "BridgeForce gives the forces between them), so F next to the atoms is a "
             "centred estimate instead of a one-sided one; false: SPH neighbours only"));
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
      guard_(p) {
  mts_ = p.get_bool("mts");
  max_stride_ = p.get_int("max_stride");
  adapt_ = p.get_bool("adapt_strides");
  mts_cfl_ = p.get_real("mts_cfl");
  atom_partners_ = p.get_bool("atom_partners");
  if ((max_stride_ & (max_stride_ - 1)) != 0)
    throw ConfigError("TLSPH: max_stride must be a power of two (1, 2, 4, ...), got " +
                      std::to_string(max_stride_));
}

void TLSPH::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("kind");
  access.reads("force");
  access.accumulates("force");
  access.writes_part("density");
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
  access.writes_part("smoothing_length");  // 0 entries (not given by the scene) become the sph{} h
  if (mts_) access.writes("time_stride");
  if (mts_) access.writes("time_level");
  // TLSPH keeps its own reference pairs; a CellBinner listed with it (coupled engines) builds
  // at least the kernel support.
  access.needs_neighbors(access.sph().support(), "the kernel support 2h of sph{}");
  access.computes_pairs("SPH forces of the SPH-SPH pairs");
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
  h_ = &ps.get<double>("smoothing_length");
  graded_ = false;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind()[i] != int(Kind::SPH)) continue;
    double& hi = (*h_)[i];
    if (hi == 0.0) hi = kernel_.h;
    graded_ = graded_ || hi != kernel_.h;
  }
  build_reference(scene);
  // The atoms carry no state of this engine: F = I, no rate, no stress (never updated).
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind()[i] != int(Kind::SPH)) {
      (*F_)[i] = Mat3::Identity();
      (*Fdot_)[i] = (*L_)[i] = (*A_)[i] = Mat3::Zero();
    }
  if (mts_) {
    stride_ = &ps.get<int>("time_stride");
    level_ = &ps.get<int>("time_level");
    choose_strides(scene);
    index_schedule(scene);
  }
  auto& rho = scene.particles.get<double>("density");
  const auto& kind = scene.particles.kind();
  for (std::size_t i = 0; i < rho.size(); ++i)
    if (kind[i] == int(Kind::SPH)) rho[i] = scene.sph.rho0;
  if (graded_ || mts_)
    sph::check_time_step(scene, *h_, mts_ ? stride_ : nullptr, guard_.cfl, false, name());
  else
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
  for (std::size_t p = 0; p < atom_ref_.size(); ++p)
    M[std::size_t(atom_ref_.i[p])] +=
        atom_volume_[p] * atom_ref_.X[p] * atom_ref_.grad[p].transpose();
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
  if (graded_) {
    build_graded_pairs(scene);
  } else {
    pair_h_.clear();
    build_uniform_pairs(scene);
  }
  build_atom_pairs(scene);
  // Per-pair constants of the force pass: the hourglass weight W(|X|)/|X|^2 and |grad W|.
  hg_weight_.resize(ref_.size());
  grad_norm_.resize(ref_.size());
  for (std::size_t p = 0; p < ref_.size(); ++p) {
    hg_weight_[p] = ref_.w[p] / ref_.X[p].squaredNorm();
    grad_norm_[p] = ref_.grad[p].norm();
  }
}

void TLSPH::build_uniform_pairs(const Scene& scene) {
  const auto& ps = scene.particles;
  const int* kind = ps.kind().data();
  const sph::KernelTable k(kernel_);
  const double rc = k.support();
  std::vector<Vec3> x = ps.get<Vec3>("reference_position");  // a copy: build() wraps it
  const NeighborList list = reference_list(scene, x, rc);
  ref_.clear();
  for_each_list_entry(list, [&](std::size_t e, std::size_t i, std::size_t j) {
    if (kind[i] != int(Kind::SPH) || kind[j] != int(Kind::SPH)) return;
    const Vec3 X = x[j] + list.shift[list.image[e]] - x[i];
    const double r = X.norm();
    if (!(r < rc) || r == 0.0) return;
    ref_.add(i, j, X, k.grad(-X, r), k.w(r));  // grad_i W(X_i - X_j)
  });
  index_rows(ps.size());  // the pairs come in list-row order
}

// atom_partners: the (SPH particle, atom) pairs of the reference configuration within the sph{}
// kernel support; the SPH particle must be of the finest level (its h the sph{} h).
void TLSPH::build_atom_pairs(const Scene& scene) {
  atom_ref_.clear();
  atom_volume_.clear();
  if (!atom_partners_) return;
  const auto& ps = scene.particles;
  const int* kind = ps.kind().data();
  const sph::KernelTable k(kernel_);
  const double rc = k.support();
  std::vector<Vec3> x = ps.get<Vec3>("reference_position");  // a copy: build() wraps it
  const NeighborList list = reference_list(scene, x, rc);
  struct Found {
    std::size_t s, a;
    Vec3 X;
  };
  std::vector<Found> found;
  for_each_list_entry(list, [&](std::size_t e, std::size_t i, std::size_t j) {
    const bool si = kind[i] == int(Kind::SPH), sj = kind[j] == int(Kind::SPH);
    if (si == sj) return;
    const Vec3 X = x[j] + list.shift[list.image[e]] - x[i];  // from i to j
    if (!(X.norm() < rc)) return;
    found.push_back(si ? Found{i, j, X} : Found{j, i, Vec3(-X)});
  });
  std::stable_sort(found.begin(), found.end(),
                   [](const Found& u, const Found& v) { return u.s < v.s; });
  for (const Found& f : found) {
    if ((*h_)[f.s] != kernel_.h)
      throw ConfigError(name() + ": atom_partners: SPH particle id " +
                        std::to_string(ps.id()[f.s]) + " (smoothing length " +
                        std::to_string((*h_)[f.s]) +
                        " Å) is within 2h of an atom; the atoms must border the finest level, "
                        "whose h is the sph{} h (" +
                        std::to_string(kernel_.h) + " Å)");
    const double r = f.X.norm();
    atom_ref_.add(f.s, f.a, f.X, k.grad(-f.X, r), k.w(r));
    atom_volume_.push_back(ps.m()[f.a] / scene.sph.rho0);
  }
}

// Graded resolution: the particles are grouped by their smoothing length (the levels); for each
// pair of levels (a, b) one neighbour list with the cutoff 2 h_ab = h_a + h_b over the particles
// of the two levels that can reach each other, so no list has the coarsest level's cutoff for
// the fine particles. The pairs are then put in row order (stable).
void TLSPH::build_graded_pairs(const Scene& scene) {
  const auto& ps = scene.particles;
  const std::size_t n = ps.size();
  const int* kind = ps.kind().data();
  const std::vector<double>& hs = *h_;
  const std::vector<Vec3>& X = ps.get<Vec3>("reference_position");
  std::vector<double> levels;
  for (std::size_t i = 0; i < n; ++i)
    if (kind[i] == int(Kind::SPH) && std::find(levels.begin(), levels.end(), hs[i]) == levels.end())
      levels.push_back(hs[i]);
  std::sort(levels.begin(), levels.end());
  std::vector<int> level(n, -1);
  std::vector<Vec3> lo(levels.size(), Vec3::Constant(1e300)),
      hi(levels.size(), Vec3::Constant(-1e300));
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != int(Kind::SPH)) continue;
    const int l = int(std::lower_bound(levels.begin(), levels.end(), hs[i]) - levels.begin());
    level[i] = l;
    lo[l] = lo[l].cwiseMin(X[i]), hi[l] = hi[l].cwiseMax(X[i]);
  }
  struct Found {
    std::int32_t i, j;
    Vec3 X, grad;
    double w, h;
  };
  std::vector<Found> found;
  const int threads = omp_get_max_threads();
  for (int a = 0; a < int(levels.size()); ++a)
    for (int b = a; b < int(levels.size()); ++b) {
      const double hab = 0.5 * (levels[a] + levels[b]);
      const sph::KernelTable k(sph::Kernel{kernel_.type, hab});
      const double rc = k.support();
      // The particles of level a near level b's bounding box and vice versa (all of them when
      // a == b); periodic axes are not pruned.
      auto near = [&](std::size_t i, int other) {
        for (int d = 0; d < 3; ++d)
          if (!scene.box.periodic[d] &&
              (X[i][d] < lo[other][d] - rc || X[i][d] > hi[other][d] + rc))
            return false;
        return true;
      };
      std::vector<std::size_t> idx;
      for (std::size_t i = 0; i < n; ++i)
        if ((level[i] == a && (a == b || near(i, b))) || (level[i] == b && near(i, a)))
          idx.push_back(i);
      if (idx.size() < 2 && a != b) continue;
      std::vector<Vec3> x(idx.size());
      for (std::size_t q = 0; q < idx.size(); ++q) x[q] = X[idx[q]];
      NeighborList list;
      list.cutoff = rc;
      list.skin = 1e-6 * rc;
      list.build(scene.box, x, threads);  // wraps x
      for_each_list_entry(list, [&](std::size_t e, std::size_t qi, std::size_t qj) {
        const std::size_t i = idx[qi], j = idx[qj];
        const bool wanted =
            a == b ? level[i] == a && level[j] == a
                   : (level[i] == a && level[j] == b) || (level[i] == b && level[j] == a);
        if (!wanted) return;
        const Vec3 Xij = x[qj] + list.shift[list.image[e]] - x[qi];
        const double r = Xij.norm();
        if (!(r < rc) || r == 0.0) return;
        found.push_back({std::int32_t(i), std::int32_t(j), Xij, k.grad(-Xij, r), k.w(r), hab});
      });
    }
  std::stable_sort(found.begin(), found.end(),
                   [](const Found& u, const Found& v) { return u.i < v.i; });
  ref_.clear();
  pair_h_.clear();
  for (const Found& f : found) {
    ref_.add(std::size_t(f.i), std::size_t(f.j), f.X, f.grad, f.w);
    pair_h_.push_back(f.h);
  }
  index_rows(n);
}

// Multiple time stepping: the level stride of particle i is the largest power of two s <=
// max_stride with s dt <= mts_cfl h_i / c_L; its element's stride s_i is the smallest level
// stride among i and its reference neighbours, so every force on a particle is evaluated at
// least as often as its own level asks.
void TLSPH::choose_strides(Scene& scene) {
  const auto& ps = scene.particles;
  std::vector<int>& level = *level_;
  for (std::size_t i = 0; i < ps.size(); ++i)
    level[i] = ps.kind()[i] == int(Kind::SPH) ? rest_level((*h_)[i], scene) : 1;
  strides_from_levels();  // a restart gives back the checkpoint's levels and strides afterwards
}

// The largest power of two s <= max_stride with s dt <= mts_cfl h / c_L.
int TLSPH::rest_level(double h, const Scene& scene) const {
  const double limit = mts_cfl_ * h / scene.sph.cL;
  int s = 1;
  while (2 * s <= max_stride_ && 2 * s * scene.dt <= limit) s *= 2;
  return s;
}

// The element stride s_i: the smallest level among i and its reference neighbours.
void TLSPH::strides_from_levels() {
  const std::vector<int>& level = *level_;
  std::vector<int>& stride = *stride_;
  stride = level;
  for (std::size_t p = 0; p < ref_.size(); ++p) {
    const std::size_t i = std::size_t(ref_.i[p]), j = std::size_t(ref_.j[p]);
    stride[i] = std::min(stride[i], level[j]);
    stride[j] = std::min(stride[j], level[i]);
  }
}

// At a step where every element was just evaluated (a multiple of max_stride), between the
// element update (which closes each element's interval of its old s_i) and the forces (impulses
// of the new s_i): a particle's level halves while s dt > cfl h / (c_L + 2 |v|), and doubles,
// up to its rest level, where 2 s dt <= cfl h / (c_L + 2 |v|). The factor 2 on |v| is the
// lookahead (the speed may double before the next choice) and the hysteresis (a level that
// just halved doubles back only at under half the speed). Returns whether any stride changed.
bool TLSPH::adapt_strides(Scene& scene) {
  const auto& ps = scene.particles;
  const std::size_t n = ps.size();
  std::vector<int>& level = *level_;
  const double cL = scene.sph.cL, dt = scene.dt, cfl = guard_.cfl;
  std::size_t shrunk = 0, grown = 0;
  double fastest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind()[i] != int(Kind::SPH)) continue;
    const double speed = ps.v()[i].norm();
    const double limit = cfl * (*h_)[i] / (cL + 2.0 * speed);
    int s = level[i];
    while (s > 1 && s * dt > limit) s /= 2;
    if (s == level[i] && s < rest_level((*h_)[i], scene) && 2 * s * dt <= limit) s *= 2;
    if (s < level[i]) ++shrunk, fastest = std::max(fastest, speed);
    if (s > level[i]) ++grown;
    level[i] = s;
  }
  if (shrunk == 0 && grown == 0) return false;
  strides_from_levels();
  index_schedule(scene);
  ++stride_changes_;
  if (stride_changes_ == 1 || scene.step >= last_logged_ + 1000) {
    std::map<int, std::size_t> count;
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind()[i] == int(Kind::SPH)) ++count[(*stride_)[i]];
    std::ostringstream os;
    os << name() << ": step " << scene.step << ": mts strides re-chosen (" << shrunk
       << " levels halved";
    if (shrunk > 0) os << ", the fastest at |v| = " << fastest << " Å/ps";
    os << "; " << grown << " doubled back); elements per stride:";
    for (const auto& [s, c] : count) os << " " << c << " at " << s << " dt";
    if (stride_changes_ > 1)
      os << " (" << stride_changes_ << " changes so far; one logged per 1000 steps)";
    scene.log.push_back(os.str());
    last_logged_ = scene.step;
  }
  return true;
}

void TLSPH::finish(Scene& scene) {
  if (stride_changes_ > 1)
    scene.log.push_back(name() + ": the mts strides changed at " + std::to_string(stride_changes_) +
                        " steps of this run");
}

std::vector<std::string> TLSPH::plan_notes(const Scene& scene) const {
  if (!mts_ || stride_ == nullptr) return {};
  // Particles per (smoothing length, element stride): each level and the strides it runs on.
  std::map<std::pair<double, int>, std::size_t> count;
  const auto& ps = scene.particles;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind()[i] == int(Kind::SPH)) ++count[{(*h_)[i], (*stride_)[i]}];
  std::vector<std::string> out{"mts strides (particles at h, element stride):"};
  for (const auto& [key, c] : count) {
    std::ostringstream os;
    os << "  h " << key.first << " Å: " << c << " at " << key.second << " dt";
    out.push_back(os.str());
  }
  return out;
}

void TLSPH::index_schedule(const Scene& scene) {
  const std::size_t n = scene.particles.size();
  const int* kind = scene.particles.kind().data();
  const std::vector<int>& stride = *stride_;
  pair_stride_.resize(ref_.size());
  std::vector<int> row_min(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    row_min[i] = stride[i];
    for (std::size_t p = ref_row_[i]; p < ref_row_[i + 1]; ++p) {
      pair_stride_[p] = std::min(stride[i], stride[std::size_t(ref_.j[p])]);
      row_min[i] = std::min(row_min[i], pair_stride_[p]);
    }
  }
  row_order_.clear();
  elem_order_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != int(Kind::SPH)) continue;
    elem_order_.push_back(std::int32_t(i));
    if (ref_row_[i + 1] > ref_row_[i]) row_order_.push_back(std::int32_t(i));
  }
  std::stable_sort(row_order_.begin(), row_order_.end(),
                   [&](std::int32_t a, std::int32_t b) { return row_min[a] < row_min[b]; });
  std::stable_sort(elem_order_.begin(), elem_order_.end(),
                   [&](std::int32_t a, std::int32_t b) { return stride[a] < stride[b]; });
  unit_stride_ = false;
  for (const std::int32_t i : elem_order_) unit_stride_ = unit_stride_ || stride[i] == 1;
  due_rows_.clear(), due_elems_.clear();
  for (long s = 1; s <= max_stride_; s *= 2) {
    std::size_t r = 0, e = 0;
    while (r < row_order_.size() && row_min[row_order_[r]] <= s) ++r;
    while (e < elem_order_.size() && stride[elem_order_[e]] <= s) ++e;
    due_rows_.push_back(r), due_elems_.push_back(e);
  }
}

// After a spatial sort: the reference pairs get the new indices, keep their orientation and data,
// and are regrouped by row (stable: a row keeps its pairs' order).
namespace {

// Renumbers a pair list's partners after a particle reorder and returns the permutation that
// puts its pairs back in row order (stable: a row's pairs keep their order).
template <class Pairs>
std::vector<std::size_t> renumber_rows(Pairs& pairs,
                                       const std::vector<std::int32_t>& new_index_of_old) {
  for (auto& i : pairs.i) i = new_index_of_old[std::size_t(i)];
  for (auto& j : pairs.j) j = new_index_of_old[std::size_t(j)];
  std::vector<std::size_t> order(pairs.size());
  for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pairs.i[a] < pairs.i[b]; });
  return order;
}

// v[p] = v_before[order[p]].
template <class Vec>
void permute(Vec& v, const std::vector<std::size_t>& order) {
  const Vec copy = v;
  for (std::size_t p = 0; p < order.size(); ++p) v[p] = copy[order[p]];
}

}  // namespace

void TLSPH::reordered(Scene& scene, const std::vector<std::int32_t>& new_index_of_old) {
  // A reorder before this engine's setup (CellBinner{sort_every} sorts at its own setup, which
  // comes first): the reference is built afterwards from the sorted particles.
  if (n_ref_ == 0) return;
  const std::vector<std::size_t> order = renumber_rows(ref_, new_index_of_old);
  permute(ref_.i, order), permute(ref_.j, order), permute(ref_.X, order);
  permute(ref_.grad, order), permute(ref_.w, order);
  permute(hg_weight_, order), permute(grad_norm_, order);
  if (graded_) permute(pair_h_, order);
  if (!atom_ref_.empty()) {
    const std::vector<std::size_t> ao = renumber_rows(atom_ref_, new_index_of_old);
    permute(atom_ref_.i, ao), permute(atom_ref_.j, ao), permute(atom_ref_.X, ao);
    permute(atom_ref_.grad, ao), permute(atom_ref_.w, ao), permute(atom_volume_, ao);
  }
  index_rows(scene.particles.size());
  if (mts_) index_schedule(scene);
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
  const std::size_t n = scene.particles.size();
  if (n_ref_ != n)
    throw ConfigError(name() + ": the particle count changed after setup (" +
                      std::to_string(n_ref_) + " -> " + std::to_string(n) +
                      "); total-Lagrangian SPH keeps its reference configuration");
  if (mts_)
    pass<true>(scene);
  else
    pass<false>(scene);
}

// One step of TLSPH, in three passes over the reference pairs. With multiple time stepping
// (kMts) it is restricted to what is due: element i (its stress and the forces it exerts on its
// neighbours) is due when the step is a multiple of its stride s_i, a pair when either partner's
// element is; forces are impulses of s dt, each equal and opposite. Without, every stride is 1
// and everything is due at every step. An element on stride 1 takes its rate dF/dt from the
// velocities, one on a longer stride from the change of F over its interval.
template <bool kMts>
void TLSPH::pass(Scene& scene) {
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  const long step = scene.step;
  std::size_t level = 0;  // step is a multiple of 2^level (capped at max_stride)
  if constexpr (kMts)
    while ((1L << (level + 1)) <= max_stride_ && step % (1L << (level + 1)) == 0) ++level;
  std::size_t rows = kMts ? due_rows_[level] : n;
  const std::size_t elems = kMts ? due_elems_[level] : n;
  if (rows == 0 && elems == 0) return;  // no element is due at this step
  const auto& x = ps.x();
  const auto& v = ps.v();
  const auto& m = ps.m();
  const int* kind = ps.kind().data();
  const int threads = omp_get_max_threads();
  const std::vector<double>& V0 = *V0_;
  const std::vector<Mat3>& B = *B_;
  std::vector<Mat3>&F_s = *F_, &Fdot_s = *Fdot_, &L_s = *L_, &A_s = *A_;
  const Vec3 box_len = scene.box.length();
  const Vec3 inv_len = box_len.cwiseInverse();
  const std::array<bool, 3> periodic = scene.box.periodic;
  // Raw arrays for the pair loops (no reloads through the vectors between scattered writes).
  const Vec3 *xp = x.data(), *vp = v.data(), *X0p = ref_.X.data(), *gp = ref_.grad.data();
  const double* V0p = V0.data();
  const std::size_t* rowp = ref_row_.data();
  const std::int32_t* pj = ref_.j.data();
  // The rows and elements in stride order (kMts; re-read after adapt_strides), else in index
  // order; their strides.
  const std::int32_t *rowo = kMts ? row_order_.data() : nullptr,
                     *elo = kMts ? elem_order_.data() : nullptr;
  const int *sp = kMts ? stride_->data() : nullptr, *psp = kMts ? pair_stride_.data() : nullptr;
  const auto row = [&](std::size_t r) { return kMts ? std::size_t(rowo[r]) : r; };
  const auto stride = [&](std::size_t i) { return kMts ? sp[i] : 1; };
  // Strides are powers of two (max_stride is checked to be one): due when step is a multiple of s.
  const auto due = [step](int s) { return !kMts || (step & long(s - 1)) == 0; };
  const CurrentSeparation current{xp, X0p, box_len, inv_len, periodic};

  // Pass 1: raw deformation gradient of the due elements (both partners of a pair get
  // + V_partner x_ij (x) g), and for those on stride 1 its rate from the velocities.
  std::vector<Mat3>&Fraw = Fraw_, &Fdraw = Fdraw_;
  Fraw.resize(n);
  Fdraw.resize(n);
  {
    // The rates only where some element is on stride 1 (with kMts rarely: no copies then).
    const bool rates = !kMts || unit_stride_;
    ScatterBuffer<Mat3> bf(Fraw, threads, scratch_mat_[0], kZeroTarget),
        bd(Fdraw, rates ? threads : 1, scratch_mat_[1], rates ? kZeroTarget : kKeepTarget);
    // Rows of the reference pairs (all pairs of i together): i's sums stay in registers.
    parallel_ranges(rows, threads, [&](int t, std::size_t r0, std::size_t r1) {
      Mat3* f = bf.for_thread(t);
      Mat3* fd = rates ? bd.for_thread(t) : nullptr;  // one copy only without rates
      for (std::size_t r = r0; r < r1; ++r) {
        const std::size_t i = row(r);
        const bool rate_i = stride(i) == 1;
        Mat3 fi = Mat3::Zero(), fdi = Mat3::Zero();
        const double vi = V0p[i];
        for (std::size_t p = rowp[i]; p < rowp[i + 1]; ++p) {
          if (!due(kMts ? psp[p] : 1)) continue;
          const std::size_t j = std::size_t(pj[p]);
          const Vec3 g = gp[p];
          const Mat3 xg = current(p, i, j) * g.transpose();
          const double vj = V0p[j];
          fi += vj * xg;
          f[j] += vi * xg;
          const bool rate_j = stride(j) == 1;
          if (rate_i || rate_j) {
            const Mat3 vg = (vp[j] - vp[i]) * g.transpose();
            if (rate_i) fdi += vj * vg;
            if (rate_j) fd[j] += vi * vg;
          }
        }
        f[i] += fi;
        if (rates) fd[i] += fdi;
      }
    });
    bf.reduce();
    bd.reduce();
  }
  // The atom partners of the SPH particles next to the MD region (atom_partners; few pairs).
  const CurrentSeparation to_atom{xp, atom_ref_.X.data(), box_len, inv_len, periodic};
  for (std::size_t p = 0; p < atom_ref_.size(); ++p) {
    const std::size_t i = std::size_t(atom_ref_.i[p]), a = std::size_t(atom_ref_.j[p]);
    if (!due(stride(i))) continue;
    const Vec3& g = atom_ref_.grad[p];
    Fraw[i] += atom_volume_[p] * to_atom(p, i, a) * g.transpose();
    if (stride(i) == 1) Fdraw[i] += atom_volume_[p] * (vp[a] - vp[i]) * g.transpose();
  }

  // Pass 2: per due element, F, L, the constitutive update over its interval s_i dt, the Cauchy
  // and the corrected Piola-Kirchhoff stress A = J sigma F^-T B^T.
  auto& rho = ps.get<double>("density");
  const material::SolidFields fields = material::SolidFields::of(ps);
  const material::SolidMaterial& solid = solid_;
  const double rho0 = scene.sph.rho0, dt = scene.dt;
  const bool advance = !scene.initial_pass;
  auto inverted = [&](std::size_t i) {
    const double J = (Fraw[i] * B[i]).determinant();
    return !(J > 0.0) || !std::isfinite(J);
  };
  const int bad = parallel_sum(elems, threads, 0, [&](std::size_t e) {
    const std::size_t i = kMts ? std::size_t(elo[e]) : e;
    if (!kMts && kind[i] != int(Kind::SPH)) return 0;  // atoms: no state (F = I from setup)
    const Mat3 F = Fraw[i] * B[i];
    const double J = F.determinant();
    if (!(J > 0.0) || !std::isfinite(J)) return 1;  // inverted(i), reported below
    const Mat3 Finv = F.inverse();
    const int si = stride(i);
    const double dts = si * dt;
    Mat3 Fdot, L;
    if (si == 1) {
      // L = dF/dt F^-1 with F at the middle of the step (the velocities are the mid-step ones):
      // a rigid rotation increment then gives an exactly antisymmetric L (the Cayley transform),
      // where F at the end of the step would give a spurious D of -omega^2 dt / 2.
      Fdot = Fdraw[i] * B[i];
      L = advance && midpoint_ ? Mat3(Fdot * (F - 0.5 * dt * Fdot).inverse()) : Mat3(Fdot * Finv);
    } else {
      // The velocity gradient of the interval s_i dt from the change of F, L = dF/dt F_mid^-1
      // with F_mid the mean of both ends (exact for rigid increments).
      Fdot = advance ? Mat3((F - F_s[i]) / dts) : Mat3(Mat3::Zero());
      L = advance ? Mat3(Fdot * (0.5 * (F + F_s[i])).inverse()) : Mat3(Mat3::Zero());
    }
    F_s[i] = F, Fdot_s[i] = Fdot, L_s[i] = L;
    rho[i] = rho0 / J;
    // Cubic: the reference axes Q0 turned by the rotation of F = R U (axes R a0, Q = Q0 R^T).
    const Mat3 s = solid.is_cubic ? solid.update_cubic(
                                        fields, i, L, rho[i], rho0, dts, advance,
                                        solid.cubic.Q0 * material::polar_rotation(F).transpose())
                                  : solid.update(fields, i, L, rho[i], rho0, dts, advance);
    A_s[i] = J * s * Finv.transpose() * B[i].transpose();
    return 0;
  });
  if (bad > 0)
    for (std::size_t e = 0; e < elems; ++e) {
      const std::size_t i = kMts ? std::size_t(elo[e]) : e;
      if (kind[i] == int(Kind::SPH) && inverted(i))
        throw NumericalError(name(), scene.step, ps.id()[i],
                             "det F = " + std::to_string((Fraw[i] * B[i]).determinant()) +
                                 " <= 0: the particle's neighbourhood is inverted (time step" +
                                 (kMts ? " or stride" : "") +
                                 " too large, or deformation too large for total-Lagrangian SPH)");
    }

  // Every element was evaluated at this step (a multiple of max_stride), each over its old
  // interval: the strides of the next intervals may change here, before the impulses.
  if constexpr (kMts)
    if (adapt_ && advance && (1L << level) == max_stride_ && adapt_strides(scene)) {
      rows = due_rows_[level];
      rowo = row_order_.data(), sp = stride_->data(), psp = pair_stride_.data();
    }

  // Pass 3: the due parts of each pair force (stress, hourglass control, viscosity), weighted by
  // the strides, equal and opposite. Element i's part is s_i (V_i V_j A_i grad W + its hourglass
  // part); the viscosity is needed at min(s_i, s_j). Partners on one stride share the sums.
  const double hg = 0.5 * hourglass_ * solid_.j2.E, h = kernel_.h, c0 = scene.sph.c0;
  const sph::ArtificialTerms art = terms_;
  const bool viscous = art.viscous();
  const bool graded = graded_;
  const double* php = pair_h_.data();
  ScatterBuffer<Vec3> force(ps.f(), threads, scratch_vec_);
  const Mat3 *Ap = A_s.data(), *Fp = F_s.data();
  const double *hwp = hg_weight_.data(), *gnp = grad_norm_.data(), *mp = m.data(),
               *rhop = rho.data();
  parallel_ranges(rows, threads, [&](int t, std::size_t r0, std::size_t r1) {
    Vec3* f = force.for_thread(t);
    for (std::size_t r = r0; r < r1; ++r) {
      const std::size_t i = row(r);
      const double si = due(stride(i)) ? double(stride(i)) : 0.0;
      Vec3 fi = Vec3::Zero();
      for (std::size_t p = rowp[i]; p < rowp[i + 1]; ++p) {
        const int pair_stride = kMts ? psp[p] : 1;
        if (!due(pair_stride)) continue;
        const std::size_t j = std::size_t(pj[p]);
        const double sj = due(stride(j)) ? double(stride(j)) : 0.0;
        const double vv = V0p[i] * V0p[j];
        const bool same = si == sj;
        Vec3 fij = Vec3::Zero();
        if (same) {
          fij = (si * vv) * ((Ap[i] + Ap[j]) * gp[p]);
        } else {
          if (si > 0) fij += (si * vv) * (Ap[i] * gp[p]);
          if (sj > 0) fij += (sj * vv) * (Ap[j] * gp[p]);
        }
        if (hg > 0 || viscous) {
          const Vec3 xij = current(p, i, j);
          const double r2 = xij.squaredNorm();
          const double inv_r = 1.0 / std::sqrt(r2);
          const Vec3 e = inv_r * xij;
          if (hg > 0) {
            // Parts of x_ij that the linear fields of i and j do not predict, along the pair:
            // (x_ij - F_i X) . e + (x_ij - F_j X) . e, with x_ij . e = r.
            double d = 0.0;
            if (same) {
              d = si * (2.0 * r2 * inv_r - ((Fp[i] + Fp[j]) * X0p[p]).dot(e));
            } else {
              const double rr = r2 * inv_r;
              if (si > 0) d += si * (rr - (Fp[i] * X0p[p]).dot(e));
              if (sj > 0) d += sj * (rr - (Fp[j] * X0p[p]).dot(e));
            }
            fij += (hg * vv * hwp[p] * d) * e;
          }
          if (viscous) {
            const double pv = art.viscosity(vp[i] - vp[j], -xij, r2, graded ? php[p] : h, c0,
                                            0.5 * (rhop[i] + rhop[j]));
            // grad_i W along the current separation, with the reference magnitude |W'(|X|)|.
            fij -= (pair_stride * mp[i] * mp[j] * units::kMvv2e * pv * gnp[p]) * e;
          }
        }
        fi += fij;
        f[j] -= fij;
      }
      f[i] += fi;
    }
  });
  force.reduce();
  if (!kMts && !graded_)
    guard_.after_forces(scene, kernel_.h, name());
  else if (guard_.every > 0 && !scene.initial_pass && scene.step % guard_.every == 0)
    sph::check_time_step(scene, *h_, kMts ? stride_ : nullptr, guard_.cfl, true, name());
}

}  // namespace mdsph
