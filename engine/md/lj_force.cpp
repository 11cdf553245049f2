#include "engine/md/lj_force.hpp"
#include "engine/neighbor/thread_range.hpp"

#include <cmath>

#include <omp.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/material/presets.hpp"
#include "engine/neighbor/pair_loop.hpp"

namespace mdsph {

ParamSchema LJForce::schema() {
  return {
      p_real("epsilon", material::LJAluminium::epsilon, 1e-12, {}, "eV",
             "well depth (Halicioglu & Pound Al)"),
      p_real("sigma", material::LJAluminium::sigma, 1e-6, {}, "Å", "zero-crossing distance"),
      p_real("cutoff", material::LJAluminium::cutoff, 1e-6, {}, "Å",
             "truncation radius rc (default 2.5 sigma)"),
      p_bool("shift", true, "shift the energy by phi(rc) so it is zero at rc (forces unchanged)"),
      p_real("atomic_volume", material::LJAluminium::atomic_volume, 0.0, {}, "Å³",
             "atomic volume Omega for the per-atom stress (default a0^3/4 of the 0 K crystal; "
             "0 = the box volume per atom, for a periodic crystal whose box deforms)"),
  };
}

LJForce::LJForce(const ParamTable& p)
    : Engine(p),
      pair_(p.get_real("epsilon"), p.get_real("sigma"), p.get_real("cutoff"), p.get_bool("shift")),
      cutoff_(p.get_real("cutoff")),
      volume_(p.get_real("atomic_volume")) {}

void LJForce::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("kind");
  access.reads("neighbors");
  access.reads("force");
  access.accumulates("force");
  access.provides("potential_energy");
  access.provides("stress");
  access.provides("lj_virial");  // the atoms' pair virial in `stress`, Scene::lj_virial
  access.needs_neighbors(cutoff_, "cutoff");
  access.computes_pairs("LJ forces of the MD-MD pairs");
}

void LJForce::setup(Scene& scene) {
  filter_ = false;
  for (int k : scene.particles.kind()) filter_ = filter_ || k != static_cast<int>(Kind::MD);
  want_energy_ =
      scene.particles.has("potential_energy") ? scene.demand_flag("potential_energy") : nullptr;
  want_stress_ = scene.particles.has("stress") ? scene.demand_flag("stress") : nullptr;
  want_virial_ = scene.particles.has("stress") ? scene.demand_flag("lj_virial") : nullptr;
  scene.lj_virial = {};  // none yet from this pipeline (the pointer is to this engine's law)
  atoms_ = 0;
  for (int k : scene.particles.kind()) atoms_ += k == static_cast<int>(Kind::MD);
  if (!(volume_ > 0) && !(scene.box.periodic[0] && scene.box.periodic[1] && scene.box.periodic[2]))
    throw ConfigError(
        "LJForce: atomic_volume = 0 (box volume per atom) needs a box periodic along x, y and z");
}

void LJForce::step(Scene& scene) {
  const bool e = want_energy_ && *want_energy_;
  const bool v = (want_stress_ && *want_stress_) || (want_virial_ && *want_virial_);
  // One instantiation per combination: the flags cost nothing when off.
  if (filter_) {
    if (e && v)
      compute<true, true, true>(scene);
    else if (e)
      compute<true, false, true>(scene);
    else if (v)
      compute<false, true, true>(scene);
    else
      compute<false, false, true>(scene);
  } else {
    if (e && v)
      compute<true, true, false>(scene);
    else if (e)
      compute<true, false, false>(scene);
    else if (v)
      compute<false, true, false>(scene);
    else
      compute<false, false, false>(scene);
  }
}

// The AVX-512 loop wherever the build has it. It keeps the scalar code for partners through a
// periodic image, so a box shorter than two cutoffs (all partners are images) runs the scalar
// arithmetic either way; the mixed MD/SPH case (kFilter) masks non-MD partners in the vectors.
bool LJForce::vector_kernel(const Scene&) const {
  if (!lj_kernel_available()) return false;
  if (kernel_ != Kernel::Auto) return kernel_ == Kernel::Vector;
  return true;
}

