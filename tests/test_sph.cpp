// SPH engines against analytic answers (docs/physics.md §2-§4, §11): zero strain rate under rigid
// motion, the uniaxial-strain modulus, artificial viscosity and stress, momentum conservation,
// the time-step guard, and scene-level wave speed, plate period and tension.
#include <doctest/doctest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "approx.hpp"
#include "engine/app/cli.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/units.hpp"
#include "engine/material/presets.hpp"
#include "engine/sph/sph_pair.hpp"
#include "engine/sph/sph_stress.hpp"
#include "lua/scene_script.hpp"
#include "scene_util.hpp"
#include "test_util.hpp"

using namespace mdsph;
using test::load_text;
using test::Loaded;
using test::run_scene;
using test::zero_crossings;

namespace {

const SPHStress& stress_engine(const Pipeline& p) {
  return test::engine<SPHStress>(p, "SPHStress");
}

const char* kBlock =
    "box { lo = {-20, -20, -20}, hi = {40, 40, 40}, periodic = {false, false, false} }\n"
    "block { lo = {0, 0, 0}, hi = {15, 15, 15}, spacing = 2.5, density = 1.6 }\n"
    "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n"
    "simulation { dt = 0.001, steps = 1 }\n";

}  // namespace

TEST_CASE("SPH: rigid translation and rotation give zero strain rate with the correction on") {
  const std::string engines =
      "engines { ForceReset {}, CellBinner {}, SPHDensity {},\n"
      "  SPHStress(with(materials.saitoh2010, { correction = true })) }\n";
  const std::string motions[] = {
      "set_velocity { v = {0.3, -0.2, 0.1} }\n",
      "set_velocity { fn = function(x, y, z) return -0.4 * (y - 7) + 0.1 * (z - 7), "
      "0.4 * (x - 7) - 0.2 * (z - 7), 0.2 * (y - 7) - 0.1 * (x - 7) end }\n"};
  for (const auto& motion : motions) {
    Loaded s = load_text("rigid", std::string(kBlock) + motion + engines);
    const auto& L = stress_engine(*s.pipeline).velocity_gradient();
    REQUIRE(L.size() == 216);
    double worst = 0;
    for (const auto& l : L) worst = std::max(worst, (0.5 * (l + l.transpose())).norm());
    CHECK(worst < 1e-10);
    // One step of the rigid motion: the deviatoric stress stays zero (dS/dt = 0).
    s.pipeline->run(*s.scene.scene, 1);
    double s_max = 0;
    for (const auto& x : s.scene.scene->particles.get<Sym6>("deviatoric_stress"))
      s_max = std::max(s_max, x.norm());
    CHECK(s_max < 1e-12);
  }
}

TEST_CASE("SPH: uniaxial strain reproduces K + 4G/3") {
  // Periodic in x and z, open in y; every particle moves with v_y = rate (y - yc) (prescribed),
  // so the strain is homogeneous. Compare interior particles at strain 1e-3.
  const std::string text =
      "box { lo = {0, -20, 0}, hi = {10, 60, 10}, periodic = {true, false, true} }\n"
      "block { lo = {0, 0, 0}, hi = {10, 40, 10}, spacing = 2.5, density = 1.6, group = "
      "\"all_sph\" }\n"
      "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n"
      "simulation { dt = 0.001, steps = 100 }\n"
      "set_velocity { fn = function(x, y, z) return 0, 0.01 * (y - 20), 0 end }\n"
      "engines { ForceReset {}, CellBinner {}, SPHDensity {},\n"
      "  SPHStress(with(materials.saitoh2010, { hardening = \"none\", correction = true })),\n"
      "  Integrator { moving = {\"all_sph\"} } }\n";
  Loaded s = load_text("uniaxial", text);
  s.pipeline->run(*s.scene.scene, 100);  // rate 0.01/ps for 0.1 ps: strain 1e-3
  const auto& ps = s.scene.scene->particles;
  const auto& m = stress_engine(*s.pipeline).material();
  // Strain 1e-3 (the stretch of the prescribed field is exp(rate t) - 1 = 1.0005e-3).
  const double expected = (m.K() + 4.0 * m.G() / 3.0) * 1e-3;
  int checked = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double y = ps.x()[i][1];
    if (y < 10 || y > 30) continue;  // interior: at least 2h from the open ends
    const double syy = ps.get<Sym6>("stress")[i][1];
    // Measured -0.56 %: the deviatoric part is within 0.05 % (corrected velocity gradient), the
    // pressure 0.76 % low (the continuity density uses the uncorrected SPH divergence, whose
    // lattice moment at h = 1.3 dx is a little below one).
    CHECK(syy == test::rel(expected, 0.01));
    ++checked;
  }
  CHECK(checked > 10);
}

