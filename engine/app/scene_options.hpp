// The command-line options that `mdsph run` and `mdsph plan` share: --out, --steps,
// --set NAME=VALUE (repeatable), --threads, --lua-path DIR (repeatable) and --trust-scene, read
// into a SceneArgs, and the loading of the scene they name.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lua/scene_script.hpp"

namespace boost::program_options {
class options_description;
class variables_map;
}  // namespace boost::program_options

namespace mdsph {

struct SceneArgs {
  std::string scene_path;                 // as found by resolve_scene_path
  std::vector<std::string> command_line;  // "mdsph" and its arguments, for run.json
  SceneOptions options;  // --set NAME=VALUE..., --steps N, --lua-path DIR..., --trust-scene
  std::filesystem::path out_dir;  // --out DIR, default out/<scene file name without .lua>
  int threads = 0;                // --threads N; 0: OpenMP's default (all cores)
  // `mdsph run` only:
  long checkpoint_every = 0;                     // --checkpoint-every N (steps; 0 = off)
  std::optional<std::filesystem::path> restart;  // --restart CHECKPOINT
  bool overwrite = false;                        // --overwrite: clear an earlier run's files
};

// Adds --checkpoint-every, --restart and --overwrite (the options of `mdsph run` alone).
void add_run_options(boost::program_options::options_description& opts);

// --threads accepts 1 .. kThreadsPerCore x the cores OpenMP sees (max_threads()): more threads
// than that only oversubscribe, and absurd counts crash the OpenMP runtime.
inline constexpr int kThreadsPerCore = 4;
int max_threads();

// Adds --out, --steps, --set, --threads, --lua-path and --trust-scene to `opts` (in that order:
// --help lists them so).
void add_scene_options(boost::program_options::options_description& opts);
// Adds --lua-path DIR (repeatable) and --trust-scene: what the scene's dofile/loadfile may read
// (lua/sandbox.cpp). `mdsph batch` adds them too and passes them on to its runs.
void add_lua_options(boost::program_options::options_description& opts);
void read_lua_options(const boost::program_options::variables_map& vm, SceneOptions& options);

// The scene file a command names: `given` when that file exists (or, without an extension,
// `given`.lua); otherwise, for a bare name such as `nanoindent` or `nanoindent.lua`, the shipped
// scene of that name (build_info.hpp: shipped_scene_dirs). ConfigError listing every place
// looked at when none exists.
std::string resolve_scene_path(const std::string& given);

// The options above as given in `vm`, for the scene file `scene_path` (resolved). ConfigError on a
// --set without NAME=VALUE or --threads outside 1..max_threads().
SceneArgs scene_args(const std::string& scene_path,
                     const boost::program_options::variables_map& vm);

// Sets the OpenMP thread count (when --threads was given) and loads the scene script with the
// --set and --steps overrides (lua/scene_script.hpp).
LoadedScene load_scene(const SceneArgs& args);

}  // namespace mdsph
