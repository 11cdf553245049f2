// Total-Lagrangian SPH (engine/sph/tlsph.hpp) against exact answers: the deformation gradient and
// the velocity gradient of linear motions on every particle (surface included), zero stress and
// force under rigid rotation, the uniaxial-strain modulus, exact linear and angular momentum, det F
// <= 0 as a numerical failure, and the plate period at coarse resolution.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "approx.hpp"
#include "engine/core/errors.hpp"
#include "engine/sph/tlsph.hpp"
#include "scene_util.hpp"

using namespace mdsph;
using test::load_text;
using test::Loaded;

namespace {

// A free 6 x 6 x 6 block of SPH particles (spacing 2.5 Å) centred at c = (7.5, 7.5, 7.5).
const char* kBlock =
    "box { lo = {-20, -20, -20}, hi = {40, 40, 40}, periodic = {false, false, false} }\n"
    "block { lo = {0, 0, 0}, hi = {15, 15, 15}, spacing = 2.5, density = 1.6 }\n"
    "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n"
    "simulation { dt = 0.001, steps = 1 }\n";

const TLSPH& tl(const Loaded& s) {
  return test::engine<TLSPH>(*s.pipeline, "TLSPH");
}

// Move every particle to c + F (X - c) with velocity L (x - c), then evaluate the engines once.
void impose(Loaded& s, const Mat3& F, const Mat3& L) {
  auto& ps = s.scene.scene->particles;
  const Vec3 c(7.5, 7.5, 7.5);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.x()[i] = c + F * (ps.x()[i] - c);
    ps.v()[i] = L * (ps.x()[i] - c);
  }
  for (auto& e : s.pipeline->engines()) e->step(*s.scene.scene);
}

Mat3 rotation(double angle, Vec3 axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

}  // namespace

TEST_CASE("TLSPH: linear motions give the exact F and L on every particle, surface included") {
  Loaded s = load_text("tl_affine", std::string(kBlock) +
                                        "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, "
                                        "{ hardening = \"none\", midpoint = false })) }\n");
  Mat3 F;
  F << 1.01, 0.02, -0.005, 0.003, 0.98, 0.01, -0.01, 0.004, 1.03;
  Mat3 L;
  L << 0.1, -0.3, 0.05, 0.2, -0.05, 0.0, 0.01, 0.07, 0.02;
  impose(s, F, L);
  const auto& ps = s.scene.scene->particles;
  const auto& Fs = ps.get<Mat3>("deformation_gradient");
  const auto& Ls = ps.get<Mat3>("velocity_gradient");
  REQUIRE(Fs.size() == 216);
  double eF = 0, eL = 0;
  for (std::size_t i = 0; i < Fs.size(); ++i) {
    eF = std::max(eF, (Fs[i] - F).norm());
    eL = std::max(eL, (Ls[i] - L).norm());
  }
  CHECK(eF < 1e-12);
  CHECK(eL < 1e-12);
  // density = rho0 / det F
  const auto& rho = s.scene.scene->particles.get<double>("density");
  CHECK(rho[0] == test::rel(1.6 / F.determinant(), 1e-12));
}

