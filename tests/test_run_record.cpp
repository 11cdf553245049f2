// The run record's pieces (engine/app/run_record.hpp): JSON string escaping, which earlier files
// make a run refuse its folder, and the scene lookup by name (engine/app/scene_options.hpp).
// tests/run_record.sh runs mdsph and checks run.json itself.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/app/run_record.hpp"
#include "engine/app/scene_options.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/output_files.hpp"
#include "test_util.hpp"

using namespace mdsph;

TEST_CASE("json_string escapes quotes, backslashes and control characters, keeps UTF-8") {
  CHECK(json_string("plain") == "\"plain\"");
  CHECK(json_string("a\"b\\c") == "\"a\\\"b\\\\c\"");
  CHECK(json_string("tab\tnl\ncr\r") == "\"tab\\tnl\\ncr\\r\"");
  CHECK(json_string(std::string("\x01\x1f", 2)) == "\"\\u0001\\u001f\"");
  CHECK(json_string(std::string("nul\0x", 5)) == "\"nul\\u0000x\"");
  CHECK(json_string("Å and é") == "\"Å and é\"");  // UTF-8 bytes pass through
  CHECK(json_string("") == "\"\"");
}

TEST_CASE(
    "earlier_run_files: a lone run.json does not make a run refuse its folder; "
    "holds_nothing_but_a_record") {
  const auto dir = test::temp_dir("record_earlier");
  CHECK(earlier_run_files(dir).empty());
  CHECK(holds_nothing_but_a_record(dir));
  std::ofstream(dir / "run.json") << "{}\n";
  CHECK(holds_nothing_but_a_record(dir));
  std::ofstream(dir / "notes.txt") << "not an output\n";
  CHECK(earlier_run_files(dir).empty());
  CHECK_FALSE(holds_nothing_but_a_record(dir));
  CHECK_FALSE(holds_nothing_but_a_record(dir / "absent"));
  std::ofstream(dir / "history.csv") << "step\n0\n";
  const auto files = earlier_run_files(dir);
  REQUIRE(files.size() == 2);
  CHECK(files[0].filename() == "history.csv");
  CHECK(files[1].filename() == "run.json");
  std::filesystem::remove_all(dir);
}

TEST_CASE("resolve_scene_path: a path as given, with .lua added, or a shipped scene by name") {
  const auto dir = test::temp_dir("record_lookup");
  const auto mine = (dir / "mine.lua").string();
  std::ofstream(mine) << "-- mine\n";
  CHECK(resolve_scene_path(mine) == mine);
  CHECK(resolve_scene_path((dir / "mine").string()) == mine);
  const std::string shipped = test::source_path("scenes/lj_crystal.lua");
  CHECK(std::filesystem::equivalent(resolve_scene_path("lj_crystal"), shipped));
  CHECK(std::filesystem::equivalent(resolve_scene_path("lj_crystal.lua"), shipped));
  // A path with a folder is not looked up among the shipped scenes.
  CHECK_THROWS_AS(resolve_scene_path((dir / "lj_crystal").string()), ConfigError);
  try {
    resolve_scene_path("no_such_scene");
    FAIL("no error");
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    CHECK(m.find("cannot open scene file 'no_such_scene': not found") == 0);
    CHECK(m.find(test::source_path("scenes/no_such_scene.lua")) != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("is_series_file: a writer's numbered and final files, never a plain input file") {
  CHECK(is_series_file("atoms_000020.data", ".data"));
  CHECK(is_series_file("atoms_1234567.data", ".data"));
  CHECK(is_series_file("atoms_final.data", ".data"));
  CHECK(is_series_file("particles_000000.xyz", ".xyz"));
  CHECK_FALSE(is_series_file("atoms.data", ".data"));
  CHECK_FALSE(is_series_file("atoms_12345.data", ".data"));  // five digits
  CHECK_FALSE(is_series_file("_000020.data", ".data"));
  CHECK_FALSE(is_series_file("_final.data", ".data"));
  CHECK_FALSE(is_series_file("atoms_000020.data.bak", ".data"));
  CHECK_FALSE(is_series_file("atoms_000020.xyz", ".data"));
  const auto dir = test::temp_dir("record_series");
  std::ofstream(dir / "input.data") << "x\n";
  std::ofstream(dir / "atoms_final.data") << "x\n";
  const auto files = earlier_run_files(dir);
  REQUIRE(files.size() == 1);
  CHECK(files[0].filename() == "atoms_final.data");
}
