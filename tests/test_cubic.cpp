// Cubic anisotropic elasticity of the SPH solid (engine/material/cubic.hpp, docs/physics.md §5.7)
// against exact answers: the isotropic limit equals the Hooke/Jaumann law of the isotropic
// material, rotation covariance, the Christoffel wave speeds of [100], [110], [111], the LJ
// crystal's 0 K constants from the lattice against finite differences of the lattice energy, the
// fastest wave in the time-step speed, energy conservation of an elastic TLSPH block, uniaxial
// strain along [110] and [111] in both engines, and the checks of bad constants and orientations.
// The front speed of a running column is tests/test_cubic_wave.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "approx.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/units.hpp"
#include "engine/material/cubic.hpp"
#include "engine/material/material_params.hpp"
#include "engine/material/presets.hpp"
#include "engine/material/solid.hpp"
#include "scene_util.hpp"
#include "test_util.hpp"

using namespace mdsph;
using namespace mdsph::material;

namespace {

Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

Mat3 random_matrix(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Mat3 m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m(a, b) = u(rng);
  return m;
}

double rel_diff(const Mat3& a, const Mat3& b) {
  return (a - b).norm() / std::max(a.norm(), b.norm());
}

CubicElastic lj_cubic_elastic(const Mat3& Q = Mat3::Identity()) {
  const LatticeConstants& c = lj_aluminium_constants();
  return {c.C11, c.C12, c.C44, Q};
}

// Kinetic + hyperelastic energy of a TLSPH block of cubic material c (axes Q0), eV: sum m v²/2 +
// V0 W(E), W = 1/2 E : C(Q0) : E of the Green-Lagrange strain E; `kin` gets the kinetic part.
double cubic_block_energy(const ParticleStore& ps, const CubicElastic& c, const Mat3& Q0,
                          double& kin) {
  const auto& F = ps.get<Mat3>("deformation_gradient");
  const auto& V0 = ps.get<double>("reference_volume");
  kin = 0;
  double pot = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    kin += 0.5 * ps.m()[i] * ps.v()[i].squaredNorm() * units::kMvv2e;
    const Mat3 E = 0.5 * (F[i].transpose() * F[i] - Mat3::Identity());
    pot += V0[i] * 0.5 * (E.cwiseProduct(cubic_stress(c, Q0, E))).sum();
  }
  return kin + pot;
}
}  // namespace

TEST_CASE("cubic: the isotropic limit equals the Jaumann Hooke law over a strain history") {
  // C11 = lambda + 2 mu, C12 = lambda, C44 = mu; any orientation. 200 steps of a random L.
  const J2Material iso = lj_consistent();
  const double mu = iso.G(), lambda = iso.lambda();
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Mat3 Q = trial == 0 ? Mat3(Mat3::Identity()) : random_rotation(rng);
    const CubicElastic c{lambda + 2.0 * mu, lambda, mu, Q};
    Mat3 Si = Mat3::Zero(), Sc = Mat3::Zero(), Qc = Q;
    double worst = 0;
    for (int step = 0; step < 200; ++step) {
      const Mat3 L = random_matrix(rng, 0.05);
      Si = jaumann_trial(Si, L, mu, 0.001);
      Sc = cubic_jaumann_trial(Sc, L, c, Qc, 0.001);
      Qc = rotate_with_spin(Qc, L, 0.001);
      worst = std::max(worst, rel_diff(Si, Sc));
    }
    MESSAGE("isotropic limit, orientation " << trial << ": max relative difference " << worst);
    CHECK(worst < 1e-13);
  }
  // With J2 plasticity: the cubic update of SolidMaterial against the isotropic one.
  SolidMaterial a, b;
  a.j2 = saitoh2010();
  b.j2 = a.j2;
  b.is_cubic = true;
  b.cubic = {a.j2.lambda() + 2.0 * a.j2.G(), a.j2.lambda(), a.j2.G(), Mat3::Identity()};
  std::vector<Sym6> S1(1, Sym6::Zero()), S2(1, Sym6::Zero()), st1(1), st2(1);
  std::vector<double> e1(1, 0.0), e2(1, 0.0), p1(1), p2(1);
  std::vector<int> y1(1), y2(1);
  const SolidFields f1{S1, e1, y1, p1, st1}, f2{S2, e2, y2, p2, st2};
  Mat3 L = Mat3::Zero();
  L(0, 0) = 1.0, L(1, 1) = -0.4, L(0, 1) = 0.3;  // 1/ps: yields within 0.1 ps
  double worst = 0;
  for (int step = 0; step < 100; ++step) {
    const Mat3 s1 = a.update(f1, 0, L, 1.6, 1.6, 0.001, true);
    const Mat3 s2 = b.update_cubic(f2, 0, L, 1.6, 1.6, 0.001, true, Mat3::Identity());
    worst = std::max(worst, rel_diff(s1, s2));
    CHECK(std::abs(e1[0] - e2[0]) <= 1e-12 * std::max(e1[0], 1e-12));
  }
  CHECK(e1[0] > 0.01);  // it did yield
  MESSAGE("isotropic limit with J2 return: max relative stress difference " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("cubic: a rotated crystal under the rotated strain rate gives the rotated stress") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 Q = random_rotation(rng), R = random_rotation(rng);
    const CubicElastic c = lj_cubic_elastic(Q);
    const Mat3 A = random_matrix(rng, 0.01);
    const Mat3 S = deviator(A + A.transpose());
    const Mat3 L = random_matrix(rng, 0.1);
    const Mat3 S1 = cubic_jaumann_trial(S, L, c, Q, 0.001);
    const Mat3 S2 = cubic_jaumann_trial(R * S * R.transpose(), R * L * R.transpose(), c,
                                        Q * R.transpose(), 0.001);
    CHECK(rel_diff(R * S1 * R.transpose(), S2) < 1e-12);
    // The axes turned by the spin are covariant too.
    const Mat3 Q1 = rotate_with_spin(Q, L, 0.001);
    const Mat3 Q2 = rotate_with_spin(Q * R.transpose(), R * L * R.transpose(), 0.001);
    CHECK(rel_diff(Q1 * R.transpose(), Q2) < 1e-12);
    CHECK((Q1 * Q1.transpose() - Mat3::Identity()).norm() < 1e-14);
    // sigma = C : eps maps deviators to deviators and I to 3K I.
    CHECK(std::abs(cubic_stress(c, Q, S).trace()) < 1e-14 * S.norm() * c.C11);
    CHECK(rel_diff(cubic_stress(c, Q, Mat3::Identity()), 3.0 * c.K() * Mat3::Identity()) < 1e-14);
  }
}

