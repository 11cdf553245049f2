// Scene builders (fcc lattice, selection, velocities, extended XYZ), parameter validation and the
// Lua unit helpers.
#include <doctest/doctest.h>

#include <fstream>

#include "approx.hpp"
#include "engine/build/builders.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/units.hpp"
#include "engine/io/history.hpp"
#include "lua/scene_script.hpp"
#include "test_util.hpp"

using namespace mdsph;

TEST_CASE("fcc builder: 4 atoms per cell on the x[100] y[010] z[001] lattice") {
  Scene s;
  FccSpec spec;
  spec.a = 4.0;
  spec.cells = {2, 3, 1};
  spec.origin = Vec3(1, 0, 0);
  CHECK(build_fcc(s, spec) == 24);
  CHECK(s.particles.size() == 24);
  CHECK(s.particles.x()[1].isApprox(Vec3(1 + 2.0, 2.0, 0)));
  CHECK(s.particles.id()[23] == 23);
  // nearest-neighbour distance a / sqrt(2)
  double dmin = 1e9;
  for (std::size_t i = 1; i < 24; ++i)
    dmin = std::min(dmin, (s.particles.x()[i] - s.particles.x()[0]).norm());
  CHECK(dmin == test::rel(4.0 / std::sqrt(2.0), 1e-5));
}

TEST_CASE("select by (010) layer range and by region") {
  Scene s;
  FccSpec spec;
  spec.a = 4.0;
  spec.cells = {2, 4, 2};  // 8 (010) layers of 8 atoms, spacing a/2
  build_fcc(s, spec);
  Selection bottom;
  bottom.layers = std::array<int, 2>{0, 1};
  bottom.spacing = 2.0;
  CHECK(select_particles(s, bottom).size() == 16);
  Selection top;
  top.layers = std::array<int, 2>{7, 7};
  top.spacing = 2.0;
  const auto idx = select_particles(s, top);
  CHECK(idx.size() == 8);
  for (auto i : idx) CHECK(s.particles.x()[i][1] == test::rel(14.0, 1e-5));
  Selection region;
  region.region_lo = Vec3(-1, -1, -1);
  region.region_hi = Vec3(3.9, 3.9, 3.9);  // one cell
  CHECK(select_particles(s, region).size() == 4);
}

TEST_CASE("velocities: exact temperature, zero momentum, reproducible with the seed") {
  Scene s;
  FccSpec spec;
  spec.cells = {3, 3, 3};
  build_fcc(s, spec);
  assign_velocities(s, 300.0, 42, 0);
  const GlobalSums g = global_sums(s, nullptr);
  CHECK(g.temperature == test::rel(300.0, 1e-12));
  CHECK(g.momentum.norm() < 1e-10);
  const Vec3 v5 = s.particles.v()[5];
  assign_velocities(s, 300.0, 42, 0);
  CHECK(s.particles.v()[5] == v5);
  assign_velocities(s, 300.0, 43, 0);
  CHECK(s.particles.v()[5] != v5);
}

TEST_CASE("extended XYZ: box, periodicity, species masses and origin from the header") {
  const auto dir = test::temp_dir("xyz_ok");
  const auto path = (dir / "a.xyz").string();
  std::ofstream(path)
      << "3\nLattice=\"10.0 0.0 0.0 0.0 12.0 0.0 0.0 0.0 14.0\" Origin=\"-1 -2 -3\" "
         "Properties=species:S:1:pos:R:3 pbc=\"T F T\"\n"
         "Al 0 0 0\nCu 1 2 3\nX 4 5 6\n";
  Scene s;
  CHECK_THROWS_AS(read_extended_xyz(s, path, Kind::MD, {}), ConfigError);  // X has no mass
  Scene t;
  CHECK(read_extended_xyz(t, path, Kind::MD, {{"X", 7.5}}) == 3);
  CHECK(t.box.lo.isApprox(Vec3(-1, -2, -3)));
  CHECK(t.box.hi.isApprox(Vec3(9, 10, 11)));
  CHECK(t.box.periodic == std::array<bool, 3>{true, false, true});
  CHECK(t.particles.m()[0] == test::rel(26.9815, 1e-5));
  CHECK(t.particles.m()[1] == test::rel(63.546, 1e-5));
  CHECK(t.particles.m()[2] == test::rel(7.5, 1e-5));
  CHECK(t.particles.x()[2].isApprox(Vec3(4, 5, 6)));
}

