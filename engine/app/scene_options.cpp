#include "engine/app/scene_options.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <omp.h>
#include <boost/program_options.hpp>

#include "engine/app/build_info.hpp"
#include "engine/core/errors.hpp"

namespace po = boost::program_options;

namespace mdsph {

int max_threads() {
  return kThreadsPerCore * std::max(1, omp_get_num_procs());
}

void add_lua_options(po::options_description& opts) {
  opts.add_options()("lua-path", po::value<std::vector<std::string>>()->composing(),
                     "a folder whose .lua files the scene may read with dofile/loadfile/"
                     "load_material, besides its own folder and the shipped scenes' (repeatable)")(
      "trust-scene",
      "let the scene's dofile/loadfile/load_material read .lua files anywhere (still Lua source "
      "text only)");
}

void read_lua_options(const po::variables_map& vm, SceneOptions& options) {
  if (vm.count("lua-path")) options.lua_paths = vm["lua-path"].as<std::vector<std::string>>();
  options.trust_scene = vm.count("trust-scene") > 0;
}

void add_scene_options(po::options_description& opts) {
  opts.add_options()("out,o", po::value<std::string>(), "output folder (default out/<scene name>)")(
      "steps,n", po::value<long>(), "number of steps (overrides the scene)")(
      "set,s", po::value<std::vector<std::string>>()->composing(),
      "override a scene parameter: --set name=value (repeatable)")(
      "threads,t", po::value<int>(), "OpenMP threads (default: all cores)");
  add_lua_options(opts);
}

void add_run_options(po::options_description& opts) {
  opts.add_options()("checkpoint-every", po::value<long>(),
                     "run: keep a checkpoint of every N-th step (and of the last) in the output "
                     "folder, checkpoint.mdsph (default 0 = off)")(
      "restart", po::value<std::string>(),
      "run: continue the run of a checkpoint (same scene and --set values; --steps is the last "
      "step)")("overwrite", "run: remove an earlier run's files from the output folder first");
}

std::string resolve_scene_path(const std::string& given) {
  namespace fs = std::filesystem;
  std::vector<fs::path> tried;
  auto exists = [&tried](const fs::path& p) {
    tried.push_back(p);
    std::error_code ec;
    return fs::exists(p, ec);
  };
  const fs::path path(given);
  const bool add_lua = path.extension() != ".lua";
  if (exists(path)) return given;
  if (add_lua && exists(fs::path(given + ".lua"))) return given + ".lua";
  if (!path.has_parent_path() && !given.empty())
    for (const auto& dir : scene_search_dirs()) {
      if (exists(dir / path)) return (dir / path).string();
      if (add_lua && exists(dir / (given + ".lua"))) return (dir / (given + ".lua")).string();
    }
  std::string where;
  for (const auto& p : tried) where += (where.empty() ? "" : ", ") + p.string();
  throw ConfigError("cannot open scene file '" + given + "': not found (looked for " + where +
                    "; `mdsph scenes` lists the shipped scenes)");
}

SceneArgs scene_args(const std::string& scene_path, const po::variables_map& vm) {
  SceneArgs a;
  a.scene_path = resolve_scene_path(scene_path);
  if (vm.count("set"))
    for (const auto& kv : vm["set"].as<std::vector<std::string>>()) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw ConfigError("--set expects NAME=VALUE, got '" + kv + "'");
      a.options.sets[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
  if (vm.count("steps")) a.options.steps = vm["steps"].as<long>();
  read_lua_options(vm, a.options);
  (void)lua_roots(a.scene_path, a.options);  // a --lua-path that is not a folder: refused here
  if (vm.count("threads")) {
    a.threads = vm["threads"].as<int>();
    const int most = max_threads();
    if (a.threads < 1 || a.threads > most)
      throw ConfigError("--threads " + std::to_string(a.threads) + " is out of range: valid 1.." +
                        std::to_string(most) + " (" + std::to_string(kThreadsPerCore) + " x the " +
                        std::to_string(omp_get_num_procs()) + " cores of this machine)");
  }
  if (vm.count("checkpoint-every")) {
    a.checkpoint_every = vm["checkpoint-every"].as<long>();
    if (a.checkpoint_every < 0)
      throw ConfigError("--checkpoint-every must be 0 (off) or a number of steps, got " +
                        std::to_string(a.checkpoint_every));
  }
  if (vm.count("restart")) a.restart = std::filesystem::path(vm["restart"].as<std::string>());
  a.overwrite = vm.count("overwrite") > 0;
  if (a.restart && a.overwrite)
    throw ConfigError(
        "--restart continues a run in its folder; it cannot be combined with "
        "--overwrite");
  // A restart continues in its checkpoint's folder unless --out names another.
  const std::filesystem::path restart_dir =
      a.restart ? (a.restart->has_parent_path() ? a.restart->parent_path() : ".") : "";
  a.out_dir = vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>())
              : a.restart     ? restart_dir
                          : std::filesystem::path("out") / std::filesystem::path(scene_path).stem();
  return a;
}

LoadedScene load_scene(const SceneArgs& args) {
  if (args.threads > 0) omp_set_num_threads(args.threads);
  return load_scene(args.scene_path, args.options);
}

}  // namespace mdsph