TEST_CASE("cubic: Christoffel wave speeds along [100], [110], [111] are the analytic ones") {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 2; ++trial) {
    const Mat3 Q = trial == 0 ? Mat3(Mat3::Identity()) : random_rotation(rng);
    const CubicElastic c = lj_cubic_elastic(Q);
    const double C11 = c.C11, C12 = c.C12, C44 = c.C44;
    auto speeds = [&](Vec3 n_crystal) {  // sorted rho v^2 of the direction (crystal frame)
      const Vec3 n = Q.transpose() * n_crystal.normalized();  // box frame
      Eigen::SelfAdjointEigenSolver<Mat3> es(christoffel(c, n));
      return Vec3(es.eigenvalues());
    };
    auto check3 = [&](Vec3 got, Vec3 want) {
      std::sort(want.data(), want.data() + 3);
      for (int k = 0; k < 3; ++k) CHECK(got[k] == test::rel(want[k], 1e-13));
    };
    check3(speeds({1, 0, 0}), {C11, C44, C44});
    check3(speeds({1, 1, 0}), {0.5 * (C11 + C12 + 2 * C44), C44, 0.5 * (C11 - C12)});
    const double t111 = (C11 - C12 + C44) / 3.0;
    check3(speeds({1, 1, 1}), {(C11 + 2 * C12 + 4 * C44) / 3.0, t111, t111});
    // The fastest wave of any direction (sampled) is max_longitudinal_modulus, not above it.
    double best = 0;
    std::normal_distribution<double> g;
    for (int k = 0; k < 20000; ++k) best = std::max(best, speeds(Vec3(g(rng), g(rng), g(rng)))[2]);
    CHECK(best <= c.max_longitudinal_modulus() * (1 + 1e-12));
    CHECK(best == test::rel(c.max_longitudinal_modulus(), 2e-3));
  }
  // The LJ crystal: [111] is the fastest; rho0 = 1.61273 amu/Å³.
  const CubicElastic c = lj_cubic_elastic();
  const double rho0 = LJAluminium::rho0();
  const double v100 = std::sqrt(units::kFtm2v * c.C11 / rho0);
  const double v111 = std::sqrt(units::kFtm2v * (c.C11 + 2 * c.C12 + 4 * c.C44) / 3.0 / rho0);
  MESSAGE("LJ Al: v_L[100] = " << v100 << " Å/ps, v_L[111] = " << v111 << " Å/ps, v_T[100] = "
                               << std::sqrt(units::kFtm2v * c.C44 / rho0) << " Å/ps");
  CHECK(v100 == test::rel(112.9, 1e-3));  // docs/physics.md: sqrt(C11/rho0) = 112.9 Å/ps
  CHECK(c.max_longitudinal_modulus() == (c.C11 + 2 * c.C12 + 4 * c.C44) / 3.0);
}