TEST_CASE("extended XYZ: bad files give ConfigError with file:line and what was expected") {
  const auto dir = test::temp_dir("xyz_bad");
  const std::string header = "Lattice=\"10 0 0 0 10 0 0 0 10\" Properties=species:S:1:pos:R:3\n";
  // The message of reading `text`, which must be refused.
  auto error_of = [&](const std::string& name, const std::string& text) {
    const auto path = (dir / name).string();
    std::ofstream(path) << text;
    Scene s;
    try {
      read_extended_xyz(s, path, Kind::MD, {});
    } catch (const ConfigError& e) {
      return e.message();
    }
    FAIL("no ConfigError for " << name);
    return std::string();
  };
  auto path_of = [&](const std::string& name) { return (dir / name).string(); };
  // Fewer atom lines than line 1 says: the line where the next atom was expected.
  std::string m = error_of("few.xyz", "3\n" + header + "Al 0 0 0\nAl 1 1 1\n");
  CHECK(m.find(path_of("few.xyz") + ":5") == 0);
  CHECK(m.find("line 1 says 3 atoms but the file ends after 2 atom lines") != std::string::npos);
  // More: the first line after the n atoms that is not blank (trailing blank lines are fine).
  m = error_of("many.xyz", "1\n" + header + "Al 0 0 0\n\nAl 1 1 1\n");
  CHECK(m.find(path_of("many.xyz") + ":5") == 0);
  CHECK(m.find("line 1 says 1 atoms but more lines follow them") != std::string::npos);
  {
    const auto ok = path_of("trailing_blank.xyz");
    std::ofstream(ok) << "1\n" << header << "Al 0 0 0\n\n  \n";
    Scene s;
    CHECK(read_extended_xyz(s, ok, Kind::MD, {}) == 1);
  }
  // A blank line among the atoms.
  m = error_of("blank.xyz", "2\n" + header + "Al 0 0 0\n\nAl 1 1 1\n");
  CHECK(m.find(path_of("blank.xyz") + ":4: blank line where atom 2 of 2") == 0);
  // Line 1 must be a count and nothing else.
  m = error_of("count.xyz", "2 atoms\n" + header + "Al 0 0 0\nAl 1 1 1\n");
  CHECK(m.find(path_of("count.xyz") + ":1: line 1 must be the number of atoms") == 0);
  // Properties: counts must be whole numbers, and pos must have 3 columns (it once read past
  // the end of the line: columns were counted from a negative or short count).
  m = error_of("negative.xyz",
               "1\nLattice=\"10 0 0 0 10 0 0 0 10\" Properties=species:S:1:x:R:-5:pos:R:3\n"
               "Al 0 0 0\n");
  CHECK(m.find("the count of 'x' must be a whole number from 1 to 1000") != std::string::npos);
  m = error_of("short_pos.xyz",
               "1\nLattice=\"10 0 0 0 10 0 0 0 10\" Properties=species:S:1:pos:R:1\nAl 0\n");
  CHECK(m.find(":2: Properties: 'pos' must have 3 columns, got 1") != std::string::npos);
  // A non-finite box.
  m = error_of("huge.xyz", "1\nLattice=\"1e308 0 0 0 10 0 0 0 10\" Origin=\"1e308 0 0\"\n");
  CHECK(m.find("the box finite") != std::string::npos);
  // No atoms at all.
  m = error_of("zero.xyz", "0\n" + header);
  CHECK(m == path_of("zero.xyz") + ":1: the file has 0 atoms (line 1); give at least one atom");
  // More columns than Properties declares (the LAMMPS reader refuses them too).
  m = error_of("extra.xyz", "2\n" + header + "Al 0 0 0\nAl 1 1 1 7\n");
  CHECK(m.find(path_of("extra.xyz") + ":4: 5 columns, more than the 4 that Properties declares") ==
        0);
  // An id column: every id once; the repeat names its line and the first one's.
  const std::string with_id =
      "Lattice=\"10 0 0 0 10 0 0 0 10\" Properties=species:S:1:pos:R:3:id:I:1\n";
  m = error_of("ids.xyz", "3\n" + with_id + "Al 0 0 0 7\nAl 1 1 1 8\nAl 2 2 2 7\n");
  CHECK(m ==
        path_of("ids.xyz") + ":5: atom id 7 appears twice (first at line 3); ids must be unique");
  m = error_of("id_text.xyz", "1\n" + with_id + "Al 0 0 0 seven\n");
  CHECK(m.find(":3: column 5 (id) is not a whole number: 'seven'") != std::string::npos);
  {
    const auto ok = (dir / "ids_ok.xyz").string();
    std::ofstream(ok) << "2\n" << with_id << "Al 0 0 0 8\nAl 1 1 1 7\n";
    Scene s;
    CHECK(read_extended_xyz(s, ok, Kind::MD, {}) == 2);
  }
  // A mass column with a mass of 0 or below: named as such, not "no mass for species".
  const std::string with_mass =
      "Lattice=\"10 0 0 0 10 0 0 0 10\" Properties=species:S:1:pos:R:3:mass:R:1\n";
  m = error_of("mass0.xyz", "2\n" + with_mass + "Al 0 0 0 26.98\nAl 1 1 1 0\n");
  CHECK(m == path_of("mass0.xyz") + ":4: mass must be > 0 amu, got 0 (column 5, mass)");
  m = error_of("mass_neg.xyz", "1\n" + with_mass + "Al 0 0 0 -3\n");
  CHECK(m == path_of("mass_neg.xyz") + ":3: mass must be > 0 amu, got -3 (column 5, mass)");
}

