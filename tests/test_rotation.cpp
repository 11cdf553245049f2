// Rotating SPH bodies (docs/physics.md §6): TorqueScaling (T1 scale, T2 gauss), the corrected
// (angular-momentum-conserving) pair force, the RigidDriver, and the rotating-cylinder scene.
#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include <Eigen/Geometry>

#include "approx.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/drive/rigid_driver.hpp"
#include "engine/sph/torque_scaling.hpp"
#include "scene_util.hpp"

using namespace mdsph;
using test::Loaded;

namespace {

// The rotating-cylinder scene with `sets`, set up and its step-0 pass done (no output files).
Loaded cylinder(const std::vector<std::pair<std::string, std::string>>& sets) {
  SceneOptions o;
  for (const auto& [k, v] : sets) o.sets[k] = v;
  Loaded out{load_scene(test::source_path("scenes/rotating_cylinder.lua"), o), nullptr};
  out.pipeline = std::make_unique<Pipeline>(std::move(out.scene.engines));
  Scene& s = *out.scene.scene;
  s.dry_run = true;
  s.output_dir = test::temp_dir("rotating_cylinder");
  out.pipeline->setup(s);
  out.pipeline->initialize(s);
  return out;
}

// Angular momentum about the z axis (amu Å²/ps), linear momentum and its scale sum m|v|.
double lz(const ParticleStore& ps) {
  double l = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    l += ps.m()[i] * (ps.x()[i][0] * ps.v()[i][1] - ps.x()[i][1] * ps.v()[i][0]);
  return l;
}
Vec3 momentum(const ParticleStore& ps, double* scale) {
  Vec3 p = Vec3::Zero();
  *scale = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    p += ps.m()[i] * ps.v()[i];
    *scale += ps.m()[i] * ps.v()[i].norm();
  }
  return p;
}

// A coarse free cylinder: R = 16 Å, spacing 4 Å (about 100 particles), omega R = 0.05 c_s
// (omega = 0.204 rad/ps, period 30.8 ps), elastic, dt = 0.01 ps.
std::vector<std::pair<std::string, std::string>> coarse_free(const std::string& torque,
                                                             const std::string& formulation,
                                                             const std::string& correction) {
  return {{"mode", "free"},
          {"radius", "16"},
          {"spacing", "4"},
          {"dt", "0.01"},
          {"rim_ratio", "0.05"},
          {"elastic", "true"},
          {"revolutions", "2"},
          {"torque", torque},
          {"formulation", formulation},
          {"correction", correction},
          {"vtk_every", "100000"}};
}

}  // namespace

TEST_CASE("TorqueScaling removes the internal torque of one SPH force evaluation") {
  // The free cylinder after a few steps carries stress, so its SPH pair forces have
  // non-central parts. One more force evaluation with each variant: the body's internal torque
  // about z before the fix is large, after it zero to round-off; the forces still sum to zero.
  for (const std::string fix : {"scale", "gauss"}) {
    INFO("torque_fix " << fix);
    Loaded s = cylinder({{"mode", "free"},
                         {"radius", "16"},
                         {"spacing", "4"},
                         {"dt", "0.01"},
                         {"rim_ratio", "0.05"},
                         {"torque", fix},
                         {"formulation", "updated"},
                         {"correction", "none"},
                         {"vtk_every", "100000"}});
    s.pipeline->run(*s.scene.scene, 50);
    const auto& ts = test::engine<TorqueScaling>(*s.pipeline, "TorqueScaling");
    Vec3 sum = Vec3::Zero();
    double scale = 0;
    for (const auto& f : s.scene.scene->particles.f()) sum += f, scale += f.norm();
    MESSAGE(fix << ": internal torque " << ts.torque_before() << " eV before, "
                << ts.torque_after(*s.scene.scene) << " eV after");
    CHECK(ts.torque_before() > 1e-3);
    CHECK(ts.torque_after(*s.scene.scene) < 1e-12 * ts.torque_before() + 1e-13);
    CHECK(sum.norm() < 1e-12 * scale);
  }
}

