// NVE energy conservation of the LJ crystal scene (docs/physics.md §9 test), run end to end
// through the command line entry point.
#include <doctest/doctest.h>

#include <cmath>
#include <numeric>
#include <sstream>

#include "approx.hpp"
#include "engine/app/cli.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

struct EnergyStats {
  double stddev_per_atom;
  double drift_per_atom_ps;
};

EnergyStats run_nve(const std::string& tag, double dt, long steps, long every) {
  const auto dir = test::temp_dir("nve_" + tag);
  std::ostringstream out, err;
  const int rc =
      run_cli({"run", test::source_path("scenes/lj_crystal.lua"), "--out", dir.string(), "--set",
               "cells=6", "--set", "temperature=20.0", "--set", "shift=true", "--set",
               "dt=" + std::to_string(dt), "--set", "steps=" + std::to_string(steps), "--set",
               "vtk_every=0", "--set", "history_every=" + std::to_string(every)},
              out, err);
  REQUIRE_MESSAGE(rc == 0, err.str());
  auto cols = test::read_csv(dir / "history.csv");
  const auto& t = cols.at("time[ps]");
  const auto& e = cols.at("total[eV]");
  const double n_atoms = 864.0;
  const double n = double(e.size());
  const double tm = std::accumulate(t.begin(), t.end(), 0.0) / n;
  const double em = std::accumulate(e.begin(), e.end(), 0.0) / n;
  double stt = 0, ste = 0, see = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    stt += (t[k] - tm) * (t[k] - tm);
    ste += (t[k] - tm) * (e[k] - em);
    see += (e[k] - em) * (e[k] - em);
  }
  std::filesystem::remove_all(dir);
  return {std::sqrt(see / n) / n_atoms, ste / stt / n_atoms};
}

}  // namespace

TEST_CASE("NVE: LJ crystal at 20 K conserves energy over 10 ps") {
  const EnergyStats s = run_nve("10ps", 1e-3, 10000, 10);
  MESSAGE("energy std " << s.stddev_per_atom << " eV/atom, drift " << s.drift_per_atom_ps
                        << " eV/atom/ps");
  CHECK(s.stddev_per_atom < 1e-4);
  CHECK(std::abs(s.drift_per_atom_ps) < 1e-5);
}

TEST_CASE("NVE: energy fluctuation scales as dt^2") {
  const EnergyStats coarse = run_nve("dt2", 2e-3, 1000, 5);
  const EnergyStats fine = run_nve("dt1", 1e-3, 2000, 10);
  const double ratio = coarse.stddev_per_atom / fine.stddev_per_atom;
  MESSAGE("fluctuation ratio for dt 2 fs / 1 fs: " << ratio);
  CHECK(ratio > 3.0);
  CHECK(ratio < 5.0);
}

TEST_CASE("Integrator damping: a free atom slows as exp(-gamma t) until damping_until") {
  // One atom, no forces: v(t) = v0 exp(-gamma t) for t <= 0.5 ps, then constant.
  const auto dir = test::temp_dir("damping");
  const auto scene = dir / "damp.lua";
  std::ofstream(scene) << "box { lo = {0, 0, 0}, hi = {100, 100, 100}, periodic = {false, false, "
                          "false} }\n"
                          "block { lo = {50, 50, 50}, hi = {51, 51, 51}, spacing = 1, density = "
                          "26.98 }\n"
                          "set_velocity { v = {1.0, 0, 0} }\n"
                          "simulation { dt = 0.001, steps = 800 }\n"
                          "engines { ForceReset {}, Integrator { damping = 2.0, damping_until = "
                          "0.5 }, History { every = 100 } }\n";
  std::ostringstream out, err;
  REQUIRE_MESSAGE(run_cli({"run", scene.string(), "--out", (dir / "o").string()}, out, err) == 0,
                  err.str());
  const auto h = test::read_csv(dir / "o" / "history.csv");
  const auto& t = h.at("time[ps]");
  const auto& px = h.at("px[amu*A/ps]");
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double expected = px[0] * std::exp(-2.0 * std::min(t[k], 0.5));
    CHECK(px[k] == test::rel(expected, 1e-9));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("Integrator moving_until: a driven grip moves at its velocity, then is held") {
  // Two distant atoms, no forces: the grip (group "grip", moving) goes at 2 Å/ps until
  // moving_until = 0.3 ps and then stands at x0 + 0.6 Å with zero velocity; the free atom drifts
  // on.
  const auto dir = test::temp_dir("moving_until");
  const auto scene = dir / "grip.lua";
  std::ofstream(scene) << "box { lo = {0, 0, 0}, hi = {100, 100, 100}, periodic = {false, false, "
                          "false} }\n"
                          "block { lo = {20, 50, 50}, hi = {21, 51, 51}, spacing = 1, density = "
                          "26.98 }\n"
                          "block { lo = {70, 50, 50}, hi = {71, 51, 51}, spacing = 1, density = "
                          "26.98 }\n"
                          "select { region = { lo = {0, 0, 0}, hi = {40, 100, 100} }, group = "
                          "\"grip\" }\n"
                          "set_velocity { v = {2.0, 0, 0} }\n"
                          "simulation { dt = 0.001, steps = 800 }\n"
                          "engines { ForceReset {}, Integrator { moving = {\"grip\"}, "
                          "moving_until = 0.3 },\n"
                          "  Probe { name = \"grip\", group = \"grip\", field = \"position\" },\n"
                          "  Probe { name = \"gv\", group = \"grip\", field = \"velocity\" },\n"
                          "  History { every = 100 } }\n";
  std::ostringstream out, err;
  REQUIRE_MESSAGE(run_cli({"run", scene.string(), "--out", (dir / "o").string()}, out, err) == 0,
                  err.str());
  const auto h = test::read_csv(dir / "o" / "history.csv");
  const auto& t = h.at("time[ps]");
  const auto& x = h.at("grip_x[A]");
  const auto& v = h.at("gv_x[A/ps]");
  const auto& px = h.at("px[amu*A/ps]");
  for (std::size_t k = 0; k < t.size(); ++k) {
    INFO("t = " << t[k]);
    CHECK(x[k] == test::rel(x[0] + 2.0 * std::min(t[k], 0.3), 1e-12));
    CHECK(v[k] == (t[k] < 0.3 + 1e-9 ? 2.0 : 0.0));  // still 2 at 0.3, stopped after
    // Total momentum: both atoms at 2 Å/ps, then the free one alone.
    CHECK(px[k] == test::rel(px[0] * (t[k] < 0.3 + 1e-9 ? 1.0 : 0.5), 1e-12));
  }
  // moving_until without moving groups is refused.
  std::ofstream(scene) << "box { lo = {0, 0, 0}, hi = {10, 10, 10} }\n"
                          "block { lo = {5, 5, 5}, hi = {6, 6, 6}, spacing = 1, density = 1 }\n"
                          "simulation { dt = 0.001, steps = 1 }\n"
                          "engines { Integrator { moving_until = 0.3 } }\n";
  std::ostringstream out2, err2;
  CHECK(run_cli({"run", scene.string(), "--out", (dir / "o2").string()}, out2, err2) == 2);
  CHECK(err2.str().find("moving_until") != std::string::npos);
  std::filesystem::remove_all(dir);
}
