// The Watchdog (engine/check/watchdog.hpp): every run has one; each check stops a constructed
// bad case with a NumericalError naming the particle and the engine behind it, and none trips on
// a healthy run.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "engine/app/cli.hpp"
#include "engine/check/watchdog.hpp"
#include "engine/core/errors.hpp"
#include "scene_util.hpp"

using namespace mdsph;

namespace {

// A small LJ aluminium crystal (4 x 4 x 4 cells, 256 atoms, the periodic cube unless `box` gives
// another box{} call); `extra` runs after the particles are built; `watchdog` is appended to the
// engines.
struct Crystal {
  std::string extra = "", watchdog = "", box = "";
  double dt = 1e-3, temperature = 20.0;
  int history_every = 10;
};
std::string crystal(const Crystal& c) {
  const std::string L = std::to_string(4 * 4.0495);
  const std::string box = c.box.empty() ? "box { lo = {0, 0, 0}, hi = {" + L + ", " + L + ", " + L +
                                              "}, periodic = {true, true, true} }"
                                        : c.box;
  return "local al = lj_aluminium\n" + box +
         "\nfcc { a = al.a0, cells = 4, mass = al.mass }\n"
         "velocities { temperature = " +
         std::to_string(c.temperature) + ", seed = 7 }\n" + c.extra +
         "\nsimulation { dt = " + std::to_string(c.dt) +
         ", steps = 100 }\n"
         "engines { ForceReset {}, CellBinner { skin = 1.0 },\n"
         "  LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = true },\n"
         "  Integrator {}, History { every = " +
         std::to_string(c.history_every) + " }" + (c.watchdog.empty() ? "" : ", " + c.watchdog) +
         " }\n";
}
// The box of the crystal, open along y with 3 Å of room below and above.
const std::string kOpenY =
    "box { lo = {0, -3, 0}, hi = {16.198, 17.17, 16.198}, periodic = {true, false, true} }";
const std::string kKick =
    "select { region = { lo = {3.9, 3.9, -0.1}, hi = {4.2, 4.2, 0.1} }, group = 'kick' }\n"
    "set_velocity { group = 'kick', v = {1e6, 0, 0} }";
// The atom at (0, 3.5 a, 0.5 a), in the top (010) layer, moving up at 60 Å/ps (5 eV of kinetic
// energy, more than it is bound by; 0.06 Å per step).
const std::string kLeaver =
    "select { region = { lo = {-0.1, 14.1, 1.9}, hi = {0.1, 14.3, 2.2} }, group = 'leaver' }\n"
    "set_velocity { group = 'leaver', v = {0, 60, 0} }";

// The id of the only particle in `group`.
std::int64_t id_in(const Scene& s, const std::string& group) {
  const std::uint32_t bit = s.find_group(group);
  std::int64_t id = -1;
  int count = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.group()[i] & bit) id = s.particles.id()[i], ++count;
  REQUIRE(count == 1);
  return id;
}

