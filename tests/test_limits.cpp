// Limits checked at setup (issue 25): the neighbour list's memory estimated before anything is
// allocated, empty groups and duplicate history columns refused, skin = 0 valid.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "engine/app/cli.hpp"
#include "engine/app/commands.hpp"
#include "engine/core/errors.hpp"
#include "engine/neighbor/list_memory.hpp"
#include "engine/neighbor/neighbor_list.hpp"
#include "engine/neighbor/thread_range.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

// 256 LJ aluminium atoms (4^3 fcc cells) in a periodic box; `engines` is the engines{} body from
// line 6 on (engines{ is line 5). Runs `mdsph COMMAND` and returns the exit status, stdout + stderr
// in `text`.
int cli(const std::string& command, const std::string& name, const std::string& engines,
        std::string& text, const std::string& steps = "1") {
  const auto dir = test::temp_dir("limits_" + name);
  const auto path = dir / (name + ".lua");
  std::ofstream(path) << "box { lo = {0, 0, 0}, hi = {4 * lj_aluminium.a0, 4 * lj_aluminium.a0, "
                         "4 * lj_aluminium.a0} }\n"
                      << "fcc { a = lj_aluminium.a0, cells = 4, mass = lj_aluminium.mass, "
                         "kind = 'md' }\n"
                      << "velocities { temperature = 600, seed = 3 }\n"
                      << "simulation { dt = 0.002, steps = " << steps << " }\n"
                      << "engines {\n"
                      << engines;
  std::ostringstream out, err;
  const int rc = run_cli({command, path.string(), "--out", (dir / "out").string()}, out, err);
  text = out.str() + err.str();
  if (command == "run" && rc == 0) {
    std::ifstream in(dir / "out" / "history.csv");
    std::stringstream all;
    all << in.rdbuf();
    text += "\nHISTORY\n" + all.str();
  }
  std::filesystem::remove_all(dir);
  return rc;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<Vec3> uniform(std::size_t n, const Vec3& lo, const Vec3& hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> x(n);
  for (auto& p : x)
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
  return x;
}

}  // namespace

TEST_CASE("the list estimate matches the pairs a build lists (periodic and open boxes)") {
  for (bool periodic : {true, false}) {
    Box box;
    box.lo = Vec3::Zero();
    box.hi = Vec3(30, 30, 30);
    box.periodic = {periodic, periodic, true};
    // Open along x and y: the particles fill a 30 Å slab of the box only.
    std::vector<Vec3> x = uniform(2000, Vec3::Zero(), Vec3(30, 30, 30), 5);
    NeighborList list;
    list.cutoff = 5.0;
    list.skin = 1.0;
    list.build(box, x, 1);
    const ListEstimate e = estimate_list(box, x, 6.0);
    INFO("periodic " << periodic << ": listed " << list.pairs() << ", estimated " << e.pairs);
    // Periodic: the density times the sphere, within the sampling noise. Open: the estimate
    // counts partners beyond the edges that are not there; an upper bound within a factor 1.5.
    if (periodic)
      CHECK(std::abs(e.pairs / double(list.pairs()) - 1.0) < 0.05);
    else
      CHECK((e.pairs >= double(list.pairs()) && e.pairs < 1.5 * double(list.pairs())));
    // build()'s grid: one cell per list radius of the box (periodic) or of the particles' extent.
    CHECK(e.cells[0] == (periodic ? 5 : 4));
    CHECK(e.total() > e.pair_bytes);
  }
}

TEST_CASE("check_list_memory: a list beyond the limit names the cutoff, the GiB and what fits") {
  Box box;
  box.hi = Vec3(20, 20, 20);
  const std::vector<Vec3> x = uniform(1000, Vec3::Zero(), box.hi, 1);
  const double need = estimate_list(box, x, 6.0).total();
  CHECK_NOTHROW(check_list_memory(box, x, 5.0, 1.0, "LJForce{cutoff}", "s.lua:4", 1.01 * need));
  CHECK_NOTHROW(check_list_memory(box, x, 5.0, 1.0, "LJForce{cutoff}", "s.lua:4", 0.0));
  try {
    check_list_memory(box, x, 5.0, 1.0, "LJForce{cutoff}", "s.lua:4", 0.5 * need);
    FAIL("no ConfigError");
  } catch (const ConfigError& err) {
    const std::string m = err.message();
    INFO(m);
    CHECK(err.where() == "s.lua:4");
    CHECK(has(m, "s.lua:4: LJForce{cutoff} = 5 Å: the neighbour list would need about"));
    CHECK(has(m, "1000 particles, list radius 6 Å (cutoff 5 Å + skin 1 Å)"));
    CHECK(has(m, "a cutoff of at most about"));
    // What it says fits does fit, and not much more than that.
    const auto at = m.find("at most about ") + 14;
    const double fit = std::stod(m.substr(at));
    CHECK(fit < 5.0);
    CHECK(estimate_list(box, x, fit + 1.0).total() <= 0.5 * need);
    CHECK(estimate_list(box, x, 1.05 * (fit + 1.0)).total() > 0.5 * need);
  }
}

