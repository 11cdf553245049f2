// Graded SPH resolution and multiple time stepping (TLSPH, engine/sph/tlsph.hpp): the patch test
// across a level step (a uniform strain gives every particle the same stress), exact momentum of
// an isolated graded block with multiple time stepping over 10^4 steps, energy of an elastic
// graded block, and a longitudinal pulse through a level step (transmitted energy).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <set>
#include <sstream>

#include "approx.hpp"
#include "engine/core/units.hpp"
#include "engine/sph/tlsph.hpp"
#include "scene_util.hpp"

using namespace mdsph;
using test::load_text;
using test::Loaded;

namespace {

// A free graded block, 16 x 32 x 16 Å: y in [16, 32] at spacing 2 Å, y in [0, 16] at 4 Å.
std::string graded_block(const std::string& tlsph, double dt) {
  return "box { lo = {-30, -30, -30}, hi = {50, 60, 50}, periodic = {false, false, false} }\n"
         "sph_block { lo = {0, 0, 0}, hi = {16, 32, 16}, density = 1.6, h_factor = 1.3,\n"
         "            levels = { { spacing = 2, depth = 16 }, { spacing = 4 } } }\n"
         "sph { spacing = 2, h_factor = 1.3, rho0 = 1.6 }\n"
         "simulation { dt = " +
         std::to_string(dt) +
         ", steps = 1 }\n"
         "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, { hardening = \"none\"" +
         tlsph + " })), Integrator {} }\n";
}

const TLSPH& tl(const Loaded& s) {
  return test::engine<TLSPH>(*s.pipeline, "TLSPH");
}

double kinetic(const ParticleStore& ps) {
  double e = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) e += 0.5 * ps.m()[i] * ps.v()[i].squaredNorm();
  return e * units::kMvv2e;
}

// Small-strain elastic energy of particle i: V0 sigma : eps / 2, eps = sym(F) - I (eV).
double strain_energy(const ParticleStore& ps, std::size_t i) {
  const Mat3 F = ps.get<Mat3>("deformation_gradient")[i];
  const Mat3 eps = 0.5 * (F + F.transpose()) - Mat3::Identity();
  const Mat3 sigma = to_mat3(ps.get<Sym6>("stress")[i]);
  return 0.5 * ps.get<double>("reference_volume")[i] * (sigma.cwiseProduct(eps)).sum();
}

// The two levels of the test blocks (spacing 2 and 4 Å, density 1.6 amu/Å³, h = 1.3 spacing):
// checks particle i's smoothing length and mass against its level's and counts it.
void check_level(const ParticleStore& ps, std::size_t i, bool fine, std::size_t& fine_count,
                 std::size_t& coarse_count) {
  const auto& h = ps.get<double>("smoothing_length");
  CHECK(h[i] == doctest::Approx(fine ? 2.6 : 5.2).epsilon(1e-12));
  CHECK(ps.m()[i] == doctest::Approx(1.6 * (fine ? 8 : 64)).epsilon(1e-12));
  ++(fine ? fine_count : coarse_count);
}

// The patch test: every particle moves with the linear field x = c + F(t) (X - c), F = I + t L0,
// for 32 steps (the engines but the Integrator run on the prescribed motion); returns the largest
// deviation of a particle's stress from Hooke's on the small strain sym(F - I), relative.
double patch_test_worst(Loaded& s, const Vec3& c, const Mat3& L0) {
  auto& scene = *s.scene.scene;
  auto& ps = scene.particles;
  const std::vector<Vec3> X = ps.get<Vec3>("reference_position");
  const int steps = 32;
  for (int k = 1; k <= steps; ++k) {
    scene.step = k;
    const Mat3 F = Mat3::Identity() + k * scene.dt * L0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ps.x()[i] = c + F * (X[i] - c);
      ps.v()[i] = L0 * (X[i] - c);
    }
    for (auto& e : s.pipeline->engines())
      if (e->name() != "Integrator") e->step(scene);
  }
  const auto& m = tl(s).material();
  const Mat3 eps = 0.5 * (L0 + L0.transpose()) * (steps * scene.dt);
  const Mat3 hooke =
      (m.K() - 2.0 * m.G() / 3.0) * eps.trace() * Mat3::Identity() + 2.0 * m.G() * eps;
  double worst = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Mat3 sigma = to_mat3(ps.get<Sym6>("stress")[i]);
    worst = std::max(worst, (sigma - hooke).norm() / hooke.norm());
  }
  return worst;
}

