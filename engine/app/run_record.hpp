// run.json: the record of one `mdsph run` in its output folder — the command line, the scene
// and its hash, every parameter with its value and source, the build (version, commit, build
// type), threads, start and end time (UTC), wall and CPU seconds, the engines' timing table,
// the steps, the restart source and the exit status with its message (docs/outputs.md).
//
// run_command creates one before loading the scene; the record is written on success and, when
// the run fails after its scene loaded, with the failure's status and message. It is written
// only into a folder the run may write: one the run accepted (prepare_output_folder), or, for a
// failure before that, a folder that holds nothing but a run.json (the empty folder the run
// created, or the record of an earlier run that failed the same way) and that is not a restart's
// folder. So the record of a run that refused its folder never replaces an earlier run's, and a
// failure never puts run.json into a folder of other files (a mistyped --out or --restart).
#pragma once

#include <chrono>
#include <ctime>
#include <exception>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/app/scene_options.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/output_folder.hpp"

namespace mdsph {

class Pipeline;
struct Scene;

// The earlier run's files in `dir` that make a fresh run refuse the folder (earlier_outputs of
// output_files.hpp), except a lone run.json: the record of a run that wrote no other file (it
// failed at setup) is replaced by the next run's.
std::vector<std::filesystem::path> earlier_run_files(const std::filesystem::path& dir);
// True when `dir` is a folder with no entry other than run.json and mdsph's lock and manifest.
bool holds_nothing_but_a_record(const std::filesystem::path& dir);

// `text` as a JSON string literal, quotes included: ", \ and control characters escaped, other
// bytes (UTF-8) passed through.
std::string json_string(std::string_view text);

class RunRecord {
 public:
  explicit RunRecord(const SceneArgs& args);

  // The scene loaded: its parameters and identity (hash, threads), its scene and pipeline
  // (which must outlive the record's last write).
  void loaded(const LoadedScene& scene, const RunIdentity& id, const Scene& s, const Pipeline& p);
  // The output folder was accepted (earlier files cleared or none, or a restart): the record
  // may be written there from now on, whatever happens.
  void folder_accepted() { writable_ = true; }
  // The run holds the output folder's lock: the record may be written there (into a folder the
  // run could not lock, another run's perhaps, it never is), its name claimed in the manifest.
  void locked(OutputFolder& folder) { folder_ = &folder; }
  // The first step of the loop is known (0, or the checkpoint's step on a restart).
  void started_at(long step) { first_step_ = step; }
  void set_message(std::string message) { message_ = std::move(message); }

  // Write run.json with `status`. Throws IOError when it cannot be written.
  void write(int status);
  // After a failure (the exception in flight): write run.json with the failure's status and
  // message when the folder may be written; a failure to write goes to `err` and is not thrown.
  void write_failure(const std::exception_ptr& e, std::ostream& err) noexcept;

 private:
  std::string json(int status) const;

  const SceneArgs& args_;
  std::string start_time_;
  std::chrono::steady_clock::time_point start_;
  double cpu_start_ = 0;
  const LoadedScene* loaded_ = nullptr;
  RunIdentity id_;
  const Scene* scene_ = nullptr;
  const Pipeline* pipeline_ = nullptr;
  std::optional<long> first_step_;
  std::string message_ = "completed";
  bool writable_ = false;
  OutputFolder* folder_ = nullptr;
};

}  // namespace mdsph
