#include "engine/sph/sph_density.hpp"

#include <algorithm>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/sph_pairs.hpp"
#include "engine/sph/sph_setup.hpp"

namespace mdsph {

ParamSchema SPHDensity::schema() {
  return {p_choice("mode", "continuity", {"continuity", "summation"},
                   "continuity equation or summation density"),
          p_bool("atoms", true,
                 "MD-SPH coupling (docs/physics.md §7.2-7.3): MD atoms count as neighbours of SPH "
                 "particles, and atoms get a summation density normalised to rho0 on the "
                 "initial configuration. Only acts when the scene has both kinds."),
          p_bool("sph", true,
                 "compute the SPH particles' density (false: only the atoms' summation density, "
                 "for a coupled scene whose SPH side is TLSPH, which sets its own density "
                 "rho0/det F; needs atoms = true)"),
          p_bool("near_sph_only", false,
                 "sph = false: only the atoms with an SPH particle in the neighbour list (the ones "
                 "BridgeForce can read) get a density, normalised on their first step as such; "
                 "the other atoms keep rho0")};
}

SPHDensity::SPHDensity(const ParamTable& p)
    : Engine(p),
      summation_(p.get_string("mode") == "summation"),
      couple_atoms_(p.get_bool("atoms")),
      sph_particles_(p.get_bool("sph")),
      near_only_(p.get_bool("near_sph_only")) {
  if (near_only_ && sph_particles_)
    throw ConfigError("SPHDensity: near_sph_only applies to sph = false (the atoms' density only)");
  if (!sph_particles_ && !couple_atoms_)
    throw ConfigError("SPHDensity: sph = false with atoms = false leaves nothing to compute");
}

void SPHDensity::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("kind");
  access.reads("neighbors");
  access.writes("density");
  if (couple_atoms_) access.writes("atom_norm");
  access.needs_neighbors(access.sph().support(), "the kernel support 2h of sph{}");
}

void SPHDensity::setup(Scene& scene) {
  kernel_ = sph::scene_kernel(scene, name());
  if (sph_particles_) {
    sph::require_uniform_resolution(scene, name());
    sph::require_sph_pairs(scene, name());
  }
  auto& rho = scene.particles.get<double>("density");
  const auto& kind = scene.particles.kind();
  bool md = false, sph = false;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    md = md || kind[i] == int(Kind::MD);
    sph = sph || kind[i] == int(Kind::SPH);
    rho[i] = scene.sph.rho0;  // atoms too: their first summation sets the normalisation
  }
  atoms_ = couple_atoms_ && md && sph;
  // The normalisation is taken on the first pass after setup (field atom_norm, 0 = not yet).
  if (couple_atoms_) {
    auto& norm = scene.particles.get<double>("atom_norm");
    std::fill(norm.begin(), norm.end(), 0.0);
  }
}

