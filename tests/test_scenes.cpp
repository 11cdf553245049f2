// Scene scripts: --set, plan, bad input (exit 2 with file:line), numerical failure (exit 3),
// and the "what a scene does not list costs nothing" rule.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "engine/app/cli.hpp"
#include "engine/core/errors.hpp"
#include "lua/scene_script.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

struct Result {
  int rc;
  std::string out, err;
};

Result cli(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int rc = run_cli(args, out, err);
  return {rc, out.str(), err.str()};
}

// A minimal valid scene, with `body` inserted before engines{}; `list` is the engine list.
std::string scene_text(const std::string& body, const std::string& list) {
  return "local a = 4.05996\n"                                   // 1
         "box { lo = {0, 0, 0}, hi = {3 * a, 3 * a, 3 * a} }\n"  // 2
         "fcc { a = a, cells = 3, mass = 26.9815 }\n"            // 3
         "simulation { dt = 0.001, steps = 5 }\n" +              // 4
         body +                                                  // 5...
         "engines {\n" +
         list + "}\n";
}

const std::string kGoodList =
    "  ForceReset {},\n  CellBinner { skin = 1.0 },\n  LJForce {},\n  Integrator {},\n";

std::string write_scene(const std::string& name, const std::string& text) {
  const auto dir = test::temp_dir("scene_" + name);
  const auto path = (dir / (name + ".lua")).string();
  std::ofstream(path) << text;
  return path;
}

// Run a bad scene: exit 2, message starts with the file and contains `line` and `what`.
void expect_bad(const std::string& name, const std::string& text, int line, const std::string& what,
                std::vector<std::string> extra = {}) {
  const std::string path = write_scene(name, text);
  std::vector<std::string> args = {"run", path, "--out", (test::temp_dir("out_" + name)).string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const Result r = cli(args);
  INFO("scene " << name << ": " << r.err);
  CHECK(r.rc == kExitBadInput);
  const std::string where = line > 0 ? path + ":" + std::to_string(line) + ":" : path + ":";
  CHECK(r.err.find(where) != std::string::npos);
  CHECK(r.err.find(what) != std::string::npos);
}

}  // namespace

TEST_CASE("bad scenes: each error class names file:line and exits with status 2") {
  const std::string list_start = scene_text("", "");
  // Line numbers: the engine list starts on line 6 (after 4 header lines + "engines {").
  expect_bad("unknown_key", scene_text("", "  ForceReset {},\n  CellBinner { skim = 1.0 },\n"), 7,
             "unknown parameter 'skim'; valid parameters: skin");
  expect_bad("wrong_type", scene_text("", "  ForceReset {},\n  LJForce { sigma = \"big\" },\n"), 7,
             "parameter 'sigma' must be a number");
  expect_bad("out_of_range", scene_text("", "  ForceReset {},\n  LJForce { cutoff = -2.0 },\n"), 7,
             "below its minimum");
  expect_bad("unknown_engine", scene_text("", "  ForceReset {},\n  LJForc {},\n"), 7,
             "unknown engine 'LJForc'; valid engines: ForceReset, CellBinner, LJForce");
  expect_bad(
      "misordered",
      scene_text("", "  CellBinner {},\n  LJForce {},\n  ForceReset {},\n  Integrator {},\n"), 7,
      "LJForce reads 'force', which is written only by ForceReset");
  expect_bad(
      "missing_binner", scene_text("", "  ForceReset {},\n  LJForce {},\n  Integrator {},\n"), 7,
      "LJForce reads 'neighbors', which neither the scene nor any engine in the list writes");
  expect_bad("bad_choice",
             scene_text("fcc { a = 4.0, cells = 1, mass = 1.0, kind = \"fluid\" }\n", kGoodList), 5,
             "fcc: parameter 'kind' is \"fluid\"; valid values: md, sph");
  expect_bad("builder_key",
             scene_text("velocities { temperature = 10.0, seed = 1, sed = 1 }\n", kGoodList), 5,
             "velocities: unknown parameter 'sed'; valid parameters: temperature, seed, group");
  expect_bad("unknown_global", scene_text("local x = undefined_thing + 1\n", kGoodList), 5,
             "unknown name 'undefined_thing'");
  expect_bad("lua_syntax", scene_text("local x = = 1\n", kGoodList), 5, "unexpected symbol");
  expect_bad("unknown_group",
             scene_text("",
                        "  ForceReset {},\n  CellBinner {},\n  LJForce {},\n"
                        "  Integrator { fixed = {\"bottom\"} },\n"),
             9, "unknown group 'bottom'");
  expect_bad("engine_not_listed", scene_text("local spare = History {}\n", kGoodList), 5,
             "History is created but not listed");
  // Counts and layer indices past the range of int (UBSan: the conversion was undefined).
  expect_bad("huge_cells",
             scene_text("fcc { a = 4.0, cells = {1e10, 1, 1}, mass = 1.0 }\n", kGoodList), 5,
             "fcc: cells must be at most 1000000 along every axis");
  expect_bad("huge_int_cells",
             scene_text("fcc { a = 4.0, cells = 4294967298, mass = 1.0 }\n", kGoodList), 5,
             "fcc: cells must be at most 1000000 along every axis");
  expect_bad("huge_layer",
             scene_text("select { layers = {0, 1e300}, group = \"top\" }\n", kGoodList), 5,
             "select: layers must be layer indices within +-10^9");
}