// Random velocities (net momentum nonzero, seed `seed`), `steps` steps of the isolated block:
// returns the change of the total momentum relative to sum m|v| at the start, after checking
// that the block still moves.
double momentum_change(Loaded& s, unsigned seed, long steps) {
  auto& ps = s.scene.scene->particles;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.v()[i] = 0.3 * Vec3(u(rng), u(rng), u(rng));
  auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    double scale = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      p += ps.m()[i] * ps.v()[i];
      scale += ps.m()[i] * ps.v()[i].norm();
    }
    return std::make_pair(p, scale);
  };
  const auto [p0, scale0] = momentum();
  s.pipeline->run(*s.scene.scene, steps);
  const auto [p1, scale1] = momentum();
  REQUIRE(scale1 > 0.01 * scale0);  // still moving
  return (p1 - p0).norm() / scale0;
}

}  // namespace

TEST_CASE("graded SPH: sph_block builds the levels with their mass and smoothing length") {
  Loaded s = load_text("graded_build", graded_block("", 0.001));
  const auto& ps = s.scene.scene->particles;
  std::size_t fine = 0, coarse = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) check_level(ps, i, ps.x()[i].y() > 16, fine, coarse);
  CHECK(fine == 8 * 8 * 8);
  CHECK(coarse == 4 * 4 * 4);
}

TEST_CASE("graded SPH: a uniform strain gives every particle the same stress across a level step") {
  // Patch test: every particle moves with the same linear field x = c + F(t) (X - c), F = I + t L0
  // (uniaxial 0.2 % plus a shear), so the corrected deformation gradient is F on every particle,
  // the fine, the coarse and the ones whose neighbours are in both levels, surface included.
  for (const bool mts : {false, true}) {
    CAPTURE(mts);
    Loaded s = load_text(mts ? "graded_patch_mts" : "graded_patch",
                         graded_block(mts ? ", mts = true" : "", 0.001));
    Mat3 L0;
    L0 << 0.0, 0.005, 0.0, 0.005, 0.02, 0.0, 0.0, 0.0, -0.003;  // 1/ps: 0.064 % yy in 32 fs
    const double worst = patch_test_worst(s, Vec3(8, 16, 8), L0);
    if (mts) {
      const auto& stride = s.scene.scene->particles.get<int>("time_stride");
      CHECK(*std::max_element(stride.begin(), stride.end()) >
            *std::min_element(stride.begin(), stride.end()));
    }
    MESSAGE("largest relative deviation of a particle's stress from Hooke: " << worst);
    CHECK(worst < 0.01);
  }
}

TEST_CASE("graded SPH: multiple time stepping keeps the momentum of an isolated block exact") {
  // Random velocities (net momentum nonzero) with viscosity and hourglass control on, 10^4 steps
  // with the fine level on 4 dt and the coarse on 8 dt: every impulse is equal and opposite.
  Loaded s = load_text("graded_momentum",
                       graded_block(", mts = true, alpha = 1, beta = 1, hourglass = 20", 0.001));
  const double change = momentum_change(s, 11, 10000);
  const auto& stride = s.scene.scene->particles.get<int>("time_stride");
  CHECK(*std::max_element(stride.begin(), stride.end()) == 8);
  CHECK(*std::min_element(stride.begin(), stride.end()) == 4);
  MESSAGE("momentum change / sum m|v|: " << change);
  CHECK(change < 1e-12);
}