TEST_CASE("a huge LJ cutoff is refused at setup (exit 2) with its line, before any allocation") {
  REQUIRE(physical_memory_bytes() > 0);
  std::string text;
  // 256 atoms with a 1e5 Å cutoff: ~1e16 pairs, ~1e8 GiB; plan sets up but builds no list.
  const int rc = cli("plan", "huge_cutoff",
                     "  ForceReset {}, CellBinner {},\n"
                     "  LJForce { cutoff = 1e5 },\n"  // line 7
                     "  Integrator {} }\n",
                     text);
  INFO(text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text,
            "huge_cutoff.lua:7: LJForce{cutoff} = 100000 Å: the neighbour list would need "
            "about"));
  CHECK(has(text, "GiB of physical memory: 256 particles"));
  CHECK(has(text, "a cutoff of at most about"));
  CHECK_FALSE(has(text, "bad_alloc"));
}

TEST_CASE("an empty group is refused by the engines that name it; the same group filled works") {
  std::string text;
  const std::string tail = "  ForceReset {}, CellBinner {}, LJForce {}, Integrator {},\n";
  int rc =
      cli("plan", "empty_probe",
          tail +
              "  Probe { name = 'top', field = 'velocity', group = 'top' },\n"  // line 7
              "  History {} }\n"
              "select { region = { lo = {-1, -1, 100}, hi = {1, 1, 101} }, group = { 'top' } }\n",
          text);
  INFO(text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text,
            "empty_probe.lua:7: Probe: group 'top' is empty (no particle selected at "
            "setup)"));
  rc = cli("plan", "filled_probe",
           tail +
               "  Probe { name = 'top', field = 'velocity', group = 'top' },\n"
               "  History {} }\n"
               "select { region = { lo = {-1, -1, -1}, hi = {3, 3, 3} }, group = { 'top' } }\n",
           text);
  CHECK(rc == 0);
  rc = cli("plan", "empty_fixed",
           "  ForceReset {}, CellBinner {}, LJForce {},\n"
           "  Integrator { fixed = { 'base' } } }\n"  // line 7
           "select { region = { lo = {-1, -1, 100}, hi = {1, 1, 101} }, group = { 'base' } }\n",
           text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text, "empty_fixed.lua:7: Integrator: group 'base' is empty"));
}

TEST_CASE("two engines writing one history column: exit 2 naming both with their lines") {
  std::string text;
  int rc = cli("plan", "two_probes",
               "  ForceReset {}, CellBinner {}, LJForce {}, Integrator {},\n"
               "  Probe { name = 'v', field = 'velocity' },\n"  // line 7
               "  Probe { name = 'v', field = 'velocity' },\n"  // line 8
               "  History {} }\n",
               text);
  INFO(text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text,
            "two_probes.lua:8: Probe: the history column 'v_x[A/ps]' is reported by Probe "
            "("));
  CHECK(has(text, "two_probes.lua:7) and by Probe ("));
  // A Probe named like one of History's own columns.
  rc = cli("plan", "probe_kinetic",
           "  ForceReset {}, CellBinner {}, LJForce {}, Integrator {},\n"
           "  Probe { name = 'kinetic', field = 'potential_energy', reduce = 'sum' },\n"  // 7
           "  History {} }\n",                                                            // line 8
           text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text, "probe_kinetic.lua:8: the history column 'kinetic[eV]' is reported by Probe"));
  CHECK(has(text, "probe_kinetic.lua:7) and is also one of the columns History ("));
}

