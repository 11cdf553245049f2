#include "engine/coupling/bridge_force.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/units.hpp"
#include "engine/material/presets.hpp"
#include "engine/neighbor/neighbor_list.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/artificial_terms.hpp"
#include "engine/sph/sph_pair.hpp"
#include "engine/sph/sph_setup.hpp"

namespace mdsph {

ParamSchema BridgeForce::schema() {
  ParamSchema s = {
      p_choice(
          "option", "B", {"A", "B", "C"},
          "B: SPH pair term across the interface (the paper's eqs. 4-5); A: LJ across; C: mean"),
      p_choice("atom_stress", "virtual_sites", {"virtual_sites", "interpolate"},
               "stress of transition atoms: LJ virial with SPH particles as virtual atoms, or "
               "the Shepard average of the SPH neighbours' stresses"),
      p_choice("atom_volume", "density", {"density", "constant"},
               "atomic volume Omega_i = m_i/rho_i (density from SPHDensity) or m_i/rho0"),
  };
  sph::ArtificialTerms::add_viscosity_params(s, 1.0, 1.0, "MD-SPH pairs");
  sph::ArtificialTerms::add_stress_params(s, "MD-SPH pairs", "R_i from the atom's stress");
  const ParamSchema rest = {
      p_real("epsilon", material::LJAluminium::epsilon, 1e-9, {}, "eV",
             "LJ well depth (virtual sites, option A/C)"),
      p_real("sigma", material::LJAluminium::sigma, 1e-9, {}, "Å",
             "LJ length (virtual sites, option A/C)"),
      p_real("cutoff", material::LJAluminium::cutoff, 1e-9, {}, "Å",
             "LJ cutoff (virtual sites, option A/C)"),
      p_real("core", 0.0, 0.0, {}, "Å",
             "hard core for MD-SPH pairs (0 = off, the paper's option B): the LJ force minus its "
             "value at r = core, repulsive, for r < core (keep core below the nearest-neighbour "
             "distance, 2.87 Å in Al, so it acts only on overlapping pairs)"),
      p_choice("ghost_correction", "none", {"none", "initial", "current"},
               "none: the paper's bridge; initial: each transition atom's ghost force on the "
               "first step - its bridge force minus the LJ force of the SPH particles as atoms, "
               "i.e. the free-surface force the SPH-form bridge leaves - is subtracted as a dead "
               "load at every step, mean removed so linear momentum stays exact (start from the "
               "unstressed lattice); current: the ghost force of this step is subtracted (force-"
               "based coupling: transition atoms feel the SPH particles as atoms, SPH particles "
               "the bridge force; the pair imbalance is spread equally over the transition atoms "
               "so linear momentum stays exact; no energy is conserved by construction)"),
  };
  s.insert(s.end(), rest.begin(), rest.end());
  return s;
}

BridgeForce::BridgeForce(const ParamTable& p)
    : Engine(p),
      virtual_sites_(p.get_string("atom_stress") == "virtual_sites"),
      density_volume_(p.get_string("atom_volume") == "density"),
      terms_(sph::ArtificialTerms::from_params(p, true)),
      cutoff_(p.get_real("cutoff")),
      core_(p.get_real("core")),
      ghost_(p.get_string("ghost_correction") == "initial"   ? Ghost::Initial
             : p.get_string("ghost_correction") == "current" ? Ghost::Current
                                                             : Ghost::None),
      lj_(p.get_real("epsilon"), p.get_real("sigma"), p.get_real("cutoff"), false) {
  if (core_ > 0 && !(core_ < std::pow(2.0, 1.0 / 6.0) * p.get_real("sigma")))
    throw ConfigError("BridgeForce: core (" + std::to_string(core_) +
                      " Å) must be below the LJ minimum 2^(1/6) sigma, where LJ is repulsive");
  const std::string o = p.get_string("option");
  option_ = o == "A" ? Option::A : o == "C" ? Option::C : Option::B;
}

void BridgeForce::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("kind");
  access.reads("density");
  access.reads("neighbors");
  access.reads("force");
  access.accumulates("force");
  // Reads the SPH particles' stress (SPHStress, checked at setup) and writes the atoms'.
  access.writes_part("stress");
  access.writes("transition");
  if (ghost_ == Ghost::Initial) access.writes("ghost_force");
  access.reads("sph_wave_speed");  // set with the SPH stress by SPHStress or TLSPH
  // The atoms' pair virial from LJForce, where it is listed earlier (read from `stress`).
  if (virtual_sites_) access.reads_if_earlier("lj_virial");
  access.needs_neighbors(cutoff_, "cutoff");
  access.needs_neighbors(access.sph().support(), "the kernel support 2h of sph{}");
  access.computes_pairs("coupling forces of the MD-SPH pairs");
}

