// Helpers for scene-level tests: load a scene from Lua text, run a scene file through the CLI and
// read its history, find an engine in a pipeline, zero crossings of a signal.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/app/cli.hpp"
#include "engine/core/pipeline.hpp"
#include "lua/scene_script.hpp"
#include "test_util.hpp"

namespace mdsph::test {

// Build a scene from Lua text; return it with its pipeline set up and the step-0 pass done.
struct Loaded {
  LoadedScene scene;
  std::unique_ptr<Pipeline> pipeline;
};

// The options of `--lua-path dir`: a scene may dofile/load_material the .lua files of `dir`.
inline SceneOptions lua_path_options(const std::string& dir) {
  SceneOptions o;
  o.lua_paths = {dir};
  return o;
}

// `options`: --set, --lua-path... as the command line would give them.
inline Loaded load_text(const std::string& name, const std::string& text, bool initialize = true,
                        const SceneOptions& options = {}) {
  const auto dir = temp_dir("sph_" + name);
  const auto path = (dir / (name + ".lua")).string();
  std::ofstream(path) << text;
  Loaded out{load_scene(path, options), nullptr};
  out.pipeline = std::make_unique<Pipeline>(std::move(out.scene.engines));
  out.scene.scene->dry_run = true;
  out.scene.scene->output_dir = dir;
  out.pipeline->setup(*out.scene.scene);
  if (initialize) out.pipeline->initialize(*out.scene.scene);
  return out;
}

// The engine called `name` in a pipeline, as its concrete type.
template <class E>
const E& engine(const Pipeline& p, const std::string& name) {
  for (const auto& e : p.engines())
    if (e->name() == name) return static_cast<const E&>(*e);
  throw std::logic_error("no engine " + name + " in the pipeline");
}

// Run a scene file with the CLI on one thread (REQUIRE exit 0) and return its history columns.
inline std::map<std::string, std::vector<double>> run_scene(const std::string& scene,
                                                            std::vector<std::string> sets) {
  const auto dir = temp_dir("sphscene_" + std::filesystem::path(scene).stem().string());
  std::vector<std::string> args = {"run",        source_path(scene), "--out",
                                   dir.string(), "--threads",        "1"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  std::ostringstream out, err;
  const int rc = run_cli(args, out, err);
  REQUIRE_MESSAGE(rc == 0, err.str());
  auto cols = read_csv(dir / "history.csv");
  std::filesystem::remove_all(dir);
  return cols;
}

// Times at which `y - y[0]` changes sign (linear interpolation).
inline std::vector<double> zero_crossings(const std::vector<double>& t,
                                          const std::vector<double>& y) {
  std::vector<double> c;
  for (std::size_t k = 1; k < y.size(); ++k) {
    const double a = y[k - 1] - y[0], b = y[k] - y[0];
    if (a * b < 0) c.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  return c;
}

}  // namespace mdsph::test
