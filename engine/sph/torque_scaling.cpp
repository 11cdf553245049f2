#include "engine/sph/torque_scaling.hpp"

#include <cmath>

#include <Eigen/Dense>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/neighbor/pair_loop.hpp"

namespace mdsph {

namespace {

// fn(t, k, i, j, x_ij) on thread t for every listed pair with both partners in the body and a
// nonzero SPH pair force (x_ij = x_i - x_j - image shift): the pairs whose torque TorqueScaling
// works on. Rows are split over threads as in every pair loop.
template <class Fn>
void for_each_body_pair(const Scene& scene, const std::vector<char>& in_body,
                        const std::vector<Vec3>& pair_f, int threads, Fn&& fn) {
  const NeighborList& list = scene.neighbors;
  const Vec3* x = scene.particles.x().data();
  const char* body = in_body.data();
  const Vec3* pf = pair_f.data();
  parallel_ranges(list.rows(), threads, [&](int t, std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) {
      if (!body[i]) continue;
      for (std::size_t k = list.row[i]; k < list.row[i + 1]; ++k) {
        const std::size_t j = std::size_t(list.partner[k]);
        if (!body[j] || pf[k].isZero(0.0)) continue;
        fn(t, k, i, j, Vec3(x[i] - x[j] - list.shift[list.image[k]]));
      }
    }
  });
}

}  // namespace

ParamSchema TorqueScaling::schema() {
  return {
      p_choice("torque_fix", "scale", {"scale", "gauss"},
               "scale: T1, pairwise scaling of the non-central pair forces; gauss: T2, global "
               "Gaussian correction"),
      p_string("group", std::string("all"), "the deformable body (its SPH particles)"),
      p_list("exclude", {},
             "groups left out of the body (rigid driver, fixed layers): their pairs keep their "
             "torque"),
      p_choice("axis", "all", {"all", "x", "y", "z"},
               "torque components to remove: all three, or the one about x, y or z (plane "
               "rotation; use the periodic axis of a periodic body)"),
  };
}

TorqueScaling::TorqueScaling(const ParamTable& p)
    : Engine(p), gauss_(p.get_string("torque_fix") == "gauss") {
  const std::string& a = p.get_string("axis");
  axis_ = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
}

void TorqueScaling::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("mass");
  access.reads("kind");
  access.reads("group");
  access.reads("neighbors");
  access.reads("sph_pair_forces");
  access.reads("force");
  access.accumulates("force");
  access.accumulates("observables");
}

void TorqueScaling::setup(Scene& scene) {
  group_ = scene.find_nonempty_group(params().get_string("group"),
                                     "the body whose internal torque TorqueScaling removes would "
                                     "have no pair (its torque column would read 0)");
  exclude_ = 0;
  for (const auto& g : params().get_list("exclude")) {
    const std::uint32_t bit = scene.find_nonempty_group(
        g,
        "excluding it from the body changes nothing (a misspelt selection?); remove it from "
        "`exclude` or select particles into it");
    if (bit == 0) throw ConfigError("TorqueScaling: excluding group 'all' leaves no body");
    exclude_ |= bit;
  }
  std::size_t body = 0;
  const auto& g = scene.particles.group();
  const auto& kind = scene.particles.kind();
  for (std::size_t i = 0; i < g.size(); ++i)
    body += kind[i] == 1 && (group_ == 0 || (g[i] & group_)) && !(g[i] & exclude_);
  if (body == 0)
    throw ConfigError("the body (the SPH particles of group '" + params().get_string("group") +
                      "' not in `exclude`) is empty at setup: there is no internal torque to "
                      "remove (its torque column would read 0)");
  obs_ = scene.register_observable(name() + "_torque[eV]");
}

// Internal torque of the body, sum over body pairs of x_ij x F_ij (origin-independent).
Vec3 TorqueScaling::body_torque(const Scene& scene, const std::vector<Vec3>& pair_f) const {
  const int threads = omp_get_max_threads();
  std::vector<Vec3>& part = partial_torque_;
  part.assign(std::size_t(threads), Vec3::Zero());
  for_each_body_pair(scene, in_body_, pair_f, threads,
                     [&](int t, std::size_t k, std::size_t, std::size_t, const Vec3& d) {
                       part[std::size_t(t)] += d.cross(pair_f[k]);
                     });
  Vec3 gamma = Vec3::Zero();
  for (const Vec3& g : part) gamma += g;
  return gamma;
}

void TorqueScaling::step(Scene& scene) {
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  if (scene.sph_pair_forces.f.size() != scene.neighbors.pairs())
    throw ConfigError(
        "TorqueScaling needs SPHForce earlier in the engine list (it works on its pair forces)");
  in_body_.resize(n);
  const std::uint32_t* group = ps.group().data();
  const int* kind = ps.kind().data();
  parallel_for(n, [&](std::size_t i) {
    const std::uint32_t g = group[i];
    in_body_[i] = kind[i] == 1 && (group_ == 0 || (g & group_)) && !(g & exclude_);
  });
  if (gauss_)
    gauss(scene);
  else
    scale_pairs(scene);
  scene.observables[obs_].value = before_;
}

double TorqueScaling::torque_after(const Scene& scene) const {
  // T1 changed the pair forces; T2 added forces of torque gauss_torque_.
  const Vec3 left = body_torque(scene, scene.sph_pair_forces.f);
  return measure(gauss_ ? Vec3(left + gauss_torque_) : left);
}