// Run `steps` steps; the NumericalError's message, or "" when the run completes.
std::string trip(test::Loaded& l, long steps) {
  try {
    l.pipeline->run(*l.scene.scene, steps);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("every pipeline ends with a Watchdog; a healthy MD run does not trip it") {
  auto l = test::load_text("wd_healthy", crystal({}));
  const auto& engines = l.pipeline->engines();
  REQUIRE(engines.size() == 6);
  CHECK(engines.back()->name() == "Watchdog");
  CHECK(engines.back()->origin() == "added by default");
  const auto& w = static_cast<const Watchdog&>(*engines.back());
  CHECK(w.enabled());
  CHECK(w.energy_checked());  // LJ potential energy for History, no driver
  CHECK(trip(l, 200) == "");
  CHECK(l.scene.scene->step == 200);
}

TEST_CASE("a listed Watchdog replaces the default; it must be the last engine") {
  auto l =
      test::load_text("wd_listed", crystal({.watchdog = "Watchdog { max_displacement = 0.25 }"}));
  CHECK(l.pipeline->engines().size() == 6);
  CHECK(l.pipeline->engines().back()->params().get_real("max_displacement") == 0.25);

  const std::string early =
      "box { lo = {0, 0, 0}, hi = {10, 10, 10} }\nfcc { a = 4.05, cells = 2, mass = 27 }\n"
      "simulation { dt = 0.001, steps = 1 }\n"
      "engines { ForceReset {}, Watchdog {}, CellBinner {} }\n";
  CHECK_THROWS_WITH_AS(test::load_text("wd_early", early),
                       doctest::Contains("Watchdog must be the last engine"), ConfigError);
}

TEST_CASE("watchdog: an atom at 1e6 Å/ps stops the run, naming it and the Integrator") {
  auto l = test::load_text("wd_fast", crystal({.extra = kKick}));
  const std::int64_t id = id_in(*l.scene.scene, "kick");
  CHECK(id > 0);
  const std::string msg = trip(l, 10);
  INFO(msg);
  CHECK(has(msg, "step 1, particle id " + std::to_string(id) + ", engine Integrator:"));
  // 1e6 Å/ps x 1 fs = 1000 Å, seen as its minimum image in the 16.2 Å periodic box: 4.28 Å.
  CHECK(has(msg, "watchdog: moved 4.27"));
  CHECK(has(msg, "MD particle id " + std::to_string(id) + " (groups: kick)"));
  CHECK(has(msg, "t = 0.001 ps"));
}

TEST_CASE("watchdog: an atom leaving a non-periodic box is stopped at the face") {
  auto l = test::load_text("wd_box", crystal({.extra = kLeaver, .box = kOpenY}));
  const std::int64_t id = id_in(*l.scene.scene, "leaver");
  const std::string msg = trip(l, 500);
  INFO(msg);
  CHECK(has(msg, "particle id " + std::to_string(id) + ", engine Integrator:"));
  CHECK(has(msg, "left the box"));
  CHECK(has(msg, "non-periodic along y"));
  // It left between two steps: at most 20 Å/ps x 1 fs beyond the face.
  const Scene& s = *l.scene.scene;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.id()[i] == id) {
      CHECK(s.particles.x()[i][1] > s.box.hi[1]);
      CHECK(s.particles.x()[i][1] < s.box.hi[1] + 0.061);
    }

  // Switched off, the same run completes (the atom flies on; nothing else breaks).
  auto off = test::load_text(
      "wd_box_off",
      crystal({.extra = kLeaver, .watchdog = "Watchdog { enabled = false }", .box = kOpenY}));
  CHECK(trip(off, 500) == "");
}

TEST_CASE("box{shrink_wrap}: the box grows along y to hold the leaving atom; the run goes on") {
  // The same leaver, the box shrink-wrapped along y: the box's top follows the atom (5 % of the
  // box length beyond it at each growth), the bottom stays where the scene put it, the watchdog
  // sees every particle inside, and each growth is in the run's log.
  const std::string box =
      "box { lo = {0, -3, 0}, hi = {16.198, 17.17, 16.198}, periodic = {true, false, true}, "
      "shrink_wrap = {false, true, false} }";
  auto l = test::load_text("wd_box_grows", crystal({.extra = kLeaver, .box = box}));
  Scene& s = *l.scene.scene;
  const std::int64_t id = id_in(s, "leaver");
  CHECK(trip(l, 500) == "");
  double y = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.id()[i] == id) y = s.particles.x()[i][1];
  INFO("leaver at y = " << y << " Å, box top " << s.box.hi[1] << " Å, " << s.box_growths
                        << " growths");
  CHECK(y > 17.17 + 10.0);  // it leaves at 60 Å/ps, slowed by the crystal's pull (to ~28 Å)
  CHECK(s.box.hi[1] >= y);
  // The last growth put the top 5 % of the box length beyond the atom: it moved less since.
  CHECK(s.box.hi[1] - y <= 0.05 * (s.box.hi[1] - s.box.lo[1]) + 1e-9);
  CHECK(s.box.lo[1] == -3.0);
  CHECK(s.box.lo[0] == 0.0);
  CHECK(s.box.hi[0] == doctest::Approx(16.198).epsilon(1e-12));
  CHECK(s.box_growths >= 5);
  CHECK(s.box_growths <= 30);  // geometric: not one growth per step
  REQUIRE(!s.log.empty());
  CHECK(has(s.log.front(), "particle id " + std::to_string(id) + " at y = "));
  CHECK(has(s.log.front(), "left the box (y -3 .. 17.17 Å); the box grows along y to -3 .. "));
}

TEST_CASE("watchdog: a NaN names the field and the engines that write it") {
  SUBCASE("initial velocity: step 0, the scene's own value") {
    // The builders reject non-finite values, so the NaN goes in from C++ before step 0.
    auto l = test::load_text("wd_nan_v", crystal({}), false);
    Scene& s = *l.scene.scene;
    const std::size_t i = 33;
    s.particles.v()[i][0] = std::numeric_limits<double>::quiet_NaN();
    std::string msg;
    try {
      l.pipeline->initialize(s);
    } catch (const NumericalError& e) {
      msg = e.what();
    }
    INFO(msg);
    CHECK(
        has(msg, "step 0, particle id " + std::to_string(s.particles.id()[i]) + ", engine scene:"));
    CHECK(has(msg, "non-finite velocity (nan, "));
    CHECK(has(msg, "from the scene (its initial state)"));
  }
  SUBCASE("atom stress between output steps: LJForce provides it") {
    auto l = test::load_text(
        "wd_nan_s",
        "local al = lj_aluminium\nbox { lo = {0, 0, 0}, hi = {16.198, 16.198, 16.198} }\n"
        "fcc { a = al.a0, cells = 4, mass = al.mass }\n"
        "simulation { dt = 0.001, steps = 10 }\n"
        "engines { ForceReset {}, CellBinner {}, LJForce { cutoff = al.cutoff },\n"
        "  Integrator {}, VTKWriter { every = 1000 } }\n");
    Scene& s = *l.scene.scene;
    REQUIRE(s.particles.has("stress"));
    CHECK(trip(l, 3) == "");
    const std::size_t i = 17;
    s.particles.get<Sym6>("stress")[i][3] = std::numeric_limits<double>::quiet_NaN();
    const std::string msg = trip(l, 1);
    INFO(msg);
    CHECK(has(msg,
              "step 4, particle id " + std::to_string(s.particles.id()[i]) + ", engine LJForce:"));
    CHECK(has(msg, "non-finite stress"));
    CHECK(has(msg, "from LJForce ("));
  }
}