TEST_CASE("Free spinning cylinder: angular momentum over two revolutions") {
  // docs/physics.md §11.5, coarse: |Lz(t) - Lz(0)| / |Lz(0)| < 1e-8 over 2 revolutions for T1, T2,
  // the corrected formulation and TLSPH, all of which conserve angular momentum by construction
  // (§6.2, §6.3), so only round-off and the integrator are left (measured: ~1e-15); linear
  // momentum exact with TorqueScaling on. T1 and T2 run with the kernel-corrected velocity
  // gradient (correction = gradient): with the plain gradient rigid rotation has a
  // spurious strain rate at the free surface, the stress grows without bound and the run stops
  // (docs/results.md). The drift of the schemes without a fix (standard, and plain without the
  // gradient correction) is a discretisation error with no reference value to assert:
  // tests/validation/free_cylinder_drift.sh prints it. That the standard scheme does produce an
  // internal torque is asserted in the TorqueScaling test above.
  struct Case {
    std::string torque, formulation, correction;
  };
  for (const Case& c : {Case{"scale", "updated", "gradient"}, Case{"gauss", "updated", "gradient"},
                        Case{"none", "updated", "full"}, Case{"none", "total", "full"}}) {
    INFO("torque " << c.torque << ", formulation " << c.formulation << ", " << c.correction);
    Loaded s = cylinder(coarse_free(c.torque, c.formulation, c.correction));
    Scene& sc = *s.scene.scene;
    const double l0 = lz(sc.particles);
    double p_scale = 0;
    const Vec3 p0 = momentum(sc.particles, &p_scale);
    double worst = 0, worst_p = 0;
    const long steps = s.scene.steps;
    REQUIRE(steps > 6000);  // two revolutions of 30.8 ps
    for (long done = 0; done < steps; done += 500) {
      s.pipeline->run(sc, std::min(500L, steps - done));
      double ps = 0;
      worst = std::max(worst, std::abs(lz(sc.particles) - l0) / std::abs(l0));
      worst_p = std::max(worst_p, (momentum(sc.particles, &ps) - p0).norm() / p_scale);
    }
    MESSAGE(c.torque << "/" << c.formulation << "/" << c.correction << ": max |Lz - Lz0|/|Lz0| = "
                     << worst << ", max |P - P0| / sum m|v| = " << worst_p);
    CHECK(worst < 1e-8);
    if (c.torque != "none") CHECK(worst_p < 1e-12);
  }
}