TEST_CASE("parameter validation: types, ranges, choices, unknown keys, defaults") {
  const ParamSchema schema = {p_real("r", 1.0, 0.0, 2.0, "Å", "a length"),
                              p_int("n", 3, 1, {}, "", "a count"),
                              p_choice("mode", "a", {"a", "b"}, "a mode"),
                              p_real("req", std::nullopt, {}, {}, "eV", "required")};
  auto ok = validate_params(schema, {{"req", std::int64_t(2)}}, "E");
  CHECK(ok.get_real("r") == 1.0);
  CHECK(ok.get_real("req") == 2.0);  // integers are accepted as numbers
  CHECK(ok.get_int("n") == 3);
  auto msg = [&](std::map<std::string, ParamValue> given) {
    try {
      validate_params(schema, given, "E");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(msg({}) == "E: parameter 'req' (number) is required: required");
  CHECK(msg({{"req", 1.0}, {"rr", 1.0}}) ==
        "E: unknown parameter 'rr'; valid parameters: r, n, mode, req");
  CHECK(msg({{"req", 1.0}, {"r", 3.0}}) == "E: parameter 'r' = 3 Å is above its maximum 2 Å");
  CHECK(msg({{"req", 1.0}, {"n", 1.5}}) ==
        "E: parameter 'n' must be an integer, got a number (1.5)");
  CHECK(msg({{"req", 1.0}, {"mode", std::string("c")}}) ==
        "E: parameter 'mode' is \"c\"; valid values: a, b");
  CHECK(msg({{"req", std::string("x")}}) ==
        "E: parameter 'req' must be a number in eV, got a string (\"x\")");
}

TEST_CASE("Lua unit helpers convert into metal units") {
  const auto dir = test::temp_dir("units");
  const auto path = (dir / "u.lua").string();
  std::ofstream(path) << "box { lo = {0, 0, 0}, hi = {1 * units.nm, 2 * units.nm, 5 * units.A} }\n"
                         "simulation { dt = 2 * units.fs, steps = 1 }\n"
                         "assert(math.abs(5 * units.m_s - 0.05) < 1e-15)\n"
                         "assert(math.abs(160.2177 * units.GPa - 1.0) < 1e-6)\n"
                         "assert(math.abs(1 * units.g_cm3 - 0.6022140) < 1e-6)\n"
                         "engines { ForceReset {} }\n";
  LoadedScene s = load_scene(path, {});
  CHECK(s.scene->dt == test::rel(0.002, 1e-5));
  CHECK(s.scene->box.hi.isApprox(Vec3(10, 20, 5)));
  CHECK(units::kGPa * units::kEvPerA3ToGPa == test::rel(1.0, 1e-5));
}