TEST_CASE("TLSPH: the per-particle state is in the field store") {
  // A uniform stretch held for a few steps (no integrator): the store's deformation_gradient is
  // the imposed F on every particle, and the reference configuration is the initial one.
  Loaded s = load_text("tl_store", std::string(kBlock) +
                                       "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, "
                                       "{ hardening = \"none\" })) }\n");
  auto& ps = s.scene.scene->particles;
  const std::vector<Vec3> x0 = ps.x();
  const Mat3 F = Eigen::Vector3d(1.004, 0.997, 1.002).asDiagonal();
  impose(s, F, Mat3::Zero());
  for (int k = 0; k < 3; ++k)
    for (auto& e : s.pipeline->engines()) e->step(*s.scene.scene);
  const auto& Fs = ps.get<Mat3>("deformation_gradient");
  REQUIRE(Fs.size() == ps.size());
  CHECK(&tl(s).deformation_gradient() == &Fs);  // the accessor returns the field
  CHECK(&tl(s).velocity_gradient() == &ps.get<Mat3>("velocity_gradient"));
  double eF = 0, eX = 0, eV = 0, eL = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    eF = std::max(eF, (Fs[i] - F).norm());
    eX = std::max(eX, (ps.get<Vec3>("reference_position")[i] - x0[i]).norm());
    eV = std::max(eV, std::abs(ps.get<double>("reference_volume")[i] - ps.m()[i] / 1.6));
    eL = std::max(eL, ps.get<Mat3>("velocity_gradient")[i].norm());
  }
  CHECK(eF < 1e-12);
  CHECK(eX == 0.0);
  CHECK(eV < 1e-12);
  CHECK(eL < 1e-12);
  // Rebuilding the reference pairs from the fields gives the same pairs.
  const std::size_t pairs = tl(s).reference_pairs();
  REQUIRE(pairs > 0);
  auto& engine = const_cast<TLSPH&>(tl(s));
  engine.rebuild_reference_pairs(*s.scene.scene);
  CHECK(tl(s).reference_pairs() == pairs);
  for (auto& e : s.pipeline->engines()) e->step(*s.scene.scene);
  eF = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) eF = std::max(eF, (Fs[i] - F).norm());
  CHECK(eF < 1e-12);
}

TEST_CASE("TLSPH: a rigid rotation leaves stress and forces zero") {
  Loaded s = load_text("tl_rigid", std::string(kBlock) +
                                       "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, "
                                       "{ midpoint = false })) }\n");
  const Mat3 R = rotation(0.7, Vec3(1, 2, -0.5));
  Mat3 W;  // spin about the same axis
  W << 0, -0.3, 0.1, 0.3, 0, -0.2, -0.1, 0.2, 0;
  impose(s, R, W);
  const auto& ps = s.scene.scene->particles;
  double f = 0, sig = 0, d = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    f = std::max(f, ps.f()[i].norm());
    sig = std::max(sig, ps.get<Sym6>("stress")[i].norm());
  }
  for (const auto& l : tl(s).velocity_gradient())
    d = std::max(d, (0.5 * (l + l.transpose())).norm());
  CHECK(d < 1e-12);    // no strain rate
  CHECK(sig < 1e-12);  // eV/Å³: p = K (1/J - 1) = 0, S unchanged
  CHECK(f < 1e-10);    // eV/Å (hourglass forces vanish too: the motion is linear)
}

// One rigid rotation increment of a step, evaluated with TLSPH{midpoint = ...}: the largest
// symmetric part of L over the particles (1/ps).
double rigid_step_strain_rate(bool midpoint) {
  // Velocity Verlet moves particles along chords: x(n+1) - x(n) = dt v(n+1/2). For a rigid
  // rotation increment Q = R2 R1^-1 the chord velocity gives dF/dt = (R2 - R1)/dt; with F at
  // mid-step L = (Q - I)(Q + I)^-1 2/dt is exactly antisymmetric (Cayley); with F at the end of
  // the step its symmetric part is about -omega^2 dt/2.
  Loaded s = load_text("tl_rigid_step", std::string(kBlock) +
                                            "engines { ForceReset {}, TLSPH(with(materials."
                                            "saitoh2010, { midpoint = " +
                                            (midpoint ? "true" : "false") + " })) }\n");
  const double dt = s.scene.scene->dt, omega = 0.2;
  const Vec3 axis(1, 2, -0.5);
  const Mat3 R1 = rotation(0.7, axis), R2 = rotation(0.7 + omega * dt, axis);
  impose(s, R2, Mat3((R2 - R1) * R2.inverse() / dt));
  double d = 0;
  for (const auto& l : tl(s).velocity_gradient())
    d = std::max(d, (0.5 * (l + l.transpose())).norm());
  return d;
}

TEST_CASE("TLSPH: a rigid rotation increment of one step gives no strain rate (midpoint F)") {
  const double mid = rigid_step_strain_rate(true), end = rigid_step_strain_rate(false);
  MESSAGE("max |D| after a rigid rotation step: " << mid << " /ps (midpoint), " << end
                                                  << " /ps (F at the end of the step)");
  CHECK(mid < 1e-12);
  CHECK(end > 1e-6);  // omega^2 dt / 2 = 2e-5 /ps at dt = 1e-3 ps
}