void BridgeForce::setup(Scene& scene) {
  kernel_ = sph::scene_kernel(scene, name());
  w_dp_ = kernel_.w(scene.sph.spacing);
  transition_ = &scene.particles.get<int>("transition");
  if (ghost_ == Ghost::Initial) {
    ghost_force_ = &scene.particles.get<Vec3>("ghost_force");
    ghost_recorded_ = any_ghost_force(*ghost_force_);
  }
}

bool BridgeForce::any_ghost_force(const std::vector<Vec3>& g) {
  return std::any_of(g.begin(), g.end(), [](const Vec3& v) { return !v.isZero(0.0); });
}

// At each neighbour-list rebuild: the listed MD-SPH pairs, and the listed MD-MD pairs with an atom
// that has an SPH particle in the list (the only atoms that can enter the transition region
// before the next rebuild). Each step then touches these few pairs, not the whole list.
void BridgeForce::refresh_candidates(const Scene& scene) {
  const NeighborList& list = scene.neighbors;
  if (list.builds() == built_ && list.rows() == scene.particles.size()) return;
  built_ = list.builds();
  const int* kind = scene.particles.kind().data();
  const std::size_t n = list.rows();
  mixed_.clear();
  std::vector<char> candidate(n, 0);
  for_each_list_entry(list, [&](std::size_t e, std::size_t i, std::size_t j) {
    if (kind[i] == kind[j]) return;
    mixed_.add(i, j, list.image[e]);
    candidate[kind[i] == 0 ? i : j] = 1;
  });
  // Graded SPH: the atoms must border the finest level (the bridge uses the sph{} kernel).
  if (scene.particles.has("smoothing_length")) {
    const auto& h = scene.particles.get<double>("smoothing_length");
    for (std::size_t c = 0; c < mixed_.size(); ++c) {
      const std::size_t s = std::size_t(kind[mixed_.i[c]] == 1 ? mixed_.i[c] : mixed_.j[c]);
      if (h[s] != 0.0 && h[s] != scene.sph.h)
        throw ConfigError(name() + ": SPH particle id " + std::to_string(scene.particles.id()[s]) +
                          " (smoothing length " + std::to_string(h[s]) +
                          " Å) is within reach of an atom; the MD region must border the finest "
                          "SPH level, whose h is the sph{} h (" +
                          std::to_string(scene.sph.h) + " Å): put more fine layers between them");
    }
  }
  candidate_.swap(candidate);
  md_md_built_ = -1;
}

// The listed MD-MD pairs with a candidate atom, for the transition atoms' virial when LJForce
// has not left it in `stress` this step (Scene::lj_virial). Taken once per list build.
void BridgeForce::refresh_md_md(const Scene& scene) {
  const NeighborList& list = scene.neighbors;
  if (md_md_built_ == list.builds()) return;
  md_md_built_ = list.builds();
  const int* kind = scene.particles.kind().data();
  const std::vector<char>& candidate = candidate_;
  md_md_.clear();
  for_each_list_entry(list, [&](std::size_t e, std::size_t i, std::size_t j) {
    if (kind[i] == 0 && kind[j] == 0 && (candidate[i] || candidate[j]))
      md_md_.add(i, j, list.image[e]);
  });
}