TEST_CASE("SPH: artificial viscosity acts only on approaching pairs and removes energy") {
  const Vec3 x(1.0, 0.5, 0.0);
  const double r2 = x.squaredNorm();
  // approaching: v_ij . x_ij < 0
  const double pi_in = sph::monaghan_viscosity(Vec3(-0.3, 0, 0), x, r2, 3.0, 100.0, 1.6, 1.0, 1.0);
  CHECK(pi_in > 0);
  CHECK(sph::monaghan_viscosity(Vec3(0.3, 0, 0), x, r2, 3.0, 100.0, 1.6, 1.0, 1.0) == 0.0);
  CHECK(sph::monaghan_viscosity(Vec3(0, 0.0, 0.7), x, r2, 3.0, 100.0, 1.6, 1.0, 1.0) == 0.0);
  // With zero stress the viscous force on i opposes the approach: power F_ij . v_ij < 0.
  const sph::Kernel k{sph::KernelType::CubicSpline, 3.0};
  const Vec3 g = k.grad(x, std::sqrt(r2));
  const Vec3 f =
      sph::momentum_pair_force(27, 27, Mat3::Zero(), Mat3::Zero(), Mat3::Zero(), pi_in, g);
  CHECK(f.dot(Vec3(-0.3, 0, 0)) < 0);
}

TEST_CASE("SPH: artificial stress acts on tensile principal stresses only") {
  Mat3 s = Mat3::Zero();
  s(0, 0) = 0.02;   // tension
  s(1, 1) = -0.05;  // compression
  const Mat3 r = sph::artificial_stress(s, 1.6, 0.3);
  CHECK(r(0, 0) == test::rel(-0.3 * 0.02 / (1.6 * 1.6), 1e-5));
  CHECK(std::abs(r(1, 1)) < 1e-15);
  CHECK(std::abs(r(0, 1)) < 1e-15);
  CHECK(sph::artificial_stress(-s.cwiseAbs(), 1.6, 0.3).norm() < 1e-15);
}

TEST_CASE("SPH: pair forces conserve linear momentum exactly") {
  std::string text = std::string(kBlock) +
                     "set_velocity { fn = function(x, y, z) return 0.1 * math.sin(x), "
                     "0.05 * math.cos(y * z), 0.02 * x * y end }\n"
                     "engines { ForceReset {}, CellBinner {}, SPHDensity {},\n"
                     "  SPHStress(materials.saitoh2010), SPHForce {}, Integrator {} }\n";
  Loaded s = load_text("momentum", text);
  s.pipeline->run(*s.scene.scene, 20);
  Vec3 total = Vec3::Zero(), p = Vec3::Zero();
  double scale = 0;
  const auto& ps = s.scene.scene->particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    total += ps.f()[i];
    scale += ps.f()[i].norm();
    p += ps.m()[i] * ps.v()[i];
  }
  CHECK(scale > 0);
  CHECK(total.norm() < 1e-12 * scale);
}

