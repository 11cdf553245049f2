// LJ aluminium on the perfect 0 K fcc lattice (docs/physics.md §8): cohesive energy, zero-stress
// lattice constant, elastic constants by finite differences, uniaxial strain.
#include <doctest/doctest.h>

#include <cmath>

#include "approx.hpp"
#include "engine/build/builders.hpp"
#include "engine/core/units.hpp"
#include "engine/md/lj_pair.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

constexpr double kA0 = 4.05996;
constexpr double kOmega0 = kA0 * kA0 * kA0 / 4.0;

// Independent reference: direct sum over fcc sites within rc around one atom (no periodic box).
double lattice_energy_per_atom(double a, bool shift) {
  const LJPair p(0.392, 2.620, 6.55, shift);
  const int m = int(std::ceil(6.55 / a)) + 1;
  static const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  double e = 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -m; k <= m; ++k)
        for (const auto& b : basis) {
          const Vec3 r = a * Vec3(i + b[0], j + b[1], k + b[2]);
          const double r2 = r.squaredNorm();
          if (r2 > 0 && r2 < p.rc2) e += 0.5 * p.energy(r2);
        }
  return e;
}

// Periodic crystal of n^3 cells, box edges a*n*(1+strain_a); returns (energy/atom, box stress).
struct BoxState {
  double energy;
  Sym6 stress;  // eV/Å³
};
BoxState periodic_crystal(double a, int n, const Vec3& stretch, bool shift) {
  Scene s;
  const Vec3 L = a * n * stretch;
  s.box = Box{Vec3::Zero(), L, {true, true, true}};
  FccSpec spec;
  spec.a = a;
  spec.cells = {n, n, n};
  build_fcc(s, spec);
  for (auto& x : s.particles.x()) x = x.cwiseProduct(stretch);
  Pipeline p(test::lj_engines(shift));
  test::compute_forces(p, s);
  BoxState out{0, Sym6::Zero()};
  for (double e : s.particles.get<double>("potential_energy")) out.energy += e;
  for (const auto& st : s.particles.get<Sym6>("stress")) out.stress += st * kOmega0;
  out.energy /= double(s.particles.size());
  out.stress /= s.box.volume();
  return out;
}