TEST_CASE("cubic: the time-step wave speed of a cubic material is its fastest wave") {
  const auto table = [](const std::map<std::string, ParamValue>& given) {
    return validate_params(SolidMaterial::schema(), given, "test");
  };
  const CubicElastic c = lj_cubic_elastic();
  const SolidMaterial m = SolidMaterial::from_params(
      table({{"C11", c.C11}, {"C12", c.C12}, {"C44", c.C44}, {"hardening", std::string("none")}}),
      "test");
  REQUIRE(m.is_cubic);
  SPHSettings sph;
  sph.rho0 = LJAluminium::rho0();
  m.publish_wave_speeds(sph);
  CHECK(sph.cL ==
        test::rel(std::sqrt(units::kFtm2v * c.max_longitudinal_modulus() / sph.rho0), 1e-15));
  CHECK(sph.c0 == test::rel(std::sqrt(units::kFtm2v * c.K() / sph.rho0), 1e-15));
  // The isotropic equivalent: K and the Voigt shear modulus.
  CHECK(m.j2.K() == test::rel(c.K(), 1e-14));
  CHECK(m.j2.G() == test::rel(c.G_voigt(), 1e-14));
}

TEST_CASE("cubic: the LJ crystal's 0 K constants from the lattice match finite differences") {
  const LatticeConstants& lc = lj_aluminium_constants();
  MESSAGE("lattice: a0 = " << lc.a0 << " Å, C11 = " << lc.C11 / units::kGPa
                           << " GPa, C12 = " << lc.C12 / units::kGPa
                           << " GPa, C44 = " << lc.C44 / units::kGPa << " GPa");
  CHECK(lc.a0 == test::rel(LJAluminium::a0, 2e-6));  // 4.05996 Å (presets.hpp)
  // docs/physics.md §8: C11 = 2.12976, C12 = C44 = 1.21245 eV/Å³.
  CHECK(lc.C11 == test::rel(2.12976, 1e-5));
  CHECK(lc.C12 == test::rel(1.21245, 1e-5));
  CHECK(lc.C44 == test::rel(1.21245, 1e-5));
  // Independent: second differences of the lattice energy per volume, W(F) = E(F)/Omega0, with
  // E(F) = 1/2 sum phi(|F r|) over the sites within the cutoff of the reference lattice.
  const double eps = LJAluminium::epsilon, sig = LJAluminium::sigma, rc = LJAluminium::cutoff;
  const double a = lc.a0, omega = a * a * a / 4.0;
  static const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  auto W = [&](const Mat3& F) {
    double e = 0;
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j)
        for (int k = -3; k <= 3; ++k)
          for (const auto& b : basis) {
            const Vec3 r = a * Vec3(i + b[0], j + b[1], k + b[2]);
            const double r0 = r.norm();
            if (!(r0 > 0) || !(r0 < rc)) continue;
            const double s6 = std::pow(sig / (F * r).norm(), 6);
            e += 0.5 * 4.0 * eps * (s6 * s6 - s6);
          }
    return e / omega;
  };
  const double h = 1e-4;
  auto F = [](double exx, double eyy, double gxy) {
    Mat3 m = Mat3::Identity();
    m(0, 0) += exx, m(1, 1) += eyy, m(0, 1) += gxy;
    return m;
  };
  const double W0 = W(F(0, 0, 0));
  const double c11 = (W(F(h, 0, 0)) - 2 * W0 + W(F(-h, 0, 0))) / (h * h);
  const double c12 =
      (W(F(h, h, 0)) - W(F(h, -h, 0)) - W(F(-h, h, 0)) + W(F(-h, -h, 0))) / (4 * h * h);
  const double c44 = (W(F(0, 0, h)) - 2 * W0 + W(F(0, 0, -h))) / (h * h);  // simple shear
  MESSAGE("finite differences: C11 = " << c11 / units::kGPa << ", C12 = " << c12 / units::kGPa
                                       << ", C44 = " << c44 / units::kGPa << " GPa");
  CHECK(lc.C11 == test::rel(c11, 1e-5));
  CHECK(lc.C12 == test::rel(c12, 1e-5));
  CHECK(lc.C44 == test::rel(c44, 1e-5));
  // The preset hands these to the prelude (GPa).
  const auto fields = preset_fields(*find_material_preset("lj_cubic"));
  REQUIRE(fields.size() == 7);
  CHECK(fields[0].key == "C11");
  CHECK(std::get<double>(fields[0].value) == test::rel(lc.C11 / units::kGPa, 1e-15));
  CHECK(std::get<double>(fields[0].value) == test::rel(341.2, 1e-3));
  CHECK(std::get<double>(fields[1].value) == test::rel(194.3, 1e-3));
  CHECK(std::get<double>(fields[2].value) == test::rel(194.3, 1e-3));
}