// T1: F_ij <- F_c + s F_nc on the body pairs, s = s+ where the pair torque is along the net
// torque e and s- where it is against, s+ = sqrt(|G-|/G+), s- = 1/s+: then s+ G+ + s- G- = 0.
// About one axis this is exact in one pass; for all three components it is repeated (<= 3).
void TorqueScaling::scale_pairs(Scene& scene) {
  auto& pf = scene.sph_pair_forces.f;
  const int threads = omp_get_max_threads();
  const int passes = axis_ < 0 ? 3 : 1;
  std::vector<TorqueSums>& part = partial_sums_;
  part.resize(std::size_t(threads));
  for (int pass = 0; pass < passes; ++pass) {
    Vec3 gamma = Vec3::Zero();
    double g_plus = 0, g_minus = 0, total = 0;
    Vec3 e = Vec3::Zero();
    // About an axis one sweep gives the net torque and its split along +axis (flipped below if
    // the net torque is negative); for all components a second sweep splits along gamma.
    if (axis_ >= 0) e[axis_] = 1.0;
    for (int sweep = 0; sweep < (axis_ >= 0 ? 1 : 2); ++sweep) {
      std::fill(part.begin(), part.end(), TorqueSums{});
      for_each_body_pair(scene, in_body_, pf, threads,
                         [&](int t, std::size_t k, std::size_t, std::size_t, const Vec3& d) {
                           TorqueSums& ps = part[std::size_t(t)];
                           const Vec3 tau = d.cross(pf[k]);
                           if (sweep == 0) ps.gamma += tau, ps.total += tau.norm();
                           if (sweep == 1 || axis_ >= 0) {
                             const double tv = tau.dot(e);
                             (tv > 0 ? ps.plus : ps.minus) += tv;
                           }
                         });
      for (const TorqueSums& ps : part) {
        if (sweep == 0) gamma += ps.gamma, total += ps.total;
        g_plus += ps.plus, g_minus += ps.minus;
      }
      if (sweep == 0) {
        if (pass == 0) before_ = measure(gamma);
        if (axis_ >= 0 && gamma[axis_] < 0) {
          e = -e;
          std::swap(g_plus, g_minus);
          g_plus = -g_plus, g_minus = -g_minus;
        } else if (axis_ < 0 && gamma.norm() > 0) {
          e = gamma / gamma.norm();
        }
        if (!(std::abs(gamma.dot(e)) > 1e-14 * total)) return;  // nothing left to remove
      }
    }
    // g_plus > 0 here (the net torque along e is positive).
    const double s_plus = g_minus < 0 ? std::sqrt(-g_minus / g_plus) : 0.0;
    const double s_minus = g_minus < 0 ? 1.0 / s_plus : 1.0;
    ScatterBuffer<Vec3> force(scene.particles.f(), threads, scratch_);
    for_each_body_pair(scene, in_body_, pf, threads,
                       [&](int t, std::size_t k, std::size_t i, std::size_t j, const Vec3& d) {
                         Vec3* f = force.for_thread(t);
                         const Vec3 u = d.normalized();
                         const Vec3 nc = pf[k] - pf[k].dot(u) * u;
                         const double s = d.cross(pf[k]).dot(e) > 0 ? s_plus : s_minus;
                         const Vec3 df = (s - 1.0) * nc;
                         pf[k] += df;
                         f[i] += df;
                         f[j] -= df;
                       });
    force.reduce();
  }
}

// T2: dF_i = m_i alpha x r_i over the body, alpha = -I^-1 Gamma (or its component about the
// axis), r_i = x_i - x_cm: sum dF_i = 0 and sum r_i x dF_i = I alpha = -Gamma.
void TorqueScaling::gauss(Scene& scene) {
  auto& ps = scene.particles;
  const auto& x = ps.x();
  const auto& m = ps.m();
  auto& f = ps.f();
  const Vec3 gamma = body_torque(scene, scene.sph_pair_forces.f);
  before_ = measure(gamma);
  const std::size_t n = ps.size();
  const char* body = in_body_.data();
  const double mass = parallel_sum(n, 0.0, [&](std::size_t i) { return body[i] ? m[i] : 0.0; });
  Vec3 cm = parallel_sum(n, Vec3(Vec3::Zero()),
                         [&](std::size_t i) { return body[i] ? Vec3(m[i] * x[i]) : Vec3::Zero(); });
  gauss_torque_ = Vec3::Zero();
  if (!(mass > 0)) return;
  cm /= mass;
  const Mat3 inertia = parallel_sum(n, Mat3(Mat3::Zero()), [&](std::size_t i) {
    if (!body[i]) return Mat3(Mat3::Zero());
    const Vec3 r = x[i] - cm;
    return Mat3(m[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()));
  });
  Vec3 alpha = Vec3::Zero();
  if (axis_ >= 0) {
    if (inertia(axis_, axis_) > 0) alpha[axis_] = -gamma[axis_] / inertia(axis_, axis_);
  } else {
    alpha = -inertia.ldlt().solve(gamma);
  }
  gauss_torque_ = parallel_sum(n, Vec3(Vec3::Zero()), [&](std::size_t i) {
    if (!body[i]) return Vec3(Vec3::Zero());
    const Vec3 r = x[i] - cm;
    const Vec3 df = m[i] * alpha.cross(r);
    f[i] += df;
    return Vec3(r.cross(df));
  });
}

void TorqueScaling::persist(Scene&, StateIO& io) {
  io("before", before_);
  io("gauss_torque", gauss_torque_);
}

}  // namespace mdsph