TEST_CASE(
    "SPHForce hourglass: no force for linear velocity fields, analytic damping of a zig-zag") {
  // A free 10^3 block (spacing 2.5 Å), corrected velocity gradient (exact for linear fields, the
  // surface included), no viscosity. The hourglass force is the difference of two runs that
  // differ only in `hourglass` (it does not change the stresses).
  const double gamma = 20.0;  // 1/ps
  auto forces = [&](double hourglass, const std::string& velocity) {
    Loaded s = load_text(
        "hourglass",
        "box { lo = {-20, -20, -20}, hi = {50, 50, 50}, periodic = {false, false, false} }\n"
        "block { lo = {0, 0, 0}, hi = {25, 25, 25}, spacing = 2.5, density = 1.6 }\n"
        "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n"
        "simulation { dt = 0.001, steps = 1 }\n"
        "set_velocity { fn = " +
            velocity +
            " }\n"
            "engines { ForceReset {}, CellBinner {}, SPHDensity {},\n"
            "  SPHStress(with(materials.saitoh2010, { correction = true })),\n"
            "  SPHForce { alpha = 0, beta = 0, hourglass = " +
            std::to_string(hourglass) + " } }\n");
    s.pipeline->run(*s.scene.scene, 0);  // the step-0 pass: forces of the initial state
    return s;
  };
  SUBCASE("a linear field with rotation and translation: no hourglass force") {
    const std::string lin =
        "function(x, y, z) return 0.01 * x - 0.02 * y + 0.005 * z + 0.1, "
        "0.02 * x + 0.003 * y - 0.01 * z, -0.004 * x + 0.01 * y + 0.002 * z - 0.05 end";
    Loaded a = forces(0.0, lin), b = forces(gamma, lin);
    const auto &fa = a.scene.scene->particles.f(), &fb = b.scene.scene->particles.f();
    const auto& ps = b.scene.scene->particles;
    double diff = 0, vmax = 0;
    for (std::size_t i = 0; i < fa.size(); ++i)
      diff = std::max(diff, (fb[i] - fa[i]).norm()), vmax = std::max(vmax, ps.v()[i].norm());
    // Scale: the force the same gamma puts on a particle with vmax in a zig-zag mode (~7 w).
    const double scale = gamma / units::kFtm2v * ps.m()[0] * 7.0 * vmax;
    MESSAGE("linear field: max |F_hg| = " << diff << " eV/Å (zig-zag scale " << scale << ")");
    CHECK(scale > 0);
    CHECK(diff < 1e-12 * scale);
  }
  SUBCASE("a zig-zag shear mode (v_x alternating with the y layers)") {
    // A zero-energy mode of the SPH gradient: inside the block L = 0, so no stress resists it.
    // There the hourglass force is -gamma/FTM2V m v_i sum_(odd layer offsets) w_ij (to the
    // 1e-4 of SPHForce's tabulated kernel).
    const std::string zig =
        "function(x, y, z) local k = math.floor(y / 2.5 + 0.5)\n"
        "  return 0.01 * (k % 2 == 0 and 1 or -1), 0, 0 end";
    Loaded a = forces(0.0, zig), b = forces(gamma, zig);
    const auto& ps = b.scene.scene->particles;
    const auto& fa = a.scene.scene->particles.f();
    const sph::Kernel k{sph::KernelType::CubicSpline, 1.3 * 2.5};
    double odd = 0;  // lattice sum of W(r)/W(dp) over neighbours an odd number of layers away
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j)
        for (int l = -3; l <= 3; ++l) {
          const double r = 2.5 * std::sqrt(double(i * i + j * j + l * l));
          if (j % 2 != 0 && r < k.support()) odd += k.w(r) / k.w(2.5);
        }
    const double h = 1.3 * 2.5;
    int interior = 0;
    double worst = 0;
    Vec3 total = Vec3::Zero();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Vec3 fhg = ps.f()[i] - fa[i];
      total += fhg;
      const Vec3& x = ps.x()[i];
      if ((x.array() < 2 * h).any() || (x.array() > 25 - 2 * h).any()) continue;
      const Vec3 expected = -gamma / units::kFtm2v * ps.m()[i] * odd * ps.v()[i];
      worst = std::max(worst, (fhg - expected).norm() / expected.norm());
      ++interior;
    }
    MESSAGE("zig-zag: " << interior << " interior particles, worst relative error " << worst
                        << ", lattice sum " << odd);
    CHECK(ps.size() == 1000);  // 10^3 particles at 0, 2.5, ..., 22.5 Å
    CHECK(interior == 64);     // more than 2h = 6.5 Å inside every face
    CHECK(worst < 1e-3);
    // Equal and opposite: the sum against the sum of magnitudes.
    double sum = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) sum += (ps.f()[i] - fa[i]).norm();
    CHECK(total.norm() < 1e-12 * sum);
  }
}

TEST_CASE("SPHForce hourglass: hourglass * dt above 0.1 is a configuration error (exit 2)") {
  const auto dir = test::temp_dir("sph_hourglass_dt");
  const auto path = (dir / "hg.lua").string();
  std::ofstream(path) << kBlock
                      << "engines { ForceReset {}, CellBinner {}, SPHDensity {},\n"
                         "  SPHStress(materials.saitoh2010), SPHForce { hourglass = 200 }, "
                         "Integrator {} }\n";
  std::ostringstream out, err;
  CHECK(run_cli({"run", path, "--out", (dir / "o").string()}, out, err) == 2);
  CHECK(err.str().find("hourglass * dt <= 0.1") != std::string::npos);
}

