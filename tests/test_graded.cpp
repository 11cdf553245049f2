// Graded SPH resolution and multiple time stepping (TLSPH, engine/sph/tlsph.hpp): the patch test
// across a level step (a uniform strain gives every particle the same stress), exact momentum of
// an isolated graded block with multiple time stepping over 10^4 steps, energy of an elastic
// graded block, and a longitudinal pulse through a level step (transmitted energy).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <random>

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

}  // namespace

TEST_CASE("graded SPH: sph_block builds the levels with their mass and smoothing length") {
  Loaded s = load_text("graded_build", graded_block("", 0.001));
  const auto& ps = s.scene.scene->particles;
  const auto& h = ps.get<double>("smoothing_length");
  std::size_t fine = 0, coarse = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.x()[i].y() > 16) {
      ++fine;
      CHECK(h[i] == doctest::Approx(2.6).epsilon(1e-12));
      CHECK(ps.m()[i] == doctest::Approx(1.6 * 8).epsilon(1e-12));
    } else {
      ++coarse;
      CHECK(h[i] == doctest::Approx(5.2).epsilon(1e-12));
      CHECK(ps.m()[i] == doctest::Approx(1.6 * 64).epsilon(1e-12));
    }
  }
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
    auto& scene = *s.scene.scene;
    auto& ps = scene.particles;
    const std::vector<Vec3> X = ps.get<Vec3>("reference_position");
    const Vec3 c(8, 16, 8);
    Mat3 L0;
    L0 << 0.0, 0.005, 0.0, 0.005, 0.02, 0.0, 0.0, 0.0, -0.003;  // 1/ps: 0.064 % yy in 32 fs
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
    if (mts) {
      const auto& stride = ps.get<int>("time_stride");
      CHECK(*std::max_element(stride.begin(), stride.end()) >
            *std::min_element(stride.begin(), stride.end()));
    }
    // The expected stress: Hooke on the small strain eps = sym(F - I).
    const auto& m = tl(s).material();
    const Mat3 eps = 0.5 * (L0 + L0.transpose()) * (steps * scene.dt);
    const Mat3 hooke = (m.K() - 2.0 * m.G() / 3.0) * eps.trace() * Mat3::Identity() + 2.0 * m.G() * eps;
    const double scale = hooke.norm();
    double worst = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Mat3 sigma = to_mat3(ps.get<Sym6>("stress")[i]);
      worst = std::max(worst, (sigma - hooke).norm() / scale);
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
  auto& ps = s.scene.scene->particles;
  std::mt19937 rng(11);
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
  s.pipeline->run(*s.scene.scene, 10000);
  const auto [p1, scale1] = momentum();
  const auto& stride = ps.get<int>("time_stride");
  CHECK(*std::max_element(stride.begin(), stride.end()) == 8);
  CHECK(*std::min_element(stride.begin(), stride.end()) == 4);
  REQUIRE(scale1 > 0.01 * scale0);  // still moving
  MESSAGE("momentum change / sum m|v|: " << (p1 - p0).norm() / scale0);
  CHECK((p1 - p0).norm() < 1e-12 * scale0);
}

TEST_CASE("graded SPH: an elastic graded block conserves energy with and without time stepping") {
  // A smooth velocity field (a stretching mode along y) in a free elastic graded block, no
  // viscosity and no hourglass control (its force has no potential energy to count): kinetic +
  // small-strain elastic energy at the steps where every level is in step, over 4000 steps.
  double drift[2];
  for (const bool mts : {false, true}) {
    Loaded s = load_text(mts ? "graded_energy_mts" : "graded_energy",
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
      const double e = 0.5 * ps.m()[i] * ps.v()[i].squaredNorm() * units::kMvv2e + strain_energy(ps, i);
      const double y = ps.get<Vec3>("reference_position")[i].y();
      if (y > 400) coarse += e;
      if (y > 250 && y < 400) between += e;
    }
    MESSAGE(std::string(mts ? "mts: " : "one step: ") << "transmitted " << coarse / half << ", reflected "
                                           << between / half);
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
  const auto h = test::run_scene("scenes/plate.lua", {"spacing=" + dx.str(), "dt=0.0035", "levels=2",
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