// SPH particles: continuity (or summation) over SPH neighbours and, with MD atoms in the scene
// (atoms_), over atoms alike (atoms as points of mass m_j). Each atom then gets rho_i = (1/c_i)
// sum_j m_j W_ij over all neighbours, self included, with c_i (field atom_norm) the same sum on
// the initial configuration divided by rho0 (docs/physics.md §7.3: c_lat = 1.0021 for the cubic
// spline at h = 1.3 dx in the fcc bulk), so that rho_i = rho0 at t = 0.
void SPHDensity::step(Scene& scene) {
  if (!summation_ && !atoms_ && scene.initial_pass) return;  // no time has elapsed
  if (!sph_particles_ && !atoms_) return;                    // nothing of ours in the scene
  auto& ps = scene.particles;
  auto& rho = ps.get<double>("density");
  const auto& m = ps.m();
  const auto& v = ps.v();
  const int* kind = ps.kind().data();
  const int threads = omp_get_max_threads();
  const sph::KernelTable k(kernel_);
  const std::size_t n = ps.size();
  const bool continuity = !summation_;
  const bool sph_too = sph_particles_, atoms = atoms_;
  acc_.resize(n);  // SPH: drho/dt or sum m W; atoms: sum m W
  ScatterBuffer<double> buf(acc_, threads, scratch_, kZeroTarget);
  const double rc2 = k.support() * k.support();
  if (!sph_too) {
    // The atoms alone: the list entries with an atom, taken at each rebuild, with the kernel
    // evaluated here (the pairs of the SPH side are not visited).
    if (atom_pairs_built_ != scene.neighbors.builds() || scene.neighbors.rows() != n) {
      atom_pairs_built_ = scene.neighbors.builds();
      atom_pairs_.clear();
      near_.assign(near_only_ ? n : 0, 0);
      if (near_only_)
        for_each_list_entry(scene.neighbors, [&](std::size_t, std::size_t i, std::size_t j) {
          if (kind[i] != kind[j]) near_[kind[i] == 0 ? i : j] = 1;
        });
      auto wanted = [&](std::size_t i) { return kind[i] == 0 && (!near_only_ || near_[i]); };
      for_each_list_entry(scene.neighbors, [&](std::size_t e, std::size_t i, std::size_t j) {
        if (wanted(i) || wanted(j)) atom_pairs_.add(i, j, scene.neighbors.image[e]);
      });
    }
    const auto& x = ps.x();
    const Vec3* shift = scene.neighbors.shift.data();
    for_each_pair_in(atom_pairs_, threads, [&](int t, std::size_t c, std::size_t i, std::size_t j) {
      const double r2 = atom_pairs_.separation(c, x, shift).squaredNorm();
      if (!(r2 < rc2)) return;
      const double w = k.w(std::sqrt(r2));
      double* a = buf.for_thread(t);
      a[i] += m[j] * w;
      a[j] += m[i] * w;
    });
  }
  // The shared kernel values of the step (sph_pairs.hpp).
  const double* pw = sph_too ? sph::pair_cache(scene, k).w.data() : nullptr;
  const double* pdwr = sph_too ? scene.sph_pairs.dwr.data() : nullptr;
  if (sph_too)
    for_each_listed_pair(
      scene.neighbors, ps.x(), rc2, threads,
      [&](int t, std::size_t e, std::size_t i, std::size_t j, const Vec3& dx, double) {
        const bool si = kind[i] == 1, sj = kind[j] == 1;
        if (!(si && sj) && !atoms) return;
        double* a = buf.for_thread(t);
        double w = 0, term = 0;
        if (!si || !sj || !continuity) w = pw[e];
        // (v_i - v_j).grad_i W_ij is the same for i and j (both factors flip).
        if (continuity && (si || sj)) term = (v[i] - v[j]).dot(pdwr[e] * dx);
        a[i] += m[j] * (si && continuity ? term : w);
        a[j] += m[i] * (sj && continuity ? term : w);
      });
  buf.reduce();
  const double w0 = k.w(0.0), rho0 = scene.sph.rho0, dt = scene.dt;
  double* norm = atoms ? ps.get<double>("atom_norm").data() : nullptr;
  const double* acc = acc_.data();
  const bool advance = !scene.initial_pass;
  const char* near = near_only_ ? near_.data() : nullptr;
  const int bad = parallel_sum(n, threads, 0, [&](std::size_t i) {
    if (near && kind[i] == 0 && !near[i]) return 0;  // not read by the bridge: keeps its density
    if (atoms && norm[i] == 0.0) norm[i] = kind[i] == 0 ? (acc[i] + m[i] * w0) / rho0 : 1.0;
    if (kind[i] == 0) {
      if (!atoms) return 0;  // uncoupled atoms keep rho0
      rho[i] = (acc[i] + m[i] * w0) / norm[i];
    } else if (!sph_too) {
      return 0;
    } else if (!continuity) {
      rho[i] = acc[i] + m[i] * w0;
    } else if (advance) {
      rho[i] += dt * acc[i];
    }
    return rho[i] > 0 ? 0 : 1;
  });
  if (bad > 0)
    for (std::size_t i = 0; i < n; ++i)
      if ((kind[i] == 0 ? atoms : sph_too) && !(rho[i] > 0))
        throw NumericalError(name(), scene.step, ps.id()[i],
                             "density became " + std::to_string(rho[i]) + " amu/Å³");
}

}  // namespace mdsph