TEST_CASE("cubic: bad constants and orientations are ConfigErrors naming the value") {
  const CubicElastic c = lj_cubic_elastic();
  auto make = [&](double C11, double C12, double C44, const std::string& orientation) {
    std::map<std::string, ParamValue> g{
        {"C11", C11}, {"C12", C12}, {"C44", C44}, {"hardening", std::string("none")}};
    if (!orientation.empty()) g["orientation"] = orientation;
    return SolidMaterial::from_params(validate_params(SolidMaterial::schema(), g, "TLSPH"),
                                      "TLSPH");
  };
  CHECK_NOTHROW(make(c.C11, c.C12, c.C44, ""));
  CHECK_NOTHROW(make(c.C11, c.C12, c.C44, "0 1 0, 0 0 1, 1 0 0"));
  CHECK_THROWS_WITH_AS(make(c.C12, c.C12, c.C44, ""), doctest::Contains("C11 - C12 = 0 GPa"),
                       ConfigError);
  CHECK_THROWS_WITH_AS(make(c.C11, c.C12, 0.0, ""), doctest::Contains("C44 = 0 GPa must be > 0"),
                       ConfigError);
  CHECK_THROWS_WITH_AS(make(1.0, -0.6, c.C44, ""), doctest::Contains("C11 + 2 C12 = "),
                       ConfigError);
  CHECK_THROWS_WITH_AS(make(c.C11, c.C12, c.C44, "1 0 0, 0 1 0, 0 0 -1"),
                       doctest::Contains("is not a rotation"), ConfigError);
  CHECK_THROWS_WITH_AS(make(c.C11, c.C12, c.C44, "1 0 0, 0 1 0, 0 0 2"),
                       doctest::Contains("is not a rotation"), ConfigError);
  CHECK_THROWS_WITH_AS(make(c.C11, c.C12, c.C44, "1 0 0, 0 1 0"),
                       doctest::Contains("not three rows of three numbers"), ConfigError);
  // Mixed or incomplete tables.
  const auto tab = [](const std::map<std::string, ParamValue>& g) {
    return SolidMaterial::from_params(validate_params(SolidMaterial::schema(), g, "SPHStress"),
                                      "SPHStress");
  };
  CHECK_THROWS_WITH_AS(
      tab({{"E", 1.0}, {"nu", 0.3}, {"C11", 2.0}, {"hardening", std::string("none")}}),
      doctest::Contains("not both"), ConfigError);
  CHECK_THROWS_WITH_AS(tab({{"C11", 2.0}, {"C12", 1.0}, {"hardening", std::string("none")}}),
                       doctest::Contains("C44 is missing"), ConfigError);
  CHECK_THROWS_WITH_AS(tab({{"nu", 0.3}, {"hardening", std::string("none")}}),
                       doctest::Contains("parameter 'E' (number) is required"), ConfigError);
}

