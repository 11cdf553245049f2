// Calibration of the SPH material to tension curves (engine/app/calibration.hpp, docs/physics.md
// §5.2, §8): the 0 K LJ uniaxial-strain curve gives the paper's Table 1 E, nu, sigma_y; a curve
// made by the SPH constitutive update itself is fitted back to its own constants; the written
// material file loads in a scene.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "approx.hpp"
#include "engine/app/calibration.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/units.hpp"
#include "engine/material/constitutive.hpp"
#include "engine/sph/sph_stress.hpp"
#include "scene_util.hpp"

using namespace mdsph;

namespace {

// Uniaxial stress (or, lateral_free = false, uniaxial strain) along y at one material point, with
// the update every SPH particle runs (Jaumann + radial return, linear EOS on the density): per step
// the lateral stretch rate d is solved (secant) so that sigma_xx = sigma_zz = 0. Strains are
// logarithmic (integrated rates).
calibration::Curve material_point_uniaxial_stress(const material::J2Material& m, double strain,
                                                  double de, bool lateral_free = true) {
  calibration::Curve c;
  Mat3 S = Mat3::Zero();
  double eps_p = 0, ev = 0, e = 0, e_lat = 0;
  const double dt = 1.0, rate = de;  // strain per step (the rate form is rate-independent)
  auto state = [&](double d, Mat3* S_out, double* p_out, double* eps_p_out) {
    Mat3 L = Mat3::Zero();
    L(0, 0) = L(2, 2) = d, L(1, 1) = rate;
    const material::ReturnResult r = material::j2_update(S, eps_p, L, dt, m);
    const double rho_ratio = std::exp(-(ev + (rate + 2 * d) * dt));
    const double p = material::pressure_linear(rho_ratio, 1.0, m.K());
    if (S_out) *S_out = r.S, *p_out = p, *eps_p_out = eps_p + r.d_eps_p;
    return r.S(0, 0) - p;  // sigma_xx
  };
  for (double d_guess = -m.nu * rate; e < strain;) {
    double d0 = d_guess, d1 = d_guess * 1.01 - 1e-12, g0 = state(d0, nullptr, nullptr, nullptr);
    for (int it = 0; it < 30 && std::abs(g0) > 1e-14; ++it) {
      const double g1 = state(d1, nullptr, nullptr, nullptr);
      const double d2 = d1 - g1 * (d1 - d0) / (g1 - g0);
      d0 = d1, g0 = g1, d1 = d2;
      if (std::abs(g1) < 1e-14) break;
    }
    double d = std::abs(g0) < std::abs(state(d1, nullptr, nullptr, nullptr)) ? d0 : d1;
    if (!lateral_free) d = 0;  // uniaxial strain
    double p = 0;
    state(d, &S, &p, &eps_p);
    ev += (rate + 2 * d) * dt, e += rate * dt, e_lat += d * dt, d_guess = d;
    const double gpa = units::kEvPerA3ToGPa;
    c.eps.push_back(e), c.eps_lat.push_back(e_lat);
    c.syy.push_back((S(1, 1) - p) * gpa), c.sxx.push_back((S(0, 0) - p) * gpa);
    c.szz.push_back((S(2, 2) - p) * gpa);
  }
  return c;
}

}  // namespace