void BridgeForce::step(Scene& scene) {
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  const auto& m = ps.m();
  const auto& v = ps.v();
  const auto& rho = ps.get<double>("density");
  auto& sigma = ps.get<Sym6>("stress");
  const int* kind = ps.kind().data();
  const int threads = omp_get_max_threads();
  const sph::KernelTable k(kernel_);
  const double support2 = k.support() * k.support(), rc2 = lj_.rc2;
  const bool lj_needed = virtual_sites_ || option_ != Option::B;
  const double reach2 = lj_needed ? std::max(support2, rc2) : support2;

  refresh_candidates(scene);
  std::vector<int>& transition = *transition_;
  const auto& x = ps.x();
  const Vec3* shift = scene.neighbors.shift.data();
  // Pass 1: the MD-SPH pairs of this step (atom first) and the transition atoms.
  // Each thread collects the pairs of its share of the candidates; concatenated in thread order,
  // they are in candidate order, as a serial pass would give them.
  pairs_part_.resize(std::size_t(threads));
  parallel_ranges(mixed_.size(), threads, [&](int t, std::size_t c0, std::size_t c1) {
    SeparatedPairs& out = pairs_part_[std::size_t(t)];
    out.clear();
    for (std::size_t c = c0; c < c1; ++c) {
      const std::size_t i = std::size_t(mixed_.i[c]), j = std::size_t(mixed_.j[c]);
      const Vec3 d = mixed_.separation(c, x, shift);
      const double r2 = d.squaredNorm();
      if (r2 >= reach2) continue;
      if (kind[i] == 0)
        out.add(i, j, d, r2);
      else
        out.add(j, i, Vec3(-d), r2);
    }
  });
  pairs_.clear();
  for (const SeparatedPairs& part : pairs_part_) {
    pairs_.i.insert(pairs_.i.end(), part.i.begin(), part.i.end());
    pairs_.j.insert(pairs_.j.end(), part.j.begin(), part.j.end());
    pairs_.dx.insert(pairs_.dx.end(), part.dx.begin(), part.dx.end());
    pairs_.r2.insert(pairs_.r2.end(), part.r2.begin(), part.r2.end());
  }
  const std::vector<Vec3>& dxp = pairs_.dx;
  const std::vector<double>& r2p = pairs_.r2;
  parallel_for(n, threads, [&](std::size_t i) { transition[i] = 0; });
  for_each_pair_in(pairs_, [&](std::size_t p, std::size_t a, std::size_t) {
    if (r2p[p] < support2) transition[a] = 1;
  });
  n_transition_ = parallel_sum(n, threads, std::size_t(0),
                               [&](std::size_t i) { return std::size_t(transition[i] == 1); });

  // Pass 2: stress of the transition atoms (tension positive, eV/Å³).
  std::vector<Mat3>& acc = acc_;
  std::vector<Sym6>& acc6 = acc6_;
  std::vector<double>& wsum = wsum_;
  if (virtual_sites_) {
    acc6.resize(n);
    // W_i = sum_j x_ij (x) f_ij over LJ neighbours: atoms and SPH particles as virtual atoms
    // (the cached pairs). sigma_i = -W_i / (2 Omega_i). The atoms' part is LJForce's pair virial
    // of this step where it left one (Scene::lj_virial, the same pairs and law), else summed
    // here. Symmetric: 6 components per pair (the same values as the full outer product's).
    const auto outer = [](double f, const Vec3& d) {
      Sym6 w;
      w << f * (d.x() * d.x()), f * (d.y() * d.y()), f * (d.z() * d.z()), f * (d.x() * d.y()),
          f * (d.y() * d.z()), f * (d.x() * d.z());
      return w;
    };
    const bool reuse = scene.lj_virial.step == scene.step && scene.lj_virial.pair &&
                       scene.lj_virial.pair->same_forces(lj_);
    if (reuse) {
      const double inv = 1.0 / scene.lj_virial.scale;
      parallel_for(n, threads, [&](std::size_t i) {
        acc6[i] = transition[i] ? Sym6(sigma[i] * inv) : Sym6(Sym6::Zero());
      });
    }
    ScatterBuffer<Sym6> w_acc(acc6, threads, scratch_sym_, reuse ? kKeepTarget : kZeroTarget);
    if (!reuse) {
      refresh_md_md(scene);
      for_each_pair_in(md_md_, threads, [&](int t, std::size_t c, std::size_t i, std::size_t j) {
        if (!(transition[i] || transition[j])) return;
        const Vec3 d = md_md_.separation(c, x, shift);
        const double r2 = d.squaredNorm();
        if (r2 >= rc2) return;
        const Sym6 w = outer(lj_.fpair(r2), d);
        Sym6* a = w_acc.for_thread(t);
        if (transition[i]) a[i] += w;
        if (transition[j]) a[j] += w;
      });
    }
    for_each_pair_in(pairs_, threads, [&](int t, std::size_t p, std::size_t a, std::size_t) {
      if (r2p[p] < rc2) w_acc.for_thread(t)[a] += outer(lj_.fpair(r2p[p]), dxp[p]);
    });
    w_acc.reduce();
  } else {
    acc.resize(n);
    wsum.resize(n);
    parallel_for(n, threads, [&](std::size_t i) { acc[i] = Mat3::Zero(), wsum[i] = 0.0; });
    for_each_pair_in(pairs_, [&](std::size_t p, std::size_t a, std::size_t s) {
      if (r2p[p] >= support2) return;
      const double vw = m[s] / rho[s] * k.w(std::sqrt(r2p[p]));
      acc[a] += vw * to_mat3(sigma[s]);
      wsum[a] += vw;
    });
  }
  const double rho0 = scene.sph.rho0;
  // sigma/rho^2 and the artificial stress R of the transition atoms and of their SPH partners
  // within 2h, written before pass 3 reads them (no other entry is read).
  std::vector<Sym6>&a_over = a_over_, &R = R_;
  a_over.resize(n);
  const sph::ArtificialTerms art = terms_;
  const bool as = art.stressed() && option_ != Option::A;
  if (as) R.resize(n);
  parallel_for(n, threads, [&](std::size_t i) {
    if (!transition[i]) return;
    const double rho_i = density_volume_ ? rho[i] : rho0;
    const Mat3 s =
        virtual_sites_ ? Mat3(-to_mat3(acc6[i]) * (rho_i / (2.0 * m[i]))) : Mat3(acc[i] / wsum[i]);
    sigma[i] = to_sym6(s);
    a_over[i] = sigma[i] / (rho_i * rho_i);
    if (as) R[i] = to_sym6(art.stress_tensor(s, rho_i));
  });
  // SPH partners within 2h: once each (an SPH particle has tens of atom partners).
  std::vector<char>& partner = partner_;
  partner.resize(n);
  parallel_for(n, threads, [&](std::size_t i) { partner[i] = 0; });
  for_each_pair_in(pairs_, [&](std::size_t p, std::size_t, std::size_t s) {
    if (r2p[p] < support2) partner[s] = 1;
  });
  parallel_for(n, threads, [&](std::size_t s) {
    if (!partner[s]) return;
    a_over[s] = sigma[s] / (rho[s] * rho[s]);
    if (as) R[s] = to_sym6(art.stress_tensor(to_mat3(sigma[s]), rho[s]));
  });

  // Pass 3: pair forces, +F on the atom, -F on the SPH particle.
  const double h = k.h, c0 = scene.sph.c0, w_dp = w_dp_;
  const bool use_b = option_ != Option::A, use_a = option_ != Option::B;
  const double wa = option_ == Option::C ? 0.5 : 1.0;
  // Hard core: |F| = F_LJ(r) - F_LJ(core) for r < core (continuous at the core radius).
  const double core2 = core_ * core_, fcore = core_ > 0 ? lj_.fpair(core2) * core_ : 0.0;
  const bool initial = ghost_ == Ghost::Initial, current = ghost_ == Ghost::Current;
  std::vector<Vec3>& before = before_;  // forces before the bridge, for the ghost-force residual
  if (initial && !ghost_recorded_) before = ps.f();
  ScatterBuffer<Vec3> force(ps.f(), threads, scratch_);
  std::vector<Vec3>& imbalance = imbalance_;  // per thread: sum of atom + SPH forces
  imbalance.assign(std::size_t(threads), Vec3::Zero());
  for_each_pair_in(pairs_, threads, [&](int t, std::size_t p, std::size_t i, std::size_t j) {
    Vec3* f = force.for_thread(t);
    const Vec3& dx = dxp[p];
    const double r2 = r2p[p];
    Vec3 fij = Vec3::Zero();
    if (use_b && r2 < support2) {
      const double r = std::sqrt(r2);
      const Vec3 g = k.grad(dx, r);
      const double pi = art.viscosity(v[i] - v[j], dx, r2, h, c0, 0.5 * (rho[i] + rho[j]));
      Sym6 b = a_over[i] + a_over[j];
      if (as) b += art.stress_weight(k.w(r), w_dp) * (R[i] + R[j]);
      fij += wa * sph::momentum_pair_force(m[i], m[j], b, pi, g);
    }
    if (use_a && r2 < rc2) fij += wa * lj_.fpair(r2) * dx;
    const Vec3 fcore_ij =
        r2 < core2 ? Vec3((lj_.fpair(r2) - fcore / std::sqrt(r2)) * dx) : Vec3(Vec3::Zero());
    fij += fcore_ij;
    f[j] -= fij;
    if (current) {  // the atom feels the SPH particle as an atom (LJ across) instead
      const Vec3 fa = (r2 < rc2 ? Vec3(lj_.fpair(r2) * dx) : Vec3(Vec3::Zero())) + fcore_ij;
      f[i] += fa;
      imbalance[std::size_t(t)] += fa - fij;
    } else {
      f[i] += fij;
    }
  });
  force.reduce();
  if (initial) correct_ghost_forces(ps.f(), before);
  if (current && n_transition_ > 0) {  // spread the pair imbalance over the transition atoms
    Vec3 total = Vec3::Zero();
    for (const Vec3& s : imbalance) total += s;
    const Vec3 share = total / double(n_transition_);
    auto& f = ps.f();
    parallel_for(n, threads, [&](std::size_t i) {
      if (transition[i]) f[i] -= share;
    });
  }
}