TEST_CASE("cubic: an elastic TLSPH block of a turned cubic crystal conserves energy") {
  // A free 6 x 6 x 6 block, velocity field of standing modes (longitudinal and shear, the free
  // block's fundamental cos(pi x/L), zero mean), LJ cubic constants in a random orientation, no
  // hourglass control (its energy is not counted), no viscosity. Energy: kinetic + sum V0 W(E),
  // W = 1/2 E : C(Q0) : E of the Green-Lagrange strain, the hyperelastic energy that the rate law
  // (and the linear EOS) match to second order in the strain: the mismatch, relative to the
  // energy, is of the order of the strain amplitude, so it must fall with the amplitude.
  std::mt19937_64 rng(5);
  const Mat3 Q0 = random_rotation(rng);
  const CubicElastic c = lj_cubic_elastic(Q0);
  auto run = [&](double amplitude, double& k0, double& kmin) {
    char v[256];
    std::snprintf(v, sizeof v,
                  "set_velocity { fn = function(x, y, z) local k, a = math.pi / 15, %.17g\n"
                  "  return 0.3 * a * math.cos(k * x), a * (0.2 * math.cos(k * x) + 0.2 * "
                  "math.cos(k * z)), 0.25 * a * math.cos(k * y) end }\n",
                  amplitude);
    const std::string text =
        "box { lo = {-20, -20, -20}, hi = {40, 40, 40}, periodic = {false, false, false} }\n"
        "block { lo = {0, 0, 0}, hi = {15, 15, 15}, spacing = 2.5, density = 1.61273 }\n"
        "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.61273 }\n"
        "simulation { dt = 0.001, steps = 400 }\n" +
        std::string(v) +
        "engines { ForceReset {},\n"
        "  TLSPH(with(materials.lj_cubic, { hardening = \"none\", hourglass = 0, orientation = " +
        test::lua_matrix(Q0) +
        " })),\n"
        "  Integrator {} }\n";
    test::Loaded s = test::load_text("cubic_energy", text);
    const auto& ps = s.scene.scene->particles;
    auto energy = [&](double& kin) { return cubic_block_energy(ps, c, Q0, kin); };
    kmin = 1e300;
    const double e0 = energy(k0);
    double drift = 0;
    for (int block = 0; block < 40; ++block) {
      s.pipeline->run(*s.scene.scene, 10);
      double k = 0;
      const double e = energy(k);
      kmin = std::min(kmin, k);
      drift = std::max(drift, std::abs(e - e0));
    }
    return drift / k0;
  };
  double k0 = 0, kmin = 0;
  const double big = run(1.0, k0, kmin);
  MESSAGE("cubic TLSPH block, v ~ 0.3 Å/ps: kinetic " << k0 << " eV, min " << kmin
                                                      << " eV, max |E - E0|/E0 " << big);
  CHECK(kmin < 0.5 * k0);  // the energy did go into strain (and back)
  const double small = run(0.1, k0, kmin);
  MESSAGE("cubic TLSPH block, v ~ 0.03 Å/ps: kinetic " << k0 << " eV, min " << kmin
                                                       << " eV, max |E - E0|/E0 " << small);
  CHECK(kmin < 0.5 * k0);
  CHECK(big < 1e-2);
  CHECK(small < 1e-3);
  CHECK(small < 0.2 * big);  // the mismatch is of order of the strain, not a constant drift
}