TEST_CASE("SPH: a time step above the CFL limit stops with status 3 naming the limit") {
  const auto dir = test::temp_dir("sph_cfl");
  const auto path = (dir / "cfl.lua").string();
  std::ofstream(path)
      << "box { lo = {-20, -20, -20}, hi = {40, 40, 40}, periodic = {false, false, false} }\n"
         "block { lo = {0, 0, 0}, hi = {15, 15, 15}, spacing = 2.5, density = 1.6 }\n"
         "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n"
         "simulation { dt = 0.02, steps = 10 }\n"
         "engines { ForceReset {}, CellBinner {}, SPHDensity {},\n"
         "  SPHStress(materials.saitoh2010), SPHForce {}, Integrator {} }\n";
  std::ostringstream out, err;
  CHECK(run_cli({"run", path, "--out", (dir / "o").string()}, out, err) == kExitNumerical);
  CHECK(err.str().find("engine SPHForce: time step 0.02 ps exceeds the SPH limit") !=
        std::string::npos);
}

TEST_CASE("SPH scene: the P-wave front in the column travels at c_L within 3%") {
  auto h = run_scene("scenes/wave.lua", {"duration=1.4"});
  const auto& t = h.at("time[ps]");
  auto arrival = [&](const std::string& col) {
    const auto& v = h.at(col);
    for (std::size_t k = 1; k < v.size(); ++k)
      if (v[k] >= 0.05 && v[k - 1] < 0.05)  // half the piston speed 0.1 Å/ps
        return t[k - 1] + (t[k] - t[k - 1]) * (0.05 - v[k - 1]) / (v[k] - v[k - 1]);
    return -1.0;
  };
  const double t1 = arrival("probe_lo_y[A/ps]"), t2 = arrival("probe_hi_y[A/ps]");
  REQUIRE(t1 > 0);
  REQUIRE(t2 > t1);
  const double spacing = std::cbrt(material::LJAluminium::atomic_volume);
  const double distance = (std::floor(150 / spacing) - std::floor(50 / spacing)) * spacing;
  const double speed = distance / (t2 - t1);
  MESSAGE("front speed " << speed << " Å/ps (c_L = 140.07)");
  CHECK(speed == test::rel(140.07, 0.03));
}

TEST_CASE("SPH scene: cantilever plate period within 10% of Euler-Bernoulli at coarse resolution") {
  // spacing 4 Å: 5 particles across t = 20 Å. T1 = 107.1 ps (plane strain, saitoh2010).
  // The updated-Lagrangian standard formulation (the scene's default is total). Its +0.6% here is
  // partly a cancellation of errors: it does not converge with resolution (docs/results.md has the
  // table; the total-Lagrangian formulation does). This test guards the coarse number against
  // regressions.
  auto h = run_scene("scenes/plate.lua", {"periods=1.1", "formulation=updated", "correction=none"});
  const auto c = zero_crossings(h.at("time[ps]"), h.at("tip_y[A]"));
  REQUIRE(c.size() >= 2);
  const double period = c[1];  // starts at y0 moving up: back through y0 at T/2 and T
  MESSAGE("plate period " << period << " ps (Euler-Bernoulli 107.1 ps), half period " << c[0]);
  CHECK(period == test::rel(107.1, 0.10));
  CHECK(2 * c[0] == test::rel(107.1, 0.10));
}