template <bool kEnergy, bool kVirial, bool kFilter>
void LJForce::compute(Scene& scene) {
  auto& ps = scene.particles;
  const int threads = omp_get_max_threads();
  const int* kind = ps.kind().data();
  std::vector<double> dummy_e;
  std::vector<Sym6> dummy_w;
  auto& pe = kEnergy ? ps.get<double>("potential_energy") : dummy_e;
  auto& st = kVirial ? ps.get<Sym6>("stress") : dummy_w;
  // Reset only the atoms' entries: SPH particles' stress belongs to the SPH engines.
  if constexpr (kEnergy || kVirial)
    parallel_for(ps.size(), threads, [&](std::size_t i) {
      if (kFilter && kind[i] != 0) return;
      if constexpr (kEnergy) pe[i] = 0.0;
      if constexpr (kVirial) st[i] = Sym6::Zero();
    });
  ScatterBuffer<double> energy(pe, kEnergy ? threads : 1, energy_scratch_);
  ScatterBuffer<Sym6> stress(st, kVirial ? threads : 1, stress_scratch_);
  const double rc2 = pair_.rc2;
  // Per-atom stress: sigma_i = -(1/(2 Omega)) sum_j x_ij (x) f_ij; each pair adds half to both.
  const double omega = volume_ > 0 ? volume_ : scene.box.volume() / double(atoms_);
  const double wscale = -0.5 / omega;
  const LJPair p = pair_;
  if constexpr (kVirial) scene.lj_virial = {scene.step, wscale, &pair_};

  if (vector_kernel(scene)) {
    lj_pair_forces_simd<kEnergy, kVirial, kFilter>(scene.neighbors, ps.x(), kind, p, threads,
                                                   workspace_, {ps.f(), energy, stress, wscale});
    if constexpr (kEnergy) energy.reduce();
    if constexpr (kVirial) stress.reduce();
    check_finite(scene);
    return;
  }

  // The scalar loop, one pair at a time.
  ScatterBuffer<Vec3> force(ps.f(), threads, force_scratch_);
  auto fpair = [&](std::size_t i, std::size_t j, double r2) {
    if constexpr (kFilter)
      if (kind[i] != 0 || kind[j] != 0) return 0.0;
    return p.fpair(r2);
  };
  if constexpr (!kEnergy && !kVirial) {
    central_pair_forces(scene.neighbors, ps.x(), rc2, threads, force, fpair, NoExtra{});
  } else {
    central_pair_forces(
        scene.neighbors, ps.x(), rc2, threads, force, fpair,
        [&](int t, std::size_t i, std::size_t j, const Vec3& dx, double r2, double fp) {
          if constexpr (kFilter)
            if (kind[i] != 0 || kind[j] != 0) return;
          if constexpr (kEnergy) {
            const double half = 0.5 * p.energy(r2);
            double* en = energy.for_thread(t);
            en[i] += half;
            en[j] += half;
          }
          if constexpr (kVirial) {
            Sym6 w;
            w << dx[0] * dx[0], dx[1] * dx[1], dx[2] * dx[2], dx[0] * dx[1], dx[1] * dx[2],
                dx[0] * dx[2];
            w *= wscale * fp;
            Sym6* s = stress.for_thread(t);
            s[i] += w;
            s[j] += w;
          }
        });
  }
  force.reduce();
  if constexpr (kEnergy) energy.reduce();
  if constexpr (kVirial) stress.reduce();
  check_finite(scene);
}

void LJForce::check_finite(const Scene& scene) const {
  const auto& f = scene.particles.f();
  const std::size_t n = f.size();
  const double sum = parallel_sum(n, 0.0, [&](std::size_t i) { return f[i].squaredNorm(); });
  if (std::isfinite(sum)) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!f[i].allFinite())
      throw NumericalError(name(), scene.step, scene.particles.id()[i],
                           "force is not finite: two particles (almost) coincide");
  throw NumericalError(name(), scene.step, -1, "forces overflowed");
}

}  // namespace mdsph
