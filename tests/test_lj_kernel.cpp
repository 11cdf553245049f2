// LJForce's pair loops (the AVX-512 kernel of engine/md/lj_kernel.hpp where the build has it, and
// the scalar loop of pair_loop.hpp) against a plain double loop over all pairs and all periodic
// images within the cutoff: forces, per-atom energies and per-atom virial stress on thermally
// disordered periodic crystals, a box shorter than two cutoffs, and a mixed MD/SPH scene where
// only MD-MD pairs interact.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "engine/build/builders.hpp"
#include "engine/md/lj_force.hpp"
#include "engine/md/lj_pair.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

constexpr double kA0 = 4.05996;
constexpr double kOmega = 16.7304;

struct Result {
  std::vector<Vec3> f;
  std::vector<double> e;
  std::vector<Sym6> w;
};

// fcc crystal of n^3 cells, every atom displaced by a Gaussian of `sigma` Å per axis; every
// `sph_every`-th particle (if > 0) made an SPH particle.
Scene disordered_crystal(int n, double sigma, int sph_every, unsigned seed) {
  Scene s;
  s.box = Box{Vec3::Zero(), Vec3::Constant(kA0 * n), {true, true, true}};
  FccSpec spec;
  spec.a = kA0;
  spec.cells = {n, n, n};
  build_fcc(s, spec);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for (auto& x : s.particles.x()) x += Vec3(g(rng), g(rng), g(rng));
  if (sph_every > 0)
    for (std::size_t i = 0; i < s.particles.size(); i += std::size_t(sph_every))
      s.particles.kind()[i] = static_cast<int>(Kind::SPH);
  return s;
}

// Plain reference: every pair i < j and every image (and i's own images), within the cutoff.
Result reference(const Scene& s, const LJPair& p) {
  const auto& x = s.particles.x();
  const auto& kind = s.particles.kind();
  const std::size_t n = x.size();
  const Vec3 L = s.box.length();
  const int m = int(std::ceil(std::sqrt(p.rc2) / L.minCoeff())) + 1;
  Result r{std::vector<Vec3>(n, Vec3::Zero()), std::vector<double>(n, 0.0),
           std::vector<Sym6>(n, Sym6::Zero())};
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != 0) continue;
    for (std::size_t j = i; j < n; ++j) {
      if (kind[j] != 0) continue;
      for (int a = -m; a <= m; ++a)
        for (int b = -m; b <= m; ++b)
          for (int c = -m; c <= m; ++c) {
            if (j == i && (a < 0 || (a == 0 && (b < 0 || (b == 0 && c <= 0)))))
              continue;  // i with itself: each image pair once, not the atom itself
            const Vec3 dx = x[i] - x[j] - Vec3(a * L[0], b * L[1], c * L[2]);
            const double r2 = dx.squaredNorm();
            if (r2 >= p.rc2) continue;
            const double fp = p.fpair(r2);
            r.f[i] += fp * dx;
            r.f[j] -= fp * dx;
            const double half = 0.5 * p.energy(r2);
            r.e[i] += half;
            r.e[j] += half;
            Sym6 w;
            w << dx[0] * dx[0], dx[1] * dx[1], dx[2] * dx[2], dx[0] * dx[1], dx[1] * dx[2],
                dx[0] * dx[2];
            w *= -0.5 / kOmega * fp;
            r.w[i] += w;
            r.w[j] += w;
          }
    }
  }
  return r;
}

// LJForce with the given pair loop; `outputs`: energy and stress demanded too.
Result lj_force(Scene s, LJForce::Kernel kernel, bool outputs) {
  Pipeline p(test::lj_engines(true, kOmega));
  for (auto& e : p.engines())
    if (auto* lj = dynamic_cast<LJForce*>(e.get())) lj->set_kernel(kernel);
  if (outputs) {
    test::compute_forces(p, s);
  } else {
    s.dry_run = true;
    p.setup(s);
    for (auto& e : p.engines()) e->step(s);
  }
  Result r{s.particles.f(), {}, {}};
  if (outputs) {
    r.e = s.particles.get<double>("potential_energy");
    r.w = s.particles.get<Sym6>("stress");
  }
  return r;
}