TEST_CASE("Calibration: the 0 K LJ uniaxial-strain curve gives Table 1's E, nu, sigma_y") {
  // scenes/tension_md.lua, 240 atoms, to 20 % strain (quasi-static at 0 K). The paper's Table 1:
  // E = 311.1 GPa, nu = 0.361, sigma_y = 7.002 GPa; asserted within 2 % (docs/physics.md §8: the
  // secant modulus at the rc = 2.5 sigma cutoff event, sigma_xx / (sigma_xx + sigma_yy), and
  // sigma_yy just before the drop).
  const auto dir = test::temp_dir("calibration_md");
  std::ostringstream out, err;
  REQUIRE(run_cli({"run", test::source_path("scenes/tension_md.lua"), "--out", dir.string(),
                   "--threads", "1"},
                  out, err) == 0);
  const calibration::Curve c = calibration::read_history((dir / "history.csv").string());
  const calibration::Fit f = calibration::fit(c, {});
  MESSAGE(calibration::table(f));
  CHECK(f.dropped);
  CHECK(f.E == test::rel(311.1, 0.02));
  CHECK(f.nu == test::rel(0.361, 0.02));
  CHECK(f.sigma_y == test::rel(7.002, 0.02));
  // docs/physics.md §8 lattice sums: sigma_yy = 3.264 GPa, sigma_xx = 1.824 GPa at 1 % strain.
  for (std::size_t k = 0; k < c.eps.size(); ++k)
    if (std::abs(c.eps[k] - 0.01) < 1e-9) {
      CHECK(c.syy[k] == test::rel(3.264, 0.002));
      CHECK(c.sxx[k] == test::rel(1.824, 0.002));
    }

  // The same curve cut at 2 % strain, before its yield at 2.25 %: no drop, and the slope only
  // bends (the tangent reaches 90 % of the initial slope near 1.1 %, where the kink reading would
  // put sigma_y at half its value). The fit refuses it.
  calibration::Curve cut;
  for (std::size_t k = 0; k < c.eps.size() && c.eps[k] <= 0.02; ++k) {
    cut.eps.push_back(c.eps[k]), cut.eps_lat.push_back(c.eps_lat[k]);
    cut.syy.push_back(c.syy[k]), cut.sxx.push_back(c.sxx[k]), cut.szz.push_back(c.szz[k]);
  }
  try {
    (void)calibration::fit(cut, {});
    FAIL("a curve cut before yield was fitted");
  } catch (const ConfigError& e) {
    MESSAGE(std::string(e.what()));
    CHECK(std::string(e.what()).find("cut before yield") != std::string::npos);
  }

  // The fitted material file loads in a scene and gives the same numbers.
  const auto file = (dir / "material.lua").string();
  std::ofstream(file) << calibration::material_lua(f, "test");
  test::Loaded s =
      test::load_text("calibration_material",
                      "local m = load_material(\"" + file +
                          "\")\n"
                          "box { lo = {0, 0, 0}, hi = {8, 8, 8} }\n"
                          "block { lo = {0, 0, 0}, hi = {8, 8, 8}, spacing = 2, density = 1.6 }\n"
                          "sph { spacing = 2, h_factor = 1.3, rho0 = 1.6 }\n"
                          "simulation { dt = 0.001, steps = 1 }\n"
                          "engines { ForceReset {}, CellBinner {}, SPHDensity {}, SPHStress(m) }\n",
                      true, test::lua_path_options(dir.string()));
  const ParamTable& p = test::engine<SPHStress>(*s.pipeline, "SPHStress").params();
  const double gpa = units::kEvPerA3ToGPa;
  CHECK(p.get_real("E") * gpa == test::rel(f.E, 1e-5));
  CHECK(p.get_real("nu") == test::rel(f.nu, 1e-5));
  CHECK(p.get_real("sigma_y") * gpa == test::rel(f.sigma_y, 1e-5));
  CHECK(p.get_real("n") == test::rel(f.n, 1e-5));
  CHECK(p.get_real("F") * gpa == test::rel(f.F, 1e-5));
  CHECK(p.get_string("hardening") == "swift");
  std::filesystem::remove_all(dir);
}