TEST_CASE("bad --set: undeclared name and wrong type exit with status 2") {
  const std::string text = "local p = params { cells = { 3, doc = \"cells\" }, hot = false }\n" +
                           scene_text("", kGoodList);
  expect_bad("set_undeclared", text, 0,
             "--set colour: the scene does not declare a parameter 'colour'",
             {"--set", "colour=red"});
  expect_bad("set_type_int", text, 1, "--set cells=2.5: expected an integer",
             {"--set", "cells=2.5"});
  expect_bad("set_type_bool", text, 1, "--set hot=yes: expected true or false",
             {"--set", "hot=yes"});
}

TEST_CASE("params{}: choices, unset, presets and renamed parameters; plan prints final values") {
  // Line 1 declares the parameters; the scene derives `window` from `every` when it is unset.
  const std::string params =
      "local p = params { size = { \"small\", choices = { \"small\", \"big\" } },\n"          // 1
      "  cells = { unset, type = \"integer\", doc = \"cells\" },\n"                           // 2
      "  every = { 10 }, window = { unset, type = \"integer\" },\n"                           // 3
      "  mode = { \"a\", choices = { \"a\", \"b\" }, replaced = { old = \"mode=b\" } },\n"    // 4
      "  presets = { size = { small = { cells = 2 }, big = { cells = 3, every = 20 } } },\n"  // 5
      "  renamed = { n = \"cells\" } }\n"                                                     // 6
      "p.window = p.window or p.every\n"                                                      // 7
      "assert(math.type(p.cells) == \"integer\")\n";                                          // 8
  const std::string body =
      "box { lo = {0, 0, 0}, hi = {p.cells * 4.05996, p.cells * 4.05996, p.cells * 4.05996} }\n"
      "fcc { a = 4.05996, cells = p.cells, mass = 26.9815 }\n"
      "simulation { dt = 0.001, steps = 5 }\n"
      "engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }\n";
  const std::string path = write_scene("params_presets", params + body);
  {  // The preset fills what --set did not give; the scene's derived value is shown as such.
    const Result r = cli({"plan", path});
    REQUIRE_MESSAGE(r.rc == 0, r.err);
    CHECK(r.out.find("particles: 32 ") != std::string::npos);
    CHECK(r.out.find("  cells = 2   [preset size=small]") != std::string::npos);
    CHECK(r.out.find("  window = 10   [scene]") != std::string::npos);
    CHECK(r.out.find("  size = \"small\"   [default]   one of small big") != std::string::npos);
  }
  {
    const Result r = cli({"plan", path, "--set", "size=big", "--set", "cells=1"});
    REQUIRE_MESSAGE(r.rc == 0, r.err);
    CHECK(r.out.find("particles: 4 ") != std::string::npos);  // --set beats the preset
    CHECK(r.out.find("  cells = 1   [--set]") != std::string::npos);
    CHECK(r.out.find("  every = 20   [preset size=big; default 10]") != std::string::npos);
    CHECK(r.out.find("  window = 20   [scene]") != std::string::npos);
  }
  expect_bad("params_choice", params + body, 1,
             "--set size=huge: size = huge is not valid; valid values: small, big",
             {"--set", "size=huge"});
  expect_bad("params_renamed", params + body, 1,
             "--set n: this parameter has been renamed; use cells", {"--set", "n=3"});
  expect_bad("params_replaced", params + body, 1,
             "--set mode=old: this value has been replaced; use mode=b", {"--set", "mode=old"});
  expect_bad("params_unset_type", "local p = params { x = { unset } }\n" + body, 1,
             "params: 'x' has no default: give its type");
  expect_bad("params_bad_preset",
             "local p = params { s = { \"a\", choices = { \"a\" } }, y = 1,\n"
             "  presets = { s = { a = { z = 2 } } } }\n" +
                 body,
             1, "params: presets.s.a.z: no parameter 'z' is declared");
  expect_bad("params_default_choice",
             "local p = params { s = { \"c\", choices = { \"a\" } } }\n" + body, 1,
             "params: s = c is not valid; valid values: a");
}