TEST_CASE("TLSPH: uniaxial strain reproduces K + 4G/3 on every particle") {
  // Periodic in x and z, open in y; v_y = rate (y - yc) prescribed. Unlike the updated-Lagrangian
  // test, particles near the open ends are exact too (the correction holds on the reference).
  const std::string text =
      "box { lo = {0, -20, 0}, hi = {10, 60, 10}, periodic = {true, false, true} }\n"
      "block { lo = {0, 0, 0}, hi = {10, 40, 10}, spacing = 2.5, density = 1.6, group = "
      "\"all_sph\" }\n"
      "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n"
      "simulation { dt = 0.001, steps = 100 }\n"
      "set_velocity { fn = function(x, y, z) return 0, 0.01 * (y - 20), 0 end }\n"
      "engines { ForceReset {},\n"
      "  TLSPH(with(materials.saitoh2010, { hardening = \"none\" })),\n"
      "  Integrator { moving = {\"all_sph\"} } }\n";
  Loaded s = load_text("tl_uniaxial", text);
  s.pipeline->run(*s.scene.scene, 100);  // rate 0.01/ps for 0.1 ps: strain 1e-3
  const auto& ps = s.scene.scene->particles;
  const auto& m = tl(s).material();
  const double expected = (m.K() + 4.0 * m.G() / 3.0) * 1e-3;
  for (std::size_t i = 0; i < ps.size(); ++i)
    REQUIRE(ps.get<Sym6>("stress")[i][1] == test::rel(expected, 0.005));
}

TEST_CASE("TLSPH: forces keep linear and angular momentum exact") {
  // Random displacement and velocity of a free block, a few steps with viscosity and hourglass
  // control on: sum f = 0 and sum x x f = 0 to round-off (the stress part conserves angular
  // momentum because P F^T = J sigma is symmetric and the correction makes the sums exact).
  Loaded s = load_text("tl_momentum",
                       std::string(kBlock) +
                           "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, { alpha = 1, "
                           "beta = 1, hourglass = 20 })), Integrator {} }\n");
  auto& ps = s.scene.scene->particles;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.x()[i] += 0.05 * Vec3(u(rng), u(rng), u(rng));
    ps.v()[i] = 0.5 * Vec3(u(rng), u(rng), u(rng));
  }
  s.pipeline->run(*s.scene.scene, 5);
  Vec3 total = Vec3::Zero(), torque = Vec3::Zero();
  double scale = 0, tscale = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    total += ps.f()[i];
    torque += ps.x()[i].cross(ps.f()[i]);
    scale += ps.f()[i].norm();
    tscale += ps.x()[i].norm() * ps.f()[i].norm();
  }
  REQUIRE(scale > 0);
  CHECK(total.norm() < 1e-12 * scale);
  CHECK(torque.norm() < 1e-12 * tscale);
}

TEST_CASE("TLSPH: an inverted neighbourhood stops with a numerical error naming the engine") {
  Loaded s =
      load_text("tl_inverted",
                std::string(kBlock) + "engines { ForceReset {}, TLSPH(materials.saitoh2010) }\n");
  Mat3 F = Mat3::Identity();
  F(2, 2) = -1.0;  // a mirror: det F = -1
  CHECK_THROWS_WITH_AS(impose(s, F, Mat3::Zero()), doctest::Contains("engine TLSPH: det F"),
                       NumericalError);
}

TEST_CASE(
    "TLSPH scene: cantilever plate period within 10% of Euler-Bernoulli at coarse resolution") {
  // 5 particles across t = 20 Å. The total-Lagrangian plate converges with resolution
  // (+8.7/+5.6/+3.5/+2.4 % at 5/7/10/14 across, docs/results.md); this guards the coarse number.
  auto h = test::run_scene("scenes/plate.lua", {"periods=1.1", "formulation=total"});
  const auto c = test::zero_crossings(h.at("time[ps]"), h.at("tip_y[A]"));
  REQUIRE(c.size() >= 2);
  MESSAGE("TLSPH plate period " << c[1] << " ps (Euler-Bernoulli 107.1 ps)");
  CHECK(c[1] == test::rel(107.1, 0.10));
  CHECK(c[1] > 107.1);  // converges from above (the coarse plate is too soft)
}