TEST_CASE("CellBinner{skin = 0}: the list is rebuilt every step; the run passes the watchdog") {
  // The same 20 steps with skin 0 and skin 1 Å: the same trajectory (to rounding), where the
  // watchdog once tripped at the first move (max_displacement x 0 Å).
  std::string zero, one;
  const std::string body = " },\n  LJForce {}, Integrator {}, History { every = 20 } }\n";
  const int rc0 = cli("run", "skin0", "  ForceReset {}, CellBinner { skin = 0" + body, zero, "20");
  const int rc1 = cli("run", "skin1", "  ForceReset {}, CellBinner { skin = 1" + body, one, "20");
  INFO(zero);
  REQUIRE(rc0 == 0);
  REQUIRE(rc1 == 0);
  auto last_total = [](const std::string& t) {
    const auto h = t.find("\nHISTORY\n");
    std::stringstream ss(t.substr(h + 9));
    std::string line, last;
    std::getline(ss, line);  // header
    while (std::getline(ss, line))
      if (!line.empty()) last = line;
    std::stringstream row(last);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    return v;
  };
  const auto a = last_total(zero), b = last_total(one);
  REQUIRE(a.size() == b.size());
  CHECK(a[0] == 20);
  // Energies, temperature and momentum (not L: positions are wrapped into the box at different
  // rebuilds).
  for (std::size_t k = 1; k < 9; ++k) CHECK(a[k] == doctest::Approx(b[k]).epsilon(1e-9));
}

TEST_CASE("std::bad_alloc becomes exit status 5 with a message; a thread's exception is rethrown") {
  const ExitReport r = describe_failure(std::make_exception_ptr(std::bad_alloc()));
  CHECK(r.status == kExitOutOfMemory);
  CHECK(r.status != kExitBadInput);
  CHECK(has(r.message, "out of memory: an allocation failed (std::bad_alloc)"));
  // An exception inside an OpenMP region of the pair and particle loops reaches the caller
  // (before: std::terminate, a crash).
  CHECK_THROWS_AS(parallel_ranges(100, 2,
                                  [](int t, std::size_t, std::size_t) {
                                    if (t == 0) throw std::bad_alloc();
                                  }),
                  std::bad_alloc);
  std::vector<std::size_t> row{0, 5, 10};
  CHECK_THROWS_WITH(parallel_row_ranges(row.data(), 2, 2,
                                        [](int, std::size_t, std::size_t) {
                                          throw std::runtime_error("from a thread");
                                        }),
                    "from a thread");
}

TEST_CASE("a huge box with few particles: the cell grid follows the particle count, exactly") {
  Box box;
  box.hi = Vec3(1e6, 1e6, 1e6);  // 1024^3 cells of the 6 Å list radius would be 16 GiB
  std::vector<Vec3> x = uniform(50, Vec3::Zero(), Vec3(20, 20, 20), 2);
  const ListEstimate e = estimate_list(box, x, 6.0);
  CHECK(e.cells[0] * e.cells[1] * e.cells[2] <= double(1 << 21));  // cap_cell_grid
  CHECK(e.cell_bytes < 64.0 * 1024 * 1024);
  CHECK_NOTHROW(
      check_list_memory(box, x, 5.0, 1.0, "LJForce{cutoff}", "s.lua:4", 1024.0 * 1024 * 1024));
  // The list on the coarser grid is the exact one: every pair within the list radius, once.
  NeighborList list;
  list.cutoff = 5.0;
  list.skin = 1.0;
  const std::vector<Vec3> x0 = x;
  list.build(box, x, 1);
  std::size_t brute = 0;
  for (std::size_t i = 0; i < x0.size(); ++i)
    for (std::size_t j = i + 1; j < x0.size(); ++j) brute += (x0[i] - x0[j]).norm() < 6.0;
  CHECK(brute > 0);
  CHECK(list.pairs() == brute);
  // A limit below even that grid still names the box.
  try {
    check_list_memory(box, x, 5.0, 1.0, "LJForce{cutoff}", "s.lua:4", 1024.0 * 1024);
    FAIL("no ConfigError");
  } catch (const ConfigError& err) {
    INFO(err.message());
    CHECK(err.where().empty());  // the pipeline adds CellBinner's line
    CHECK(has(err.what(), "the box is too large"));
  }
}

TEST_CASE("cap_cell_grid: a dense grid as it was, a sparse one to at most 16 cells per particle") {
  std::array<int, 3> dense{100, 100, 100};
  cap_cell_grid(dense, 100000);
  CHECK(dense == std::array<int, 3>{100, 100, 100});
  std::array<int, 3> sparse{1024, 1024, 1024};
  cap_cell_grid(sparse, 1u << 20);
  CHECK(double(sparse[0]) * sparse[1] * sparse[2] <= 16.0 * (1 << 20));
  CHECK(double(sparse[0]) * sparse[1] * sparse[2] > 8.0 * (1 << 20));  // halved no further
}