TEST_CASE("sph_solid{}: the SPH engines of a solid, and its keys checked") {
  const std::string sph = "sph { spacing = 2.5, rho0 = 1.6 }\n";
  {  // updated: SPHDensity, SPHStress (corrected gradient by default), SPHForce
    const std::string text =
        scene_text(sph,
                   "  ForceReset {}, CellBinner {},\n"
                   "  sph_solid { formulation = \"updated\", material = materials.saitoh2010 },\n"
                   "  Integrator {},\n");
    LoadedScene loaded = load_scene(write_scene("sph_solid_updated", text), {});
    std::vector<std::string> names;
    for (const auto& e : loaded.engines) names.push_back(e->name());
    CHECK(names == std::vector<std::string>{"ForceReset", "CellBinner", "SPHDensity", "SPHStress",
                                            "SPHForce", "Integrator"});
    CHECK(loaded.engines[3]->params().get_bool("correction"));
    CHECK_FALSE(loaded.engines[4]->params().get_bool("correction"));
  }
  {  // total with a bridge: SPHDensity (the atoms' densities), TLSPH, BridgeForce
    const std::string text = scene_text(
        sph,
        "  ForceReset {}, CellBinner {},\n"
        "  sph_solid { formulation = \"total\", material = materials.saitoh2010,\n"
        "              hourglass_stiffness = 3, bridge = { ghost_correction = \"current\" } },\n"
        "  Integrator {},\n");
    LoadedScene loaded = load_scene(write_scene("sph_solid_total", text), {});
    REQUIRE(loaded.engines.size() == 6);
    CHECK(loaded.engines[2]->name() == "SPHDensity");
    CHECK(loaded.engines[3]->name() == "TLSPH");
    CHECK(loaded.engines[3]->params().get_real("hourglass") == 3.0);
    CHECK(loaded.engines[4]->name() == "BridgeForce");
    CHECK(loaded.engines[4]->params().get_string("ghost_correction") == "current");
  }
  expect_bad("sph_solid_key",
             scene_text(sph,
                        "  sph_solid { formulation = \"total\", material = materials.saitoh2010,"
                        " colour = 1 },\n"),
             7, "sph_solid: unknown key 'colour'");
  expect_bad("sph_solid_mix",
             scene_text(sph,
                        "  sph_solid { formulation = \"total\", material = materials.saitoh2010,"
                        " correction = \"full\" },\n"),
             7, "sph_solid: correction applies to formulation = updated, not total");
}

