// Cubic elasticity in a running SPH column (docs/physics.md §5.7): the longitudinal front of a
// piston-driven column of materials.lj_cubic along [100] (TLSPH and SPHStress) and [111] (TLSPH)
// travels at the Christoffel speeds within 2 %. A separate ctest entry (cubic_wave, ~45 s on one
// core), not in the quick label; the stiffness itself is tested in test_cubic.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "approx.hpp"
#include "engine/core/units.hpp"
#include "engine/material/cubic.hpp"
#include "engine/material/presets.hpp"
#include "scene_util.hpp"
#include "test_util.hpp"

using namespace mdsph;
using namespace mdsph::material;

namespace {

CubicElastic lj_cubic_elastic() {
  const LatticeConstants& c = lj_aluminium_constants();
  return {c.C11, c.C12, c.C44, Mat3::Identity()};
}

}  // namespace

namespace {

// The wave column of scenes/wave.lua, shorter (130 Å, probes at 30 and 100 Å above the piston),
// in lj_cubic turned by Q: the front speed between the probes (Å/ps), the time of flight of the
// half-piston-speed level as in test_sph.cpp's wave test.
double cubic_front_speed(const std::string& formulation, const Mat3& Q) {
  const std::string solid =
      formulation == "total"
          ? "sph_solid { formulation = \"total\", material = m, hardening = \"none\", alpha = 0.5, "
            "beta = 0.0 }"
          : "sph_solid { formulation = \"updated\", material = m, hardening = \"none\", "
            "correction = \"none\", alpha = 0.5, beta = 0.0 }";
  const std::string text =
      "local al = lj_aluminium\n"
      "local dx = al.spacing\n"
      "local w, ny = 4 * dx, math.floor(130 / dx + 0.5)\n"
      "box { lo = { 0, -10 * dx, 0 }, hi = { w, (ny + 10) * dx, w }, periodic = { true, false, "
      "true } }\n"
      "block { lo = { 0, -2 * dx, 0 }, hi = { w, ny * dx, w }, spacing = dx, density = al.rho0 }\n"
      "select { region = { lo = { -1, -3 * dx, -1 }, hi = { w + 1, 0, w + 1 } }, group = "
      "\"piston\" }\n"
      "local function layer(name, y)\n"
      "  select { region = { lo = { -1, y - 0.5 * dx, -1 }, hi = { w + 1, y + 0.5 * dx, w + 1 } "
      "}, group = name }\n"
      "end\n"
      "layer(\"probe_lo\", math.floor(30 / dx) * dx + 0.5 * dx)\n"
      "layer(\"probe_hi\", math.floor(100 / dx) * dx + 0.5 * dx)\n"
      "set_velocity { group = \"piston\", v = { 0, 0.1, 0 } }\n"
      "sph { spacing = dx, h_factor = 1.3, rho0 = al.rho0 }\n"
      "simulation { dt = 0.001, steps = 1000 }\n"
      "local m = with(materials.lj_cubic, { orientation = " +
      test::lua_matrix(Q) +
      " })\n"
      "engines { ForceReset {}, CellBinner { skin = 0.5, sph_pairs = " +
      (formulation == "total" ? "false" : "true") + " },\n  " + solid +
      ",\n"
      "  Integrator { moving = { \"piston\" } },\n"
      "  Probe { name = \"probe_lo\", group = \"probe_lo\", field = \"velocity\" },\n"
      "  Probe { name = \"probe_hi\", group = \"probe_hi\", field = \"velocity\" },\n"
      "  History { every = 5 } }\n";
  test::Loaded s = test::load_text("cubic_wave", text);
  auto& sc = *s.scene.scene;
  const auto& ps = sc.particles;
  std::vector<double> t, lo, hi;
  const std::uint32_t glo = sc.find_group("probe_lo"), ghi = sc.find_group("probe_hi");
  for (int k = 0; k < 200; ++k) {
    s.pipeline->run(sc, 5);
    double vlo = 0, vhi = 0;
    int nlo = 0, nhi = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.group()[i] & glo) vlo += ps.v()[i][1], ++nlo;
      if (ps.group()[i] & ghi) vhi += ps.v()[i][1], ++nhi;
    }
    t.push_back(sc.time), lo.push_back(vlo / nlo), hi.push_back(vhi / nhi);
  }
  auto arrival = [&](const std::vector<double>& v) {
    for (std::size_t k = 1; k < v.size(); ++k)
      if (v[k] >= 0.05 && v[k - 1] < 0.05)
        return t[k - 1] + (t[k] - t[k - 1]) * (0.05 - v[k - 1]) / (v[k] - v[k - 1]);
    return -1.0;
  };
  const double t1 = arrival(lo), t2 = arrival(hi);
  REQUIRE(t1 > 0);
  REQUIRE(t2 > t1);
  const double dx = LJAluminium::spacing();
  return (std::floor(100 / dx) - std::floor(30 / dx)) * dx / (t2 - t1);
}

}  // namespace

TEST_CASE("cubic: a longitudinal front in an SPH column runs at the [100] and [111] speeds") {
  const CubicElastic c = lj_cubic_elastic();
  const double rho0 = LJAluminium::rho0();
  const double v100 = std::sqrt(units::kFtm2v * c.C11 / rho0);
  const double v111 = std::sqrt(units::kFtm2v * (c.C11 + 2 * c.C12 + 4 * c.C44) / 3.0 / rho0);
  // Column axis y along [111]: rows [100], [010], [001] with Q e_y = [111]/sqrt 3.
  const Vec3 n = Vec3(1, 1, 1).normalized(), c1 = Vec3(1, -1, 0).normalized();
  Mat3 Q111;
  Q111.col(0) = c1, Q111.col(1) = n, Q111.col(2) = c1.cross(n);
  const double t100 = cubic_front_speed("total", Mat3::Identity());
  const double t111 = cubic_front_speed("total", Q111);
  const double u100 = cubic_front_speed("updated", Mat3::Identity());
  MESSAGE("front speeds: TLSPH [100] " << t100 << " (" << v100 << "), [111] " << t111 << " ("
                                       << v111 << "), SPHStress [100] " << u100 << " Å/ps");
  CHECK(t100 == test::rel(v100, 0.02));
  CHECK(t111 == test::rel(v111, 0.02));
  CHECK(u100 == test::rel(v100, 0.02));
}