TEST_CASE("watchdog: energy growing with too large a time step, no driver") {
  // 300 K with dt = 12 fs: the Verlet scheme is unstable for LJ aluminium's fastest vibrations
  // (period ~0.2 ps); the displacement check is off so that the energy check is the one to see it.
  auto l = test::load_text("wd_energy", crystal({.watchdog = "Watchdog { max_displacement = 0 }",
                                                 .dt = 0.012,
                                                 .temperature = 600.0,
                                                 .history_every = 5}));
  const auto& w = static_cast<const Watchdog&>(*l.pipeline->engines().back());
  REQUIRE(w.energy_checked());
  const std::string msg = trip(l, 400);
  INFO(msg);
  CHECK(has(msg, "engine Integrator:"));
  CHECK(has(msg, "total energy K + U rose from"));
  // At the default time step the same crystal runs clean.
  auto ok = test::load_text("wd_energy_ok", crystal({.temperature = 600.0, .history_every = 5}));
  CHECK(trip(ok, 400) == "");
}

TEST_CASE("watchdog: the energy check is off where an engine does work") {
  auto l = test::load_text(
      "wd_driven",
      "local al = lj_aluminium\nbox { lo = {0, -3, 0}, hi = {16.198, 30, 16.198}, periodic = "
      "{true, false, true} }\n"
      "fcc { a = al.a0, cells = {4, 3, 4}, mass = al.mass }\n"
      "simulation { dt = 0.001, steps = 10 }\n"
      "engines { ForceReset {}, CellBinner {}, LJForce { cutoff = al.cutoff },\n"
      "  Indenter { radius = 5, K = 1, x = 8, y = 20, z = 8, vy = -1 }, Integrator {},\n"
      "  History { every = 1 } }\n");
  const auto& w = static_cast<const Watchdog&>(*l.pipeline->engines().back());
  CHECK_FALSE(w.energy_checked());
  CHECK(trip(l, 20) == "");
}

TEST_CASE("watchdog: an SPH block squeezed beyond density_max, naming SPHDensity") {
  // A 6 x 6 x 6 block converging on its centre at 1.5 Å/ps per Å (up to 17 Å/ps at the corners):
  // continuity raises rho by ~10 % before the pressure turns the motion round.
  const std::string scene =
      "local al = lj_aluminium\nlocal dx = al.spacing\nlocal L = 6 * dx\n"
      "box { lo = {-dx, -dx, -dx}, hi = {L + dx, L + dx, L + dx}, periodic = {false, false, "
      "false} }\n"
      "block { lo = {0, 0, 0}, hi = {L, L, L}, spacing = dx, density = al.rho0 }\n"
      "set_velocity { fn = function(x, y, z) local c = L / 2\n"
      "  return -1.5 * (x - c), -1.5 * (y - c), -1.5 * (z - c) end }\n"
      "sph { spacing = dx, h_factor = 1.3, rho0 = al.rho0 }\n"
      "simulation { dt = 0.002, steps = 10 }\n"
      "engines { ForceReset {}, sph_solid { formulation = 'updated', material = "
      "materials.saitoh2010, skin = 0.5 },\n"
      "  Integrator {}, Watchdog { density_max = 1.05 } }\n";
  auto l = test::load_text("wd_density", scene);
  const std::string msg = trip(l, 500);
  INFO(msg);
  CHECK(has(msg, "engine SPHDensity:"));
  CHECK(has(msg, "density ratio rho/rho0 = 1.05"));
  CHECK(has(msg, "SPH particle id"));
}

TEST_CASE("watchdog through the CLI: exit status 3 and the state at detection as a VTU file") {
  const auto dir = test::temp_dir("wd_cli");
  const auto scene = dir / "fast.lua";
  std::ofstream(scene) << crystal({.extra = kKick});
  std::ostringstream out, err;
  const int rc = run_cli({"run", scene.string(), "--out", (dir / "out").string()}, out, err);
  INFO(err.str());
  CHECK(rc == kExitNumerical);
  CHECK(has(err.str(), "watchdog: moved"));
  CHECK(has(err.str(), "watchdog_step000001.vtu"));
  CHECK(std::filesystem::file_size(dir / "out" / "watchdog_step000001.vtu") > 1000);
  std::filesystem::remove_all(dir);
}