TEST_CASE("graded SPH: the mts strides halve for a fast block and double back when it stops") {
  // The block translates rigidly (no strain, no force) at a speed V = 0.75 D, D = cfl h_fine /
  // (4 dt) - c_L: the guard still passes the fine level's 4 dt (cfl h / (c_L + V) >= 4 dt), but
  // the lookahead limit cfl h / (c_L + 2 V) is below it, so at the first step that is a multiple
  // of max_stride each level halves once (fine 4 -> 2, coarse 8 -> 4; the limit is above 2 dt,
  // and twice that for the coarse); stopped, both double back to the levels of the block at
  // rest. Nothing trips the guard, checked at every step.
  Loaded s =
      load_text("graded_adapt",
                graded_block(", mts = true, max_stride = 16, cfl = 0.3, check_every = 1", 0.001));
  auto& scene = *s.scene.scene;
  auto& ps = scene.particles;
  const auto& stride = ps.get<int>("time_stride");
  const auto& level = ps.get<int>("time_level");
  const auto& h = ps.get<double>("smoothing_length");
  const std::vector<int> rest = stride;
  auto strides_of = [&](double hh) {
    std::set<int> out;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (std::abs(h[i] - hh) < 1e-9) out.insert(level[i]);
    return out;
  };
  CHECK(strides_of(2.6) == std::set<int>{4});
  CHECK(strides_of(5.2) == std::set<int>{8});
  const double V = 0.75 * (0.3 * 2.6 / (4 * scene.dt) - scene.sph.cL);
  REQUIRE(V > 10.0);  // Å/ps (41 with c_L = 140.6 Å/ps)
  for (auto& v : ps.v()) v = Vec3(0, 0, V);
  s.pipeline->run(scene, 15);  // steps 1..15: no multiple of 16 yet
  CHECK(stride == rest);
  s.pipeline->run(scene, 1);  // step 16
  CHECK(strides_of(2.6) == std::set<int>{2});
  CHECK(strides_of(5.2) == std::set<int>{4});
  for (std::size_t i = 0; i < ps.size(); ++i) CHECK(stride[i] * 2 == rest[i]);
  REQUIRE(!scene.log.empty());
  CHECK(scene.log.back().find("mts strides re-chosen") != std::string::npos);
  s.pipeline->run(scene, 32);
  for (const auto& v : ps.v()) CHECK((v - Vec3(0, 0, V)).norm() < 1e-9 * V);  // rigid: no force
  for (auto& v : ps.v()) v = Vec3::Zero();
  s.pipeline->run(scene, 16);  // step 64: back to the rest levels
  CHECK(stride == rest);
  CHECK(strides_of(2.6) == std::set<int>{4});
  CHECK(strides_of(5.2) == std::set<int>{8});
}

TEST_CASE("graded SPH: an elastic graded block conserves energy with and without time stepping") {
  // A smooth velocity field (a stretching mode along y) in a free elastic graded block, no
  // viscosity and no hourglass control (its force has no potential energy to count): kinetic +
  // small-strain elastic energy at the steps where every level is in step, over 4000 steps.
  double drift[2];
  for (const bool mts : {false, true}) {
    Loaded s =
        load_text(mts ? "graded_energy_mts" : "graded_energy",
                  graded_block(mts ? ", mts = true, hourglass = 0" : ", hourglass = 0", 0.001));
    auto& scene = *s.scene.scene;
    auto& ps = scene.particles;
    for (std::size_t i = 0; i < ps.size(); ++i)
      ps.v()[i] = Vec3(0, 0.2 * std::sin(M_PI * (ps.x()[i].y() - 16) / 32), 0);
    auto energy = [&] {
      double e = kinetic(ps);
      for (std::size_t i = 0; i < ps.size(); ++i) e += strain_energy(ps, i);
      return e;
    };
    const double e0 = energy();
    double worst = 0;
    for (int k = 0; k < 250; ++k) {  // 4000 steps, 2 periods of the mode
      s.pipeline->run(scene, 16);
      worst = std::max(worst, std::abs(energy() - e0) / e0);
    }
    drift[mts] = worst;
    MESSAGE(std::string(mts ? "mts: " : "one step: ") << "largest |E - E0| / E0 = " << worst);
  }
  CHECK(drift[0] < 1e-3);  // measured 4.2e-4
  CHECK(drift[1] < 3e-3);  // measured 1.1e-3
}