TEST_CASE(
    "cubic: uniaxial strain along [110] and [111] in both formulations gives the analytic "
    "moduli") {
  // Periodic in x and z, open in y; v_y = rate (y - 20) prescribed: uniaxial strain 1e-3 along y
  // after 0.1 ps. Box y is the crystal's [110] (rows [100] = (s, s, 0), [010] = (-s, s, 0)) or
  // [111]. sigma_yy = rho v_L^2 of that direction times the strain (the Christoffel moduli);
  // [110]: sigma_xx = (C11 + C12 - 2 C44)/2 eps (x along [1-10]), sigma_zz = C12 eps.
  const CubicElastic c = lj_cubic_elastic();
  const double s = 1.0 / std::sqrt(2.0);
  Mat3 Q110;
  Q110 << s, s, 0, -s, s, 0, 0, 0, 1;
  const Vec3 n111 = Vec3(1, 1, 1).normalized(), c1 = Vec3(1, -1, 0).normalized();
  Mat3 Q111;
  Q111.col(0) = c1, Q111.col(1) = n111, Q111.col(2) = c1.cross(n111);
  // form 0: TLSPH, 1: TLSPH with multiple time stepping (mts_cfl 0.3: 0.3 h/c_L = 7.1 fs with
  // c_L the fastest, [111], speed, so strides of 4 steps; the [100] speed would give 8.6 fs and
  // strides of 8; 100 steps end on a due step), 2: SPHStress.
  for (int form = 0; form < 3; ++form) {
    const bool total = form < 2;
    for (int dir = 0; dir < 2; ++dir) {
      const Mat3& Q = dir == 0 ? Q110 : Q111;
      const std::string mat =
          "with(materials.lj_cubic, { hardening = \"none\", orientation = " + test::lua_matrix(Q) +
          (form == 1 ? ", mts = true, mts_cfl = 0.3" : "") + " })";
      const std::string engines = total ? "  TLSPH(" + mat + "),\n"
                                        : "  CellBinner {}, SPHDensity {}, SPHStress(with(" + mat +
                                              ", { correction = true })),\n";
      const std::string text =
          "box { lo = {0, -20, 0}, hi = {10, 60, 10}, periodic = {true, false, true} }\n"
          "block { lo = {0, 0, 0}, hi = {10, 40, 10}, spacing = 2.5, density = 1.61273, group = "
          "\"all_sph\" }\n"
          "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.61273 }\n"
          "simulation { dt = 0.001, steps = 100 }\n"
          "set_velocity { fn = function(x, y, z) return 0, 0.01 * (y - 20), 0 end }\n"
          "engines { ForceReset {},\n" +
          engines + "  Integrator { moving = {\"all_sph\"} } }\n";
      test::Loaded sc = test::load_text("cubic_uniaxial", text);
      sc.pipeline->run(*sc.scene.scene, 100);  // strain 1e-3 (exp(0.001) - 1 = 1.0005e-3)
      const auto& ps = sc.scene.scene->particles;
      if (form == 1)
        for (int st : ps.get<int>("time_stride")) REQUIRE(st == 4);
      const double eps = 1e-3;
      const double Myy =
          dir == 0 ? 0.5 * (c.C11 + c.C12 + 2 * c.C44) : (c.C11 + 2 * c.C12 + 4 * c.C44) / 3.0;
      Mat3 e = Mat3::Zero();
      e(1, 1) = eps;
      const Mat3 want = cubic_stress(c, Q, e);  // xx, zz of the turned crystal
      CHECK(want(1, 1) == test::rel(Myy * eps, 1e-13));
      if (dir == 0) {
        CHECK(want(0, 0) == test::rel(0.5 * (c.C11 + c.C12 - 2 * c.C44) * eps, 1e-12));
        CHECK(want(2, 2) == test::rel(c.C12 * eps, 1e-12));
      }
      int checked = 0;
      double worst = 0;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const double y = ps.x()[i][1];
        if (!total && (y < 10 || y > 30)) continue;  // updated: interior, 2h from the open ends
        const Sym6& st = ps.get<Sym6>("stress")[i];
        // Tolerances as the isotropic tests of test_tlsph.cpp / test_sph.cpp (the EOS is linear
        // in rho/rho0 - 1, the updated density the continuity equation).
        const double tol = total ? 0.005 : 0.01;
        CHECK(st[1] == test::rel(want(1, 1), tol));
        CHECK(st[0] == test::rel(want(0, 0), 3 * tol));
        CHECK(st[2] == test::rel(want(2, 2), 3 * tol));
        worst = std::max(worst, std::abs(st[1] / want(1, 1) - 1));
        ++checked;
      }
      MESSAGE(std::string(form == 0   ? "TLSPH"
                          : form == 1 ? "TLSPH mts"
                                      : "SPHStress")
              << (dir == 0 ? " [110]" : " [111]") << ": sigma_yy/expected - 1 at most " << worst
              << " over " << checked << " particles");
      CHECK(checked > 10);
    }
  }
}

TEST_CASE("cubic: SPHStress turns each particle's crystal axes with the spin") {
  // A block rotating about z at omega = 0.1 rad/ps (prescribed velocities, kernel-corrected
  // velocity gradient: L = W (I + W t)^-1, whose skew part is W to O((omega t)^2)); after 0.1 ps
  // every particle's axes are Q0 R(omega t)^T, R the rotation about z.
  std::mt19937_64 rng(9);
  const Mat3 Q0 = random_rotation(rng);
  const std::string text =
      "box { lo = {-20, -20, -20}, hi = {40, 40, 40}, periodic = {false, false, false} }\n"
      "block { lo = {0, 0, 0}, hi = {15, 15, 15}, spacing = 2.5, density = 1.61273, group = "
      "\"all_sph\" }\n"
      "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.61273 }\n"
      "simulation { dt = 0.001, steps = 100 }\n"
      "set_velocity { fn = function(x, y, z) return -0.1 * (y - 7.5), 0.1 * (x - 7.5), 0 end }\n"
      "engines { ForceReset {}, CellBinner {}, SPHDensity {},\n"
      "  SPHStress(with(materials.lj_cubic, { hardening = \"none\", correction = true, "
      "orientation = " +
      test::lua_matrix(Q0) +
      " })),\n"
      "  Integrator { moving = {\"all_sph\"} } }\n";
  test::Loaded s = test::load_text("cubic_spin", text);
  const auto& Q = s.scene.scene->particles.get<Mat3>("crystal_orientation");
  for (const Mat3& q : Q) REQUIRE((q - Q0).norm() == 0.0);  // set at setup
  s.pipeline->run(*s.scene.scene, 100);
  const Mat3 R = Eigen::AngleAxisd(0.1 * 0.1, Vec3::UnitZ()).toRotationMatrix();
  double worst = 0;
  for (const Mat3& q : Q) worst = std::max(worst, (q - Q0 * R.transpose()).cwiseAbs().maxCoeff());
  MESSAGE("axes after 0.01 rad of spin: max |Q - Q0 R^T| = " << worst);
  CHECK(worst < 1e-6);  // against a change of 1e-2
  CHECK((Q[0] - Q0).cwiseAbs().maxCoeff() > 1e-3);
}