// Dead-load ghost-force correction (after Shenoy et al. 1999, quasicontinuum): the ghost force
// of a transition atom is what the coupled model gives it beyond the reference full-MD model on
// the initial configuration, i.e. its bridge force minus the LJ force the SPH particles would
// exert as atoms (option A). SPH partners get none: their bridge force is what full SPH would
// give them. Recorded on the first step into the field `ghost_force` (zero on particles that
// are not corrected), mean removed (so linear momentum stays exact), subtracted at every step.
// `before` holds f before this step's bridge forces (first step).
void BridgeForce::correct_ghost_forces(std::vector<Vec3>& f, const std::vector<Vec3>& before) {
  const std::vector<int>& transition = *transition_;
  std::vector<Vec3>& ghost = *ghost_force_;
  if (!ghost_recorded_) {
    std::vector<Vec3> r(f.size(), Vec3::Zero());
    for (std::size_t i = 0; i < f.size(); ++i)
      if (transition[i]) r[i] = f[i] - before[i];
    for_each_pair_in(pairs_, [&](std::size_t p, std::size_t a, std::size_t) {
      if (pairs_.r2[p] < lj_.rc2 && transition[a]) r[a] -= lj_.fpair(pairs_.r2[p]) * pairs_.dx[p];
    });
    Vec3 mean = Vec3::Zero();
    std::size_t corrected = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (transition[i]) ++corrected, mean += r[i];
    if (corrected > 0) mean /= double(corrected);
    for (std::size_t i = 0; i < f.size(); ++i)
      ghost[i] = transition[i] ? Vec3(r[i] - mean) : Vec3(Vec3::Zero());
    ghost_recorded_ = true;
  }
  // Zero where no correction was recorded: f - 0 leaves f unchanged, to the bit.
  parallel_for(f.size(), [&](std::size_t i) { f[i] -= ghost[i]; });
}

void BridgeForce::persist(Scene&, StateIO& io) {
  io("ghost_recorded", ghost_recorded_);
}

}  // namespace mdsph