TEST_CASE(
    "SPH scene: uniaxial-strain tension has slope K + 4G/3, yields at sigma_y, then hardens") {
  auto h = run_scene("scenes/tension_sph.lua", {"strain=0.045", "history_every=5"});
  const auto& top = h.at("gauge_top_y[A]");
  const auto& bottom = h.at("gauge_bottom_y[A]");
  const auto& syy = h.at("mid_yy[GPa]");
  const auto& sxx = h.at("mid_xx[GPa]");
  const auto& epsp = h.at("mid_eps_p[1]");
  const double g0 = top[0] - bottom[0];
  // saitoh2010: K + 4G/3 = 525.4 GPa; yield when sigma_yy - sigma_xx = sigma_y (Table 1).
  const double modulus = (2.32822 + 4.0 / 3.0 * 0.713348) * units::kEvPerA3ToGPa;
  bool slope_checked = false, yield_checked = false, plastic_checked = false;
  for (std::size_t k = 1; k < syy.size(); ++k) {
    const double eps = (top[k] - bottom[k]) / g0 - 1.0;
    if (!slope_checked && eps > 0.01) {
      MESSAGE("elastic slope " << syy[k] / eps << " GPa (K + 4G/3 = " << modulus << ")");
      CHECK(syy[k] / eps == test::rel(modulus, 0.03));
      slope_checked = true;
    }
    // The first particle yields when its own von Mises stress reaches sigma_y; the mean over
    // the middle third is then a little lower (the field is not perfectly homogeneous).
    if (!yield_checked && epsp[k] > 0) {
      const double sigma_y = material::kSaitoh2010.sigma_y_GPa;
      MESSAGE("first yield at strain " << eps << ", mean sigma_yy - sigma_xx = " << syy[k] - sxx[k]
                                       << " GPa (sigma_y = " << sigma_y << ")");
      CHECK(syy[k] - sxx[k] > 0.9 * sigma_y);
      CHECK(syy[k] - sxx[k] <= sigma_y * 1.001);
      yield_checked = true;
    }
    // On the plastic branch the mean stress follows the Swift flow stress of the mean plastic
    // strain: F (eps0 + eps_p)^n with the saitoh2010 constants.
    if (!plastic_checked && epsp[k] > 4e-4) {
      const material::MaterialPreset& t1 = material::kSaitoh2010;
      const double flow =
          t1.F_GPa * std::pow(std::pow(t1.sigma_y_GPa / t1.F_GPa, 1 / t1.n) + epsp[k], t1.n);
      MESSAGE("plastic strain " << epsp[k] << ": sigma_yy - sigma_xx = " << syy[k] - sxx[k]
                                << " GPa, Swift flow stress " << flow << " GPa");
      CHECK(syy[k] - sxx[k] == test::rel(flow, 0.05));
      plastic_checked = true;
    }
  }
  CHECK(slope_checked);
  CHECK(yield_checked);
  CHECK(plastic_checked);
}

TEST_CASE("Indenter: force K (R - r)^2 on a single particle and the reaction balance") {
  const std::string text =
      "box { lo = {-50, -50, -50}, hi = {50, 50, 50}, periodic = {false, false, false} }\n"
      "block { lo = {0, 0, 0}, hi = {2, 2, 2}, spacing = 2, density = 1.0, kind = \"md\" }\n"
      "simulation { dt = 0.001, steps = 1 }\n"
      "engines { ForceReset {}, Indenter { radius = 5, K = 10, x = 1, y = 5, z = 1, vy = -0.05 } "
      "}\n";
  Loaded s = load_text("indenter", text);  // one particle at (1, 1, 1); centre 4 Å above it
  const auto& f = s.scene.scene->particles.f()[0];
  CHECK(f[1] == test::rel(-10.0 * (5.0 - 4.0) * (5.0 - 4.0), 1e-5));  // pushed down, K (R-r)^2
  CHECK(std::abs(f[0]) < 1e-15);
  const auto& obs = s.scene.scene->observables;
  REQUIRE(obs.size() == 3);
  CHECK(obs[2].name == "indenter_force[eV/A]");
  CHECK(obs[2].value == test::rel(-f[1], 1e-5));              // reaction = minus the particle force
  CHECK(obs[1].value == test::rel(1.0 - (5.0 - 5.0), 1e-5));  // depth: surface 1, tip at y = 0
}

TEST_CASE("SPH scene: uniaxial-stress tension (free lateral surfaces) has slope E") {
  auto h = run_scene("scenes/tension_sph.lua",
                     {"mode=uniaxial_stress", "strain=0.02", "history_every=10"});
  const auto& top = h.at("gauge_top_y[A]");
  const auto& bottom = h.at("gauge_bottom_y[A]");
  const auto& syy = h.at("mid_yy[GPa]");
  const auto& sxx = h.at("mid_xx[GPa]");
  const std::size_t k = syy.size() - 1;
  const double eps = (top[k] - bottom[k]) / (top[0] - bottom[0]) - 1.0;
  const double E = material::kSaitoh2010.E_GPa;
  MESSAGE("uniaxial stress: slope " << syy[k] / eps << " GPa (E = " << E << "), sigma_xx "
                                    << sxx[k]);
  CHECK(syy[k] / eps == test::rel(E, 0.03));
  CHECK(std::abs(sxx[k]) < 0.02 * syy[k]);  // lateral surfaces are free
}