TEST_CASE("graded SPH: a longitudinal pulse passes a level step with its energy") {
  // A column periodic in x and z (16 x 16 Å), open in y: y in [0, 400] at spacing 4 Å, y in
  // [400, 720] at 8 Å. A velocity pulse v_y = v0 exp(-((y - 250)/30)^2) splits into two halves;
  // the one moving +y crosses the step at y = 400. When it is wholly in the coarse part, the
  // energy there (kinetic + elastic) over the half's initial energy is the transmission; the
  // energy left between y = 250 and the step is the reflection.
  for (const bool mts : {false, true}) {
    CAPTURE(mts);
    const std::string text =
        "box { lo = {0, -40, 0}, hi = {16, 760, 16}, periodic = {true, false, true} }\n"
        "sph_block { lo = {0, 0, 0}, hi = {16, 720, 16}, from = \"lo\", density = 1.6,\n"
        "            levels = { { spacing = 4, depth = 400 }, { spacing = 8 } } }\n"
        "sph { spacing = 4, h_factor = 1.3, rho0 = 1.6 }\n"
        "simulation { dt = 0.005, steps = 1 }\n"
        "set_velocity { fn = function(x, y, z) return 0, 0.5 * math.exp(-((y - 250) / 30)^2), 0 "
        "end }\n"
        "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, { hardening = \"none\"" +
        std::string(mts ? ", mts = true" : "") + " })), Integrator {} }\n";
    Loaded s = load_text(mts ? "graded_pulse_mts" : "graded_pulse", text);
    auto& scene = *s.scene.scene;
    auto& ps = scene.particles;
    const double cL = scene.sph.cL;
    const double half = 0.5 * kinetic(ps);
    // The front half reaches y = 400 + 3 widths at t = (150 + 90) / cL + margin; the back half,
    // reflected at y = 0, is then still below y = 250.
    const double t_end = (150.0 + 150.0) / cL;
    const long steps = long(std::ceil(t_end / scene.dt / 16.0)) * 16;
    REQUIRE((250.0 + 250.0) / cL > t_end);  // the back half has not come back past y = 250
    s.pipeline->run(scene, steps);
    double coarse = 0, between = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double e =
          0.5 * ps.m()[i] * ps.v()[i].squaredNorm() * units::kMvv2e + strain_energy(ps, i);
      const double y = ps.get<Vec3>("reference_position")[i].y();
      if (y > 400) coarse += e;
      if (y > 250 && y < 400) between += e;
    }
    MESSAGE(std::string(mts ? "mts: " : "one step: ")
            << "transmitted " << coarse / half << ", reflected " << between / half);
    CHECK(coarse / half == doctest::Approx(1.0).epsilon(0.02));
  }
}

TEST_CASE("graded SPH: the graded plate keeps the Euler-Bernoulli period with fewer particles") {
  // scenes/plate.lua (L = 200 Å, t = 20 Å, TLSPH) at 14 particles across the clamp half and 7
  // across the tip half, the coarse half on its own step: the first zero crossing of the tip
  // displacement is half a period. The uniform plate at 14 across (4032 particles) is +2.4 %
  // (docs/results.md, "Plate convergence"); the graded one measured +2.5 % with 2317.
  std::ostringstream dx;
  dx << std::setprecision(17) << 20.0 / 14.0;
  const auto h =
      test::run_scene("scenes/plate.lua", {"spacing=" + dx.str(), "dt=0.0035", "levels=2",
                                           "mts=true", "periods=0.6", "history_every=10"});
  // Particle counts of the graded plate and of the uniform one at the fine spacing.
  auto particles = [&](const std::string& levels) {
    SceneOptions o;
    o.sets = {{"spacing", dx.str()}, {"levels", levels}};
    return load_scene(test::source_path("scenes/plate.lua"), o).scene->particles.size();
  };
  const std::size_t graded = particles("2"), uniform = particles("1");
  MESSAGE("graded plate: " << graded << " particles, uniform: " << uniform);
  CHECK(graded < uniform);
  const auto crossings = test::zero_crossings(h.at("time[ps]"), h.at("tip_y[A]"));
  REQUIRE(!crossings.empty());
  const double period = 2.0 * crossings[0];
  const double euler_bernoulli = 107.1;  // ps, plate.lua's header (saitoh2010, plane strain)
  MESSAGE("graded plate: T = " << period << " ps, " << 100 * (period / euler_bernoulli - 1)
                               << " % from Euler-Bernoulli");
  CHECK(period == doctest::Approx(euler_bernoulli).epsilon(0.03));
}

// ---- Graded in all three directions: sph_shells (nested boxes of resolution around a core) ----

namespace {

// A free block 32 Å on a side: level 1 (spacing 2 Å) fills the core 12..20 grown by 4 Å (8..24 on
// every axis, whole 4 Å cells of level 2), level 2 (4 Å) the rest, so every face of the fine cube
// is a level step, edges and corners included. fill_core: level 1 fills the core as well.
std::string shell_block(const std::string& tlsph, bool fill_core = true) {
  return std::string(
             "box { lo = {-30, -30, -30}, hi = {60, 60, 60}, periodic = {false, false, false} "
             "}\n") +
         "n, info = sph_shells { lo = {0, 0, 0}, hi = {32, 32, 32}, core = { lo = {12, 12, 12}, hi "
         "= {20, 20, 20} },\n"
         "             fill_core = " +
         (fill_core ? "true" : "false") +
         ", density = 1.6, h_factor = 1.3,\n"
         "             levels = { { spacing = 2, width = 4 }, { spacing = 4 } } }\n"
         "sph { spacing = 2, h_factor = 1.3, rho0 = 1.6 }\n"
         "simulation { dt = 0.001, steps = 1 }\n"
         "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, { hardening = \"none\"" +
         tlsph + " })), Integrator {} }\n";
}

bool inside(const Vec3& x, double lo, double hi) {
  return (x.array() >= lo).all() && (x.array() < hi).all();
}

}  // namespace