TEST_CASE("cubic: J2 on the cubic predictor yields where the cubic deviator reaches sigma_y") {
  // Uniaxial strain along [100] at 1/ps, steps of 1 fs: sigma_yy - sigma_xx = (C11 - C12) eps, so
  // first yield at eps = sigma_y/(C11 - C12) (the isotropic equivalent would give sigma_y/(2 G_V)).
  // After yield the equivalent stress is sigma_f(eps_p) and each increment solves the radial
  // return with 3 G_V: sbar* - 3 G_V d_eps_p = sigma_f(eps_p_n + d_eps_p).
  SolidMaterial m;
  const CubicElastic c = lj_cubic_elastic();
  m.is_cubic = true;
  m.cubic = c;
  m.j2 = lj_consistent();  // Table 1 plastic constants; E, nu replaced by the Voigt equivalent
  const double K = c.K(), G = c.G_voigt();
  m.j2.E = 9.0 * K * G / (3.0 * K + G);
  m.j2.nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  std::vector<Sym6> S(1, Sym6::Zero()), st(1);
  std::vector<double> ep(1, 0.0), p(1);
  std::vector<int> y(1, 0);
  const SolidFields f{S, ep, y, p, st};
  Mat3 L = Mat3::Zero();
  L(1, 1) = 1.0;
  const double dt = 1e-3;
  double eps = 0, first = -1;
  for (int k = 0; k < 100; ++k) {
    const Mat3 Sn = to_mat3(S[0]);
    const double ep_n = ep[0];
    const Mat3 trial = cubic_jaumann_trial(Sn, L, c, Mat3::Identity(), dt);
    const Mat3 s = m.update_cubic(f, 0, L, 1.61273, 1.61273, dt, true, Mat3::Identity());
    eps += dt;
    if (y[0] && first < 0) first = eps;
    if (y[0]) {
      const double sbar = std::sqrt(1.5 * trial.squaredNorm());
      CHECK(sbar - 3.0 * m.j2.G() * (ep[0] - ep_n) == test::rel(flow_stress(m.j2, ep[0]), 1e-9));
      CHECK(von_mises(s) == test::rel(flow_stress(m.j2, ep[0]), 1e-12));
    }
  }
  const double expected = m.j2.sigma_y / (c.C11 - c.C12);  // 0.0476: within the 48th step
  MESSAGE("first yield at strain " << first << " (sigma_y/(C11 - C12) = " << expected
                                   << ", sigma_y/(2 G_V) = " << m.j2.sigma_y / (2 * G) << ")");
  CHECK(first >= expected);
  CHECK(first < expected + dt + 1e-12);
}

TEST_CASE(
    "cubic: the polar rotation of F is the SVD's, to round-off, near and far from a rotation") {
  // F = R U with a random rotation R and a random symmetric positive U: small strains (a solid's),
  // 30 % strains, and a strongly sheared F. polar_rotation (Newton's iteration) against U V^T of
  // the SVD, and its orthogonality.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0, worst_orth = 0;
  for (const double strain : {1e-6, 1e-3, 0.3, 2.0}) {
    for (int k = 0; k < 200; ++k) {
      const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
      const Mat3 R = Eigen::AngleAxisd(3.0 * u(rng), axis).toRotationMatrix();
      Mat3 S;
      S << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
      const Mat3 E = 0.5 * strain * (S + S.transpose());
      const Mat3 U = (E + Mat3::Identity() * (1.0 + 2.0 * strain)).eval();  // positive definite
      const Mat3 F = R * U;
      const Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Mat3 ref = svd.matrixU() * svd.matrixV().transpose();
      const Mat3 got = material::polar_rotation(F);
      worst = std::max(worst, (got - ref).lpNorm<Eigen::Infinity>());
      worst_orth = std::max(worst_orth,
                            (got * got.transpose() - Mat3::Identity()).lpNorm<Eigen::Infinity>());
    }
  }
  MESSAGE("polar rotation: largest |R - R_svd| " << worst << ", |R R^T - I| " << worst_orth);
  CHECK(worst < 1e-13);
  CHECK(worst_orth < 1e-14);
}