TEST_CASE("bad extended-XYZ input names the data file line") {
  const auto dir = test::temp_dir("bad_xyz");
  const auto xyz = (dir / "bad.xyz").string();
  std::ofstream(xyz) << "2\nLattice=\"10 0 0 0 10 0 0 0 10\" pbc=\"T T T\"\nAl 0 0 0\nAl 1.0 x 2\n";
  const Result r = cli({"run", test::source_path("scenes/md_from_xyz.lua"), "--set", "input=" + xyz,
                        "--out", (dir / "out").string()});
  CHECK(r.rc == kExitBadInput);
  CHECK(r.err.find(xyz + ":4: column 3 is not a number") != std::string::npos);
  CHECK(r.err.find("md_from_xyz.lua:") != std::string::npos);
}

TEST_CASE("numerical failure: coincident atoms stop the run with status 3") {
  const std::string text =
      "box { lo = {0, 0, 0}, hi = {20, 20, 20} }\n"
      "fcc { a = 10.0, cells = 1, mass = 26.98 }\n"
      "fcc { a = 10.0, cells = 1, mass = 26.98 }\n"  // the same 4 sites again
      "simulation { dt = 0.001, steps = 3 }\n"
      "engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {} }\n";
  const std::string path = write_scene("coincident", text);
  const Result r = cli({"run", path, "--out", test::temp_dir("out_coincident").string()});
  CHECK(r.rc == kExitNumerical);
  CHECK(r.err.find("step 0, particle id 0, engine LJForce") != std::string::npos);
}

TEST_CASE("--set overrides scene parameters and plan shows them") {
  const Result r = cli({"plan", test::source_path("scenes/lj_crystal.lua"), "--set", "cells=3",
                        "--set", "temperature=50.5"});
  REQUIRE_MESSAGE(r.rc == 0, r.err);
  CHECK(r.out.find("particles: 108 (108 MD atoms, 0 SPH particles)") != std::string::npos);
  CHECK(r.out.find("temperature = 50.5 K   [--set; default 20]") != std::string::npos);
  CHECK(r.out.find("1. ForceReset") != std::string::npos);
  CHECK(r.out.find("3. LJForce") != std::string::npos);
  CHECK(r.out.find("runs: every 100 steps from step 0") != std::string::npos);
}

TEST_CASE("a pure MD scene allocates no SPH field and plan lists none") {
  SceneOptions opt;
  opt.sets["cells"] = "2";
  LoadedScene loaded = load_scene(test::source_path("scenes/lj_crystal.lua"), opt);
  Pipeline p(std::move(loaded.engines));
  loaded.scene->dry_run = true;
  p.setup(*loaded.scene);
  // Exactly the core fields plus the two optional LJ outputs that the writers read.
  const std::vector<std::string> expected = {
      "force", "group", "id", "kind", "mass", "position", "potential_energy", "stress", "velocity"};
  CHECK(loaded.scene->particles.allocated() == expected);
  const Result r = cli({"plan", test::source_path("scenes/lj_crystal.lua"), "--set", "cells=2"});
  REQUIRE(r.rc == 0);
  const auto line_start = r.out.find("particle fields allocated:");
  REQUIRE(line_start != std::string::npos);
  const std::string line = r.out.substr(line_start, r.out.find('\n', line_start) - line_start);
  CHECK(line ==
        "particle fields allocated: force group id kind mass position potential_energy "
        "stress velocity");
  // No SPH field in the plan's field lines (the Watchdog's parameters density_min and
  // density_max are parameter lines, "name = value", and do not count).
  std::istringstream lines(r.out);
  std::string fields;
  for (std::string l; std::getline(lines, l);)
    if (l.find(" = ") == std::string::npos) fields += l + "\n";
  for (const char* sph :
       {"density", "pressure", "plastic_strain", "deviatoric", "velocity_gradient"})
    CHECK(fields.find(sph) == std::string::npos);
}

TEST_CASE("optional LJ outputs are allocated only when some engine reads them") {
  const std::string text = scene_text("", kGoodList);  // no writer: nobody reads energy or stress
  const std::string path = write_scene("no_outputs", text);
  LoadedScene loaded = load_scene(path, {});
  Pipeline p(std::move(loaded.engines));
  loaded.scene->dry_run = true;
  p.setup(*loaded.scene);
  CHECK_FALSE(loaded.scene->particles.has("potential_energy"));
  CHECK_FALSE(loaded.scene->particles.has("stress"));
}