template <class V>
double worst_relative(const std::vector<V>& a, const std::vector<V>& b,
                      const std::vector<int>& kind, bool md_only) {
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (md_only && kind[i] != 0) continue;
    if constexpr (std::is_arithmetic_v<V>) {
      diff = std::max(diff, std::abs(a[i] - b[i]));
      scale = std::max(scale, std::abs(b[i]));
    } else {
      diff = std::max(diff, (a[i] - b[i]).cwiseAbs().maxCoeff());
      scale = std::max(scale, b[i].cwiseAbs().maxCoeff());
    }
  }
  return diff / scale;
}

// Both pair loops, with and without the optional outputs, against the reference.
void check_against_reference(const Scene& s, const std::string& what) {
  const LJPair p(0.392, 2.620, 6.55, true);
  const Result ref = reference(s, p);
  const auto& kind = s.particles.kind();
  {
    const Result v = lj_force(s, LJForce::Kernel::Vector, false);
    const Result c = lj_force(s, LJForce::Kernel::Scalar, false);
    MESSAGE(what << ": force difference vector - scalar, relative: "
                 << worst_relative(v.f, c.f, kind, false));
  }
  for (auto kernel : {LJForce::Kernel::Vector, LJForce::Kernel::Scalar}) {
    for (bool outputs : {false, true}) {
      const Result r = lj_force(s, kernel, outputs);
      INFO(what << ", kernel " << (kernel == LJForce::Kernel::Vector ? "vector" : "scalar")
                << (outputs ? ", with energy and stress" : ", forces only"));
      // Forces of SPH particles are untouched (zero here): compare every particle.
      const double df = worst_relative(r.f, ref.f, kind, false);
      CHECK(df < 1e-12);
      if (outputs) {
        const double de = worst_relative(r.e, ref.e, kind, true);
        const double dw = worst_relative(r.w, ref.w, kind, true);
        MESSAGE(what << (kernel == LJForce::Kernel::Vector ? ", vector" : ", scalar")
                     << ": relative differences to the reference: force " << df << ", energy " << de
                     << ", stress " << dw);
        CHECK(de < 1e-12);
        CHECK(dw < 1e-12);
      }
    }
  }
}

}  // namespace

TEST_CASE("LJ pair loops match a plain double loop: disordered periodic crystal") {
  // 6^3 cells (24.4 Å > 2 (cutoff + skin)): partners without and with image shifts.
  check_against_reference(disordered_crystal(6, 0.12, 0, 11), "6^3 cells, sigma 0.12 Å");
}

TEST_CASE("LJ pair loops match a plain double loop: box shorter than two cutoffs") {
  // 3^3 cells (12.2 Å): several images of one partner and images of an atom itself.
  check_against_reference(disordered_crystal(3, 0.12, 0, 12), "3^3 cells, sigma 0.12 Å");
}

TEST_CASE("LJ pair loops match a plain double loop: mixed MD and SPH particles") {
  // Every 5th particle an SPH particle: only MD-MD pairs interact (LJForce's filtered loops).
  check_against_reference(disordered_crystal(5, 0.12, 5, 13), "5^3 cells, every 5th SPH");
}

TEST_CASE("LJ vector and scalar pair loops agree to rounding on a large crystal") {
  // 20^3 cells, 32,000 atoms (the benchmark's crystal), thermal displacements.
  const Scene s = disordered_crystal(20, 0.1, 0, 14);
  const Result v = lj_force(s, LJForce::Kernel::Vector, false);
  const Result c = lj_force(s, LJForce::Kernel::Scalar, false);
  const double rel = worst_relative(v.f, c.f, s.particles.kind(), false);
  MESSAGE("largest force difference vector - scalar, relative to the largest force: " << rel);
  CHECK(rel < 1e-13);
}