TEST_CASE(
    "graded SPH in 3-D: sph_shells builds nested levels with their mass and smoothing length") {
  for (const bool fill : {true, false}) {
    CAPTURE(fill);
    Loaded s = load_text(fill ? "shells_build" : "shells_build_hole", shell_block("", fill));
    const auto& ps = s.scene.scene->particles;
    std::size_t fine = 0, coarse = 0, in_core = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Vec3 x = ps.x()[i];
      CHECK(inside(x, 0, 32));
      if (inside(x, 12, 20)) ++in_core;
      check_level(ps, i, inside(x, 8, 24), fine, coarse);
    }
    // Level 1: 8³ sites in the 16 Å cube (less the 4³ of the core when it is a hole); level 2:
    // 8³ sites of the block less the 4³ of the fine cube.
    CHECK(fine == (fill ? 512u : 512u - 64u));
    CHECK(in_core == (fill ? 64u : 0u));
    CHECK(coarse == 512u - 64u);
    // The mass is the block's, less the hole.
    double mass = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) mass += ps.m()[i];
    CHECK(mass == doctest::Approx(1.6 * (32.0 * 32 * 32 - (fill ? 0.0 : 512.0))).epsilon(1e-12));
  }
}

TEST_CASE(
    "graded SPH in 3-D: a uniform strain gives every particle the same stress across every face, "
    "edge and corner of a level step") {
  // The patch test of the one-axis case above on the nested cube: x = c + F(t) (X - c) on every
  // particle; the corrected deformation gradient is F everywhere, the fine cube's faces, edges and
  // corners and the block's surface included, with and without multiple time stepping.
  for (const bool mts : {false, true}) {
    CAPTURE(mts);
    Loaded s = load_text(mts ? "shells_patch_mts" : "shells_patch",
                         shell_block(mts ? ", mts = true" : ""));
    Mat3 L0;
    L0 << 0.004, 0.005, 0.0, 0.005, 0.02, -0.002, 0.0, -0.002, -0.003;  // 1/ps
    const double worst = patch_test_worst(s, Vec3(16, 16, 16), L0);
    MESSAGE("3-D shells: largest relative deviation of a particle's stress from Hooke: " << worst);
    CHECK(worst < 0.01);
  }
}

TEST_CASE("graded SPH in 3-D: every pair force across the shells is equal and opposite") {
  // Random velocities, viscosity and hourglass control on, 4000 steps with the fine cube on 4 dt
  // and the shell around it on 8 dt: the momentum of the isolated block stays exact.
  Loaded s = load_text("shells_momentum",
                       shell_block(", mts = true, alpha = 1, beta = 1, hourglass = 20"));
  const double change = momentum_change(s, 5, 4000);
  const auto& stride = s.scene.scene->particles.get<int>("time_stride");
  CHECK(*std::max_element(stride.begin(), stride.end()) >
        *std::min_element(stride.begin(), stride.end()));
  MESSAGE("3-D shells: momentum change / sum m|v|: " << change);
  CHECK(change < 1e-12);
}

