// Pipeline: the scene's ordered engine list, checked and run.
//
// setup() lets every engine declare its fields and resources (seeing the scene's SPH settings),
// checks that every field or resource an engine reads is written earlier in the list (or by the
// scene when it built the particles), allocates exactly the fields that are used, collects the
// neighbour cutoff, and sets up each engine. A ConfigError from an engine's declare, setup or
// step carries the engine's name and scene file:line. run() is the step loop; per-engine timing is
// always on. When an engine's step permuted the particles (ParticleStore::permutations() changed:
// CellBinner's spatial sort), every engine's reordered() runs before the next engine does.
#pragma once

#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/scene.hpp"

namespace mdsph {

class Pipeline {
 public:
  explicit Pipeline(std::vector<std::unique_ptr<Engine>> engines);

  void setup(Scene& scene);  // throws ConfigError
  // Names of the output folder that no engine may write (run.json, checkpoints...), each with
  // the sentence saying who keeps it there; checked in setup() like the engines' own files.
  void reserve_files(std::vector<std::pair<std::string, std::string>> names) {
    reserved_files_ = std::move(names);
  }
  // Every file name or pattern the engines declared (FieldAccess::writes_file), in list order.
  std::vector<std::string> output_files() const;
  // Compute the initial state (the step-0 pass: forces, first outputs). run() calls it if needed.
  void initialize(Scene& scene);
  // Advance up to `steps` steps, then let every engine finish. `after_step` is called after
  // every step; when it returns false the run stops there (a signal). Returns the steps done.
  long run(Scene& scene, long steps, const std::function<bool(Scene&)>& after_step = {});

  // Checkpoints (engine/io/checkpoint.hpp): every engine's persist(), in list order, saving
  // or loading as `io` does.
  void persist_state(Scene& scene, StateIO& io);
  // Restart, after setup(): the scene and store were loaded from the checkpoint, whose particle
  // order is new_index_of_old[setup index]; the engines remap their setup-time data to it, then
  // load their state. The step-0 pass is not run again.
  void restore_state(Scene& scene, StateIO& io, const std::vector<std::int32_t>& new_index_of_old);

  void print_plan(std::ostream& os, const Scene& scene) const;
  void print_timing(std::ostream& os) const;

  const std::vector<std::unique_ptr<Engine>>& engines() const { return engines_; }
  double seconds(std::size_t engine) const { return timing_[engine].ns * 1e-9; }
  long calls(std::size_t engine) const { return timing_[engine].calls; }  // step() calls timed

 private:
  struct Timing {
    long calls = 0;
    double ns = 0;
  };
  void declare(const Scene& scene);
  void check_history_columns(const Scene& scene) const;  // observables vs History's columns
  void check_wiring() const;  // one owner per field, output file and pair interaction
  void pass(Scene& scene, bool pre);
  void moved(Scene& scene);  // after an engine that moved particles
  void update_demand(Scene& scene);
  void reordered(Scene& scene);  // calls Engine::reordered of every engine

  std::vector<std::unique_ptr<Engine>> engines_;
  std::vector<FieldAccess> access_;
  std::vector<char> moves_;  // per engine: declares writes("position") (Scene::position_version)
  std::vector<std::vector<std::string>> resolved_optional_;  // optional reads found at setup
  std::vector<Timing> timing_;
  // For each provided field: the engines that read it (indices), to set demand flags per step.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> consumers_;
  bool initial_done_ = false;
  std::vector<std::pair<std::string, std::string>> reserved_files_;
};

// True when declared output names `a` and `b` (names or NNNNNN patterns, FieldAccess::writes_file)
// can name the same file: equal, or a name that is an instance of the other's pattern.
bool output_names_overlap(const std::string& a, const std::string& b);

}  // namespace mdsph
