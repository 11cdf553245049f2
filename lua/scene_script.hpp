// Loading a Lua scene script into a Scene and an engine list.
//
// The script runs once, top to bottom, in a fresh Lua state with the prelude (units, material
// constants) and the mdsph functions (params, box, simulation, fcc, select, velocities,
// read_xyz, engines, and one constructor per registered engine). Every error becomes a
// ConfigError whose message starts with the scene's file:line.
#pragma once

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
};

struct DeclaredParam {
  std::string name;
  ParamValue value;     // after --set
  ParamValue fallback;  // the scene's default
  std::string unit, doc;
};

struct LoadedScene {
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::vector<std::unique_ptr<Engine>> engines;
  long steps = 0;
  std::vector<DeclaredParam> params;
};

LoadedScene load_scene(const std::string& path, const SceneOptions& options);

}  // namespace mdsph