TEST_CASE(
    "cubic: the LJ cubic block on 8 dt (mts_cfl = 0.36, the adaptive hybrid's) keeps a bounded "
    "energy error") {
  // The free block of the case above at the atomic spacing of the LJ crystal (2.558 Å, as the
  // nanoindentation slab's finest SPH level), identity orientation, every particle on the stride
  // that mts_cfl gives the fastest wave (c_L[111] = 137 Å/ps) at dt = 1 fs: 4 dt at 0.3, 8 dt at
  // 0.36. Kinetic + strain energy at the steps where the strides close, against the block on every
  // step. The error of the larger step is that of a second-order scheme (about 4x the 4 dt one's)
  // and bounded: over 3200 steps (8 periods of the fundamental modes) it does not grow.
  const CubicElastic c = lj_cubic_elastic(Mat3::Identity());
  auto run = [&](const std::string& tlsph, int steps, int& max_stride) {
    const double dx = 2.5576;
    char v[256];
    std::snprintf(v, sizeof v,
                  "set_velocity { fn = function(x, y, z) local k, a = math.pi / %.17g, 0.1\n"
                  "  return 0.3 * a * math.cos(k * x), a * (0.2 * math.cos(k * x) + 0.2 * "
                  "math.cos(k * z)), 0.25 * a * math.cos(k * y) end }\n",
                  6 * dx);
    char geo[400];
    std::snprintf(
        geo, sizeof geo,
        "block { lo = {0, 0, 0}, hi = {%.17g, %.17g, %.17g}, spacing = %.17g, density = 1.61273 }\n"
        "sph { spacing = %.17g, h_factor = 1.3, rho0 = 1.61273 }\n",
        6 * dx, 6 * dx, 6 * dx, dx, dx);
    const std::string text =
        "box { lo = {-20, -20, -20}, hi = {40, 40, 40}, periodic = {false, false, false} }\n" +
        std::string(geo) + "simulation { dt = 0.001, steps = 1 }\n" + std::string(v) +
        "engines { ForceReset {},\n"
        "  TLSPH(with(materials.lj_cubic, { hardening = \"none\", hourglass = 0" +
        tlsph +
        " })),\n"
        "  Integrator {} }\n";
    test::Loaded s = test::load_text("cubic_energy_stride", text);
    const auto& ps = s.scene.scene->particles;
    auto energy = [&](double& kin) { return cubic_block_energy(ps, c, Mat3::Identity(), kin); };
    double k0 = 0, kmin = 1e300;
    const double e0 = energy(k0);
    std::vector<double> err;  // |E - E0| / E0 every 16 steps
    for (int block = 0; block < steps / 16; ++block) {
      s.pipeline->run(*s.scene.scene, 16);
      double k = 0;
      err.push_back(std::abs(energy(k) - e0) / k0);
      kmin = std::min(kmin, k);
    }
    max_stride = 1;
    if (ps.has("time_stride"))
      for (int st : ps.get<int>("time_stride")) max_stride = std::max(max_stride, st);
    CHECK(kmin < 0.5 * k0);  // the energy went into strain and back
    return err;
  };
  auto largest = [](const std::vector<double>& e, std::size_t from, std::size_t to) {
    return *std::max_element(e.begin() + long(from), e.begin() + long(to));
  };
  int s1 = 0, s4 = 0, s8 = 0;
  const auto every = run("", 800, s1);
  const auto four = run(", mts = true, mts_cfl = 0.3", 800, s4);
  const auto eight = run(", mts = true, mts_cfl = 0.36, cfl = 0.36", 3200, s8);
  const double e1 = largest(every, 0, 50), e4 = largest(four, 0, 50), e8 = largest(eight, 0, 50);
  const double late = largest(eight, 150, 200);
  MESSAGE("LJ cubic block, max |E - E0|/E0 over 800 steps: "
          << e1 << " on every step, " << e4 << " on " << s4 << " dt, " << e8 << " on " << s8
          << " dt; steps "
             "2400-3200 on 8 dt: "
          << late);
  CHECK(s4 == 4);
  CHECK(s8 == 8);
  CHECK(e8 < 1e-2);
  CHECK(e8 / e4 > 2.0);  // second order in the step: about 4
  CHECK(e8 / e4 < 8.0);
  CHECK(late < 1.5 * e8);  // bounded, no drift
}