TEST_CASE("Calibration round trip: a Swift curve of the SPH update is fitted back within 1 %") {
  // Table 1 constants, uniaxial stress to 10 % in steps of 2e-5, then the fit.
  material::J2Material m = material::saitoh2010();
  const calibration::Curve c = material_point_uniaxial_stress(m, 0.10, 2e-5);
  calibration::Options o;
  o.mode = "uniaxial_stress";
  o.max_strain = 0.10;
  const calibration::Fit f = calibration::fit(c, o);
  MESSAGE(calibration::table(f));
  const double gpa = units::kEvPerA3ToGPa;
  CHECK_FALSE(f.dropped);
  CHECK(f.E == test::rel(m.E * gpa, 0.01));
  CHECK(f.nu == test::rel(m.nu, 0.01));
  CHECK(f.sigma_y == test::rel(m.sigma_y * gpa, 0.01));
  CHECK(f.n == test::rel(m.n, 0.01));
  CHECK(f.F == test::rel(m.F * gpa, 0.01));
  // A linear-hardening curve by the linear fit. (A Ludwik curve is not in the round trip: its
  // hardening slope is infinite at yield, so the curve alone does not show where yield is.)
  material::J2Material lin = m;
  lin.hardening = material::Hardening::Linear;
  lin.H = 100.0 * units::kGPa;
  o.hardening = "linear";
  const calibration::Fit fl = calibration::fit(material_point_uniaxial_stress(lin, 0.10, 2e-5), o);
  CHECK(fl.sigma_y == test::rel(m.sigma_y * gpa, 0.01));
  CHECK(fl.H == test::rel(100.0, 0.01));
  // Uniaxial strain read with the consistent convention gives back the 3D material.
  calibration::Options oc;
  oc.mode = "uniaxial_strain", oc.convention = "consistent", oc.max_strain = 0.10;
  const calibration::Fit fc =
      calibration::fit(material_point_uniaxial_stress(m, 0.10, 2e-5, false), oc);
  MESSAGE(calibration::table(fc));
  CHECK(fc.E == test::rel(m.E * gpa, 0.01));
  CHECK(fc.nu == test::rel(m.nu, 0.01));
  CHECK(fc.sigma_y == test::rel(m.sigma_y * gpa, 0.01));
  CHECK(fc.n == test::rel(m.n, 0.01));
  CHECK(fc.F == test::rel(m.F * gpa, 0.01));
}

TEST_CASE("calibrate command: table, material file, bad input") {
  const auto dir = test::temp_dir("calibrate_cli");
  const auto csv = (dir / "h.csv").string();
  {
    std::ofstream h(csv);
    h << "step,strain_yy[1],strain_xx[1],box_yy[GPa],box_xx[GPa],box_zz[GPa]\n";
    // Linear elastic to 2 %, a drop, then linear hardening.
    for (int k = 0; k <= 400; ++k) {
      const double e = k * 1e-4;
      const double s = e <= 0.02 ? 300 * e : 5.5 + 100 * (e - 0.02);
      h << k << "," << e << ",0," << s << "," << 0.5 * s << "," << 0.5 * s << "\n";
    }
  }
  std::ostringstream out, err;
  REQUIRE(
      run_cli({"calibrate", csv, "--hardening", "linear", "--material", (dir / "m.lua").string()},
              out, err) == 0);
  CHECK(out.str().find("| Young's modulus") != std::string::npos);
  CHECK(std::filesystem::exists(dir / "m.lua"));
  std::ostringstream o2, e2;
  CHECK(run_cli({"calibrate", (dir / "missing.csv").string()}, o2, e2) == 2);
  CHECK(e2.str().find("cannot open") != std::string::npos);
  std::ostringstream o3, e3;
  CHECK(run_cli({"calibrate", csv, "--hardening", "hollomon"}, o3, e3) == 2);
  CHECK(e3.str().find("swift, ludwik or linear") != std::string::npos);

  // A NaN, inf or text cell, or a short row: exit 2 with file:line and the column, and no
  // material file (a NaN once went through the fit into it as nu = nan).
  const std::string header = "step,strain_yy[1],strain_xx[1],box_yy[GPa],box_xx[GPa],box_zz[GPa]\n";
  for (const std::string bad : {"nan", "inf", "-nan", "1.5x", "", "abc"}) {
    const auto bad_csv = (dir / "bad.csv").string();
    std::ofstream(bad_csv) << header << "0,0,0,0,0,0\n1,1e-4,0,0.03," << bad << ",0.015\n";
    const auto material = dir / "bad.lua";
    std::ostringstream o4, e4;
    CHECK(run_cli({"calibrate", bad_csv, "--material", material.string()}, o4, e4) == 2);
    CHECK(e4.str().find(bad_csv + ":3: column 5 (box_xx[GPa]): '" + bad +
                        "' is not a finite number") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(material));
  }
  {
    const auto short_csv = (dir / "short.csv").string();
    std::ofstream(short_csv) << header << "0,0,0,0,0,0\n1,1e-4,0,0.03\n";
    std::ostringstream o5, e5;
    CHECK(run_cli({"calibrate", short_csv}, o5, e5) == 2);
    CHECK(e5.str().find(short_csv + ":3: short row") != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}