TEST_CASE("graded SPH in 3-D: sph_shells refuses what cannot nest, naming the value") {
  const std::string head =
      "box { lo = {-30, -30, -30}, hi = {60, 60, 60}, periodic = {false, false, false} }\n";
  const auto dir = test::temp_dir("shells_bad");
  auto fails = [&](const std::string& call, const std::string& expected) {
    CAPTURE(call);
    const auto path = (dir / "shells.lua").string();
    std::ofstream(path) << head << call << "\nsph { spacing = 2, rho0 = 1.6 }\n";
    std::string msg;
    try {
      load_scene(path, SceneOptions{});
    } catch (const ConfigError& e) {
      msg = e.message();
    }
    CAPTURE(msg);
    CHECK(msg.find("shells.lua:2: sph_shells: " + expected) != std::string::npos);
  };
  fails(
      "sph_shells { lo = {0, 0, 0}, hi = {32, 32, 32}, core = { lo = {12, 12, 12}, hi = {40, 20, "
      "20} }, density = 1.6,"
      " levels = { { spacing = 2, width = 4 }, { spacing = 4 } } }",
      "the core (12 .. 40 Å along x) must lie inside the block (0 .. 32 Å)");
  fails(
      "sph_shells { lo = {0, 0, 0}, hi = {32, 32, 32}, core = { lo = {13, 12, 12}, hi = {20, 20, "
      "20} }, density = 1.6,"
      " levels = { { spacing = 2, width = 4 }, { spacing = 4 } } }",
      "the core's face at 13 Å along x is not on a whole cell (2 Å) of level 1");
  fails(
      "sph_shells { lo = {0, 0, 0}, hi = {30, 32, 32}, core = { lo = {12, 12, 12}, hi = {20, 20, "
      "20} }, density = 1.6,"
      " levels = { { spacing = 2, width = 4 }, { spacing = 4 } } }",
      "the block (30 Å along x) is not a whole number of the last level's cells (4 Å)");
  fails(
      "sph_shells { lo = {0, 0, 0}, hi = {32, 32, 32}, core = { lo = {12, 12, 12}, hi = {20, 20, "
      "20} }, density = 1.6,"
      " levels = { { spacing = 2, width = 20 }, { spacing = 4 } } }",
      "level 2 (spacing 4 Å) has no room");
  fails(
      "sph_shells { lo = {0, 0, 0}, hi = {32, 32, 32}, core = { lo = {12, 12, 12}, hi = {20, 20, "
      "20} }, density = 1.6,"
      " levels = { { spacing = 2 }, { spacing = 4 } } }",
      "levels[1].width must be a number >= 0 (Å)");
}

TEST_CASE(
    "adaptive nanoindentation: the bounded MD region and its shells are the same slab as full MD") {
  // scenes/nanoindent.lua --set adaptive=true on the 20 x 20 cell, 150 Å slab: the atoms lie in a
  // box around the indenter axis (contact radius sqrt(R d) + md_margin), the SPH levels fill the
  // rest of the slab, and the mass is full MD's to round-off (every SPH particle carries its
  // volume's mass, the shells tile the slab without gaps or overlaps).
  auto load = [](const std::vector<std::pair<std::string, std::string>>& extra) {
    SceneOptions o;
    o.sets = {{"cells_x", "20"}, {"cells_z", "20"},  {"thickness", "150"},
              {"radius", "30"},  {"duration", "12"}, {"vtk_every", "0"}};
    for (const auto& e : extra) o.sets.insert(e);
    return load_scene(test::source_path("scenes/nanoindent.lua"), o);
  };
  const LoadedScene adaptive = load({{"adaptive", "true"}});
  const LoadedScene full = load({{"full_md", "true"}});
  const auto& pa = adaptive.scene->particles;
  const auto& pf = full.scene->particles;
  double ma = 0, mf = 0;
  std::size_t atoms = 0;
  const double a = 4.05996, cx = 10 * a;
  const double hw = std::sqrt(30.0 * 4.0) + 8.0;  // contact radius at d = 4 Å + md_margin
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ma += pa.m()[i];
    if (pa.kind()[i] != int(Kind::MD)) continue;
    ++atoms;
    CHECK(std::abs(pa.x()[i].x() - cx) < hw + a);
    CHECK(std::abs(pa.x()[i].z() - cx) < hw + a);
    CHECK(pa.x()[i].y() > (74 - 8 - 0.5) * a / 2);
  }
  for (std::size_t i = 0; i < pf.size(); ++i) mf += pf.m()[i];
  MESSAGE("adaptive: " << pa.size() << " particles (" << atoms << " atoms) against " << pf.size()
                       << " atoms; mass " << ma << " against " << mf << " amu");
  CHECK(atoms == 10u * 10u * 4u * 4u);  // 10 x 10 cells, 8 layers
  CHECK(pa.size() < pf.size() / 3);
  CHECK(ma == doctest::Approx(mf).epsilon(1e-12));
  // The plan's notes name the MD region and every level.
  REQUIRE(adaptive.notes.size() >= 5);
  CHECK(adaptive.notes[1].find("MD region") == 0);
  CHECK(adaptive.notes[4].find("SPH level 3") == 0);
}
