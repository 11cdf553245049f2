// Loading a Lua scene script into a Scene and an engine list.
//
// The script runs once, top to bottom, in a fresh Lua state with the prelude (units, material
// constants) and the mdsph functions (params, box, simulation, fcc, select, velocities,
// read_xyz, engines, and one constructor per registered engine). Every error becomes a
// ConfigError whose message starts with the scene's file:line. The scene reaches no file beyond
// what these functions read, and the .lua files of dofile/loadfile under lua_roots (text only).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/params.hpp"
#include "engine/core/scene.hpp"

namespace mdsph {

struct SceneOptions {
  std::map<std::string, std::string> sets;  // --set name=value
  std::optional<long> steps;                // --steps N
  // The folders whose .lua files dofile/loadfile (and load_material) may read besides the
  // scene's own folder and the shipped scenes' folders: --lua-path DIR (repeatable).
  std::vector<std::string> lua_paths;
  bool trust_scene = false;  // --trust-scene: dofile/loadfile may read any .lua file
};

// The folders a scene's dofile/loadfile may read, canonical, each with why it is allowed ("the
// scene's folder", "shipped scenes", "--lua-path"), for `scene_path` and `options`. ConfigError
// when a --lua-path is not a folder.
struct LuaRoot {
  std::filesystem::path dir;
  std::string why;
};
std::vector<LuaRoot> lua_roots(const std::string& scene_path, const SceneOptions& options);

// A parameter the scene declared with params{}, with the value the run uses.
struct DeclaredParam {
  std::string name;
  ParamValue value;           // final value (valid when has_value)
  ParamValue fallback;        // the scene's default (valid when has_fallback)
  bool has_value = false;     // false: unset, the scene runs without it
  bool has_fallback = false;  // false: declared without a default (unset)
  std::string unit, doc;
  std::vector<std::string> choices;             // the valid values, when restricted
  std::map<std::string, std::string> replaced;  // old value -> what to write instead
  std::string source;  // where the value came from: default, --set, preset NAME=VALUE, scene, unset
};

struct LoadedScene {
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::vector<std::unique_ptr<Engine>> engines;
  long steps = 0;
  std::vector<DeclaredParam> params;
  // Warnings of the builder calls ("path:line: skipped the Pair Coeffs section ..."), which the
  // commands print (run: on stderr, plan: in its listing).
  std::vector<std::string> warnings;
  // Lines the scene reported with note("...") (what it derived: an adaptive model's MD region and
  // levels), which `mdsph plan` prints.
  std::vector<std::string> notes;
};

LoadedScene load_scene(const std::string& path, const SceneOptions& options);

// A scene-building function (box, fcc, select, ...): its table is validated against `schema` by
// the same machinery as an engine's parameters, and `mdsph engines` documents it.
struct SceneFunction {
  std::string name, doc;
  ParamSchema schema;
};
const std::vector<SceneFunction>& scene_functions();

}  // namespace mdsph