// Zero-pressure lattice constant by bisection on sigma_xx (direct lattice sums, our pipeline).
double zero_stress_a0() {
  double lo = 4.0, hi = 4.1;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double sxx = periodic_crystal(mid, 4, Vec3::Ones(), true).stress[0];
    (sxx < 0 ? lo : hi) = mid;  // compressed (sxx < 0) below a0
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("LJ fcc lattice: cohesive energy equals the direct lattice sum") {
  const double direct = lattice_energy_per_atom(kA0, false);
  CHECK(direct == test::rel(-3.17505, 2e-6));
  const BoxState st = periodic_crystal(kA0, 4, Vec3::Ones(), false);
  CHECK(std::abs(st.energy / direct - 1.0) < 1e-10);
  const BoxState shifted = periodic_crystal(kA0, 4, Vec3::Ones(), true);
  CHECK(std::abs(shifted.energy / lattice_energy_per_atom(kA0, true) - 1.0) < 1e-10);
  CHECK(shifted.energy == test::rel(-2.92560, 2e-6));
}

TEST_CASE("LJ fcc lattice: a0 = 4.05996 Å is the zero-stress lattice constant") {
  const double a0 = zero_stress_a0();
  CHECK(std::abs(a0 - kA0) < 5e-6);  // the quoted value is a0 rounded to 5 decimals
  const BoxState exact = periodic_crystal(a0, 4, Vec3::Ones(), true);
  for (int c = 0; c < 6; ++c) CHECK(std::abs(exact.stress[c]) < 1e-8);
  // At the rounded a0 the residual stress is what the rounding (< 5e-6 Å) implies: < 1e-4 eV/Å³.
  const BoxState rounded = periodic_crystal(kA0, 4, Vec3::Ones(), true);
  for (int c = 0; c < 3; ++c) CHECK(std::abs(rounded.stress[c]) < 1e-4);
  for (int c = 3; c < 6; ++c) CHECK(std::abs(rounded.stress[c]) < 1e-10);
}

TEST_CASE("LJ fcc lattice: finite-difference C11 and C12 in a periodic box") {
  const double a0 = zero_stress_a0();
  const double e = 1e-4;
  const Sym6 plus = periodic_crystal(a0, 4, Vec3(1 + e, 1, 1), true).stress;
  const Sym6 minus = periodic_crystal(a0, 4, Vec3(1 - e, 1, 1), true).stress;
  const double c11 = (plus[0] - minus[0]) / (2 * e) * units::kEvPerA3ToGPa;
  const double c12 = (plus[1] - minus[1]) / (2 * e) * units::kEvPerA3ToGPa;
  CHECK(c11 == test::rel(341.4, 1e-3));
  CHECK(c12 == test::rel(194.4, 1e-3));
  CHECK(c11 / units::kEvPerA3ToGPa == test::rel(2.12976, 1e-4));
  CHECK(c12 / units::kEvPerA3ToGPa == test::rel(1.21245, 1e-4));
}

TEST_CASE("LJ fcc lattice: finite-difference C44 from a sheared open cluster") {
  // The orthorhombic periodic box cannot shear, so C44 comes from the per-atom virial stress of
  // the central atom of an open cluster (no periodic images; it is fully coordinated).
  const double a0 = zero_stress_a0();
  const double g = 1e-4;
  auto central_stress = [&](double gamma) {
    Scene s;
    s.box = Box{Vec3::Constant(-20), Vec3::Constant(20), {false, false, false}};
    FccSpec spec;
    spec.a = a0;
    spec.cells = {5, 5, 5};
    spec.origin = Vec3::Constant(-2.5 * a0);
    build_fcc(s, spec);
    std::size_t centre = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      if (s.particles.x()[i].norm() < s.particles.x()[centre].norm()) centre = i;
    // Symmetric shear: eps_xy = gamma / 2, applied to positions about the centre atom.
    const Vec3 c = s.particles.x()[centre];
    for (auto& x : s.particles.x()) {
      const Vec3 d = x - c;
      x = c + Vec3(d[0] + 0.5 * gamma * d[1], d[1] + 0.5 * gamma * d[0], d[2]);
    }
    const double volume = (a0 * a0 * a0 / 4.0) * (1.0 - 0.25 * gamma * gamma);
    const std::int64_t centre_id = s.particles.id()[centre];
    Pipeline p(test::lj_engines(true, volume));
    test::compute_forces(p, s);  // CellBinner sorts the atoms: find the centre by its id
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      if (s.particles.id()[i] == centre_id) centre = i;
    REQUIRE(s.particles.id()[centre] == centre_id);
    return s.particles.get<Sym6>("stress")[centre];
  };
  const Sym6 plus = central_stress(g), minus = central_stress(-g);
  // sigma_xy = C44 * gamma (engineering shear strain gamma = 2 eps_xy)
  const double c44 = (plus[3] - minus[3]) / (2 * g) * units::kEvPerA3ToGPa;
  CHECK(c44 == test::rel(194.4, 1e-3));
  const Sym6 zero = central_stress(0.0);
  for (int k = 0; k < 6; ++k) CHECK(std::abs(zero[k]) < 1e-8);  // bulk atom at a0: no stress
}

TEST_CASE("LJ fcc lattice: uniaxial strain of 1% along y gives sigma_yy = 3.264 GPa") {
  const BoxState st = periodic_crystal(kA0, 4, Vec3(1, 1.01, 1), true);
  // Tension positive; docs/physics.md §8: sigma_yy = 3.264 GPa, sigma_xx = 1.824 GPa.
  CHECK(st.stress[1] * units::kEvPerA3ToGPa == test::rel(3.264, 0.01 / 3.264));
  CHECK(st.stress[0] * units::kEvPerA3ToGPa == test::rel(1.824, 0.01 / 1.824));
}