TEST_CASE("RigidDriver: the group turns rigidly, and an unfixed group is an error") {
  Loaded s = cylinder({{"radius", "24"},
                       {"core_radius", "8"},
                       {"spacing", "4"},
                       {"dt", "0.01"},
                       {"rim_ratio", "0.05"},
                       {"correction", "gradient"},
                       {"vtk_every", "100000"}});
  Scene& sc = *s.scene.scene;
  const std::uint32_t core = sc.find_group("core");
  std::map<std::int64_t, Vec3> x0;  // by id: CellBinner sorts the particles during the run
  for (std::size_t i = 0; i < sc.particles.size(); ++i)
    if (sc.particles.group()[i] & core) x0[sc.particles.id()[i]] = sc.particles.x()[i];
  REQUIRE(x0.size() > 10);
  s.pipeline->run(sc, 300);
  // After 3 ps each core particle is at R(omega t) x0 (z periodic: compare in the x-y plane).
  const auto& driver = test::engine<RigidDriver>(*s.pipeline, "RigidDriver");
  const double omega = driver.params().get_real("omega");
  CHECK(omega == test::rel(0.05 * 65.3 / 24, 0.01));  // 0.05 c_s / R
  const double angle = omega * sc.time;
  double worst = 0;
  std::size_t found = 0;
  for (std::size_t i = 0; i < sc.particles.size(); ++i) {
    const auto it = x0.find(sc.particles.id()[i]);
    if (it == x0.end()) continue;
    ++found;
    const Vec3& x = sc.particles.x()[i];
    const Vec3& a = it->second;
    const double ex = std::cos(angle) * a[0] - std::sin(angle) * a[1];
    const double ey = std::sin(angle) * a[0] + std::cos(angle) * a[1];
    worst = std::max(worst, std::hypot(x[0] - ex, x[1] - ey));
  }
  CHECK(found == x0.size());
  CHECK(worst < 1e-9);
  CHECK(std::isfinite(driver.torque()[2]));

  // Rotation with translation: x = c0 + v t + R(omega t) (x0 - c0), v = v_c + omega x r.
  {
    const std::string moving =
        "box { lo = {-20, -20, -20}, hi = {20, 20, 20}, periodic = {false, false, false} }\n"
        "block { lo = {-4, -4, -4}, hi = {4, 4, 4}, spacing = 2, density = 1.6, group = \"c\" }\n"
        "sph { spacing = 2, h_factor = 1.3, rho0 = 1.6 }\n"
        "simulation { dt = 0.01, steps = 100 }\n"
        "engines { ForceReset {}, Integrator { fixed = {\"c\"} }, RigidDriver { group = \"c\", "
        "axis = \"x\", omega = 0.3, x = 1, y = 0, z = 0, vx = 0.5, vy = -0.2 } }\n";
    test::Loaded m = test::load_text("rigid_moving", moving);
    auto& ps = m.scene.scene->particles;
    const std::vector<Vec3> start = ps.x();
    m.pipeline->run(*m.scene.scene, 100);  // t = 1 ps
    const Vec3 c0(1, 0, 0), vc(0.5, -0.2, 0), w(0.3, 0, 0);
    const Mat3 R = Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix();
    double ex = 0, ev = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Vec3 r = R * (start[i] - c0);
      ex = std::max(ex, (ps.x()[i] - (c0 + vc + r)).norm());
      ev = std::max(ev, (ps.v()[i] - (vc + w.cross(r))).norm());
    }
    CHECK(ex < 1e-12);
    CHECK(ev < 1e-12);
  }

  // Without the group in the Integrator's fixed list the Integrator moves it too: a ConfigError
  // (exit 2) when the pipeline is set up, so `mdsph plan` finds it, naming the RigidDriver's line.
  const std::string text =
      "box { lo = {-10, -10, -10}, hi = {10, 10, 10}, periodic = {false, false, false} }\n"
      "block { lo = {-4, -4, -4}, hi = {4, 4, 4}, spacing = 2, density = 1.6, group = \"c\" }\n"
      "sph { spacing = 2, h_factor = 1.3, rho0 = 1.6 }\n"
      "simulation { dt = 0.001, steps = 2 }\n"
      "engines { ForceReset {}, Integrator {}, RigidDriver { group = \"c\", omega = 0.1, x = 0, "
      "y = 0, z = 0 } }\n";
  std::string message;
  try {
    test::load_text("rigid_unfixed", text);
  } catch (const ConfigError& e) {
    message = e.message();
  }
  INFO(message);
  CHECK(message.find("rigid_unfixed.lua:5: RigidDriver places group 'c', which Integrator") !=
        std::string::npos);
  CHECK(message.find("list it in Integrator{ fixed = { \"c\" } }") != std::string::npos);
}

TEST_CASE("Driven cylinder keeps turning with the driver for three revolutions (fix on)") {
  // Coarse driven case: R = 24 Å, core 8 Å, spacing 4 Å, omega R = 0.05 c_s, elastic-plastic
  // saitoh2010, T1 on. After 3 revolutions the ring still turns with the core: its angular
  // velocity L_ring / I_ring is within 5 % of omega, and no particle has left the cylinder
  // (r < R + 2 spacing): the body has not torn from the driver.
  Loaded s = cylinder({{"radius", "24"},
                       {"core_radius", "8"},
                       {"spacing", "4"},
                       {"dt", "0.01"},
                       {"rim_ratio", "0.05"},
                       {"revolutions", "3"},
                       {"correction", "gradient"},
                       {"torque", "scale"},
                       {"vtk_every", "100000"}});
  Scene& sc = *s.scene.scene;
  s.pipeline->run(sc, s.scene.steps);
  const auto& ps = sc.particles;
  const std::uint32_t ring = sc.find_group("ring");
  double l = 0, inertia = 0, rmax = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3& x = ps.x()[i];
    rmax = std::max(rmax, std::hypot(x[0], x[1]));
    if (!(ps.group()[i] & ring)) continue;
    l += ps.m()[i] * (x[0] * ps.v()[i][1] - x[1] * ps.v()[i][0]);
    inertia += ps.m()[i] * (x[0] * x[0] + x[1] * x[1]);
  }
  const double omega =
      test::engine<RigidDriver>(*s.pipeline, "RigidDriver").params().get_real("omega");
  MESSAGE("ring angular velocity " << l / inertia << " rad/ps, driver " << omega << ", max radius "
                                   << rmax << " Å");
  CHECK(l / inertia == test::rel(omega, 0.05));
  CHECK(rmax < 24 + 8);
}
