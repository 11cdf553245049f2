// `mdsph run SCENE.lua`: the simulation itself, with a progress line, checkpoints, the handling
// of SIGINT/SIGTERM, and the timing summary.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>
#include <system_error>

#include <omp.h>
#include <unistd.h>

#include "engine/app/commands.hpp"
#include "engine/app/progress.hpp"
#include "engine/app/run_record.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/pipeline.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/output_files.hpp"
#include "engine/io/output_folder.hpp"

namespace mdsph {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
}

// SIGINT and SIGTERM end the run after the current step, with complete files (and a checkpoint
// when checkpointing is on). A second signal of the same kind kills at once (SA_RESETHAND).
class StopSignals {
 public:
  StopSignals() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

RunIdentity identity(const SceneArgs& args, const LoadedScene& loaded) {
  RunIdentity id;
  id.scene_name = std::filesystem::path(args.scene_path).filename().string();
  std::ifstream in(args.scene_path, std::ios::binary);
  id.scene_hash = fnv1a_hex(
      std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  for (const auto& p : loaded.params)
    id.params.emplace_back(p.name, p.has_value ? to_string(p.value) : std::string("(unset)"));
  id.steps = loaded.steps;
  id.threads = omp_get_max_threads();
  id.version = MDSPH_VERSION;
  return id;
}

std::string names_of(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t k = 0; k < names.size() && k < 3; ++k) s += (k ? ", " : "") + names[k];
  if (names.size() > 3) s += ", ... (" + std::to_string(names.size()) + " files)";
  return s;
}

// The output folder, locked: a fresh run into a folder that holds an earlier run's files (those
// its manifest lists) is refused, or (--overwrite) exactly those files are removed first, so no
// old VTU lingers beside a new collection; a restart keeps them. Then no file this run will
// write may be taken by a file the manifest does not list: mdsph writes over no file of its
// user's. `planned` are the engines' output names and patterns.
void prepare_output_folder(const SceneArgs& args, OutputFolder& folder,
                           const std::vector<std::string>& planned, std::ostream& err) {
  const auto& dir = args.out_dir;
  if (args.restart) {
    if (!folder.has_manifest())
      throw ConfigError("--restart: " + dir.string() + " has no " + kManifestFile +
                        ", the list of the files the checkpointed run wrote there: without it "
                        "mdsph cannot tell the run's files from others; give the --out of the "
                        "checkpointed run");
    if (const std::size_t n = folder.remove_temporaries())
      err << "mdsph: removed " << n << " temporary file(s) a killed run left in " << dir.string()
          << "\n";
    return;
  }
  std::vector<std::string> earlier = folder.present();
  std::sort(earlier.begin(), earlier.end());
  // A lone run.json is the record of a run that failed at setup: replaced without a word.
  const bool only_record = earlier.size() == 1 && earlier.front() == kRunRecordFile;
  if (!earlier.empty() && !args.overwrite && !only_record)
    throw ConfigError("output folder " + dir.string() + " holds files of an earlier run (" +
                      names_of(earlier) +
                      "): give --overwrite to replace them, --out for another folder, or "
                      "--restart " +
                      (dir / kCheckpointFile).string() + " to continue that run");
  // Files of this run's names (or series) that are not mdsph's: refused before anything is
  // removed.
  std::vector<std::string> mine = planned;
  mine.push_back(kRunRecordFile);
  if (args.checkpoint_every > 0) mine.push_back(kCheckpointFile);
  std::error_code ec;
  const auto looks_earlier = earlier_outputs(dir);
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::string name = entry.path().filename().string();
    const bool tmp = name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0;
    const std::string base = tmp ? name.substr(0, name.size() - 4) : name;
    if (folder.wrote(base)) continue;  // the earlier run's: removed below (--overwrite)
    for (const auto& m : mine) {
      if (!output_names_overlap(base, m)) continue;
      refuse_non_regular(entry.path());  // a link or a folder: said as such
      const bool old = std::find(looks_earlier.begin(), looks_earlier.end(), entry.path()) !=
                       looks_earlier.end();
      throw ConfigError(
          entry.path().string() + " is a file this run would write (" + m +
          "), but it is not one mdsph wrote there (" + kManifestFile +
          " does not list it): mdsph never overwrites or removes a file it did not write" +
          (old ? " (it looks like the output of a run of an mdsph that kept no manifest: "
                 "remove it by hand if it is no longer needed)"
               : "") +
          "; move it away, or give the writer another name or the run another --out");
    }
  }
  if (!earlier.empty())
    folder.remove_written();
  else
    folder.start_afresh();
}

// The run of a loaded scene; run_command writes its record.
int run_loaded(const SceneArgs& args, LoadedScene& loaded, Pipeline& pipeline,
               const RunIdentity& id, RunRecord& record, std::unique_ptr<OutputFolder>& locked,
               std::ostream& out, std::ostream& err) {
  Scene& scene = *loaded.scene;
  const std::filesystem::path& out_dir = args.out_dir;

  std::optional<Checkpoint> checkpoint;
  if (args.restart) {
    checkpoint = read_checkpoint(*args.restart);
    for (const auto& w : check_identity(checkpoint->id, id)) err << "mdsph: warning: " << w << "\n";
    if (loaded.steps <= checkpoint->id.step)
      throw ConfigError("--restart: the checkpoint is of step " +
                        std::to_string(checkpoint->id.step) + " and this run ends at step " +
                        std::to_string(loaded.steps) +
                        " (the scene's steps or --steps): no step is left to run; give --steps "
                        "above " +
                        std::to_string(checkpoint->id.step));
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec)
    throw ConfigError("cannot create output folder " + out_dir.string() + ": " + ec.message());
  // The folder's lock, held to the end of the run: a second run or batch here is refused now.
  std::string note;
  std::string command;
  for (const auto& a : args.command_line) command += (command.empty() ? "" : " ") + a;
  locked = std::make_unique<OutputFolder>(out_dir, command, note);
  OutputFolder& folder = *locked;
  if (!note.empty()) err << "mdsph: " << note << "\n";
  record.locked(folder);
  scene.output_dir = out_dir;
  scene.restarting = checkpoint.has_value();
  // Writes no file: a scene refused here leaves an earlier run's files untouched (its run.json
  // goes only into a folder without them: RunRecord::write_failure).
  pipeline.setup(scene);
  prepare_output_folder(args, folder, pipeline.output_files(), err);
  scene.outputs = &folder;
  record.folder_accepted();
  struct Release {  // the scene outlives the folder object
    Scene& s;
    ~Release() { s.outputs = nullptr; }
  } release{scene};
  err << "mdsph: " << args.scene_path << ": " << scene.particles.size() << " particles, "
      << loaded.steps << " steps of " << scene.dt << " ps, " << omp_get_max_threads()
      << " threads (" << (args.threads > 0 ? "--threads" : "default: all cores")
      << ", OMP_WAIT_POLICY "
      << (std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "unset")
      << "), output in " << out_dir.string() << "\n";
  Progress progress(err, &err == &std::cerr && isatty(STDERR_FILENO));
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  if (checkpoint) {
    restore_checkpoint(*checkpoint, scene, pipeline);
    checkpoint.reset();
    err << "mdsph: restarted from " << args.restart->string() << " at step " << scene.step
        << " (t = " << scene.time << " ps)\n";
  } else {
    pipeline.initialize(scene);
  }
  const long first = scene.step;
  record.started_at(first);
  const long steps = std::max(0L, loaded.steps - first);
  const auto t1 = clock::now();

  const std::filesystem::path checkpoint_path = out_dir / kCheckpointFile;
  long last_checkpoint = -1, checkpoints = 0;
  double checkpoint_seconds = 0;
  auto save = [&](Scene& s) {
    const auto c0 = clock::now();
    folder.claim(kCheckpointFile);
    write_checkpoint(checkpoint_path, id, s, pipeline);
    checkpoint_seconds += std::chrono::duration<double>(clock::now() - c0).count();
    ++checkpoints;
    last_checkpoint = s.step;
  };
  StopSignals signals;
  progress.start(first);
  const long last = first + steps;
  pipeline.run(scene, steps, [&](Scene& s) {
    for (const auto& line : s.log) err << "mdsph: " << line << "\n";  // box growths
    s.log.clear();
    progress(s);
    if (args.checkpoint_every > 0 && (s.step % args.checkpoint_every == 0 || s.step == last))
      save(s);
    return g_signal == 0;
  });
  for (const auto& line : scene.log) err << "mdsph: " << line << "\n";
  scene.log.clear();
  const int stopped_by = g_signal;
  if (stopped_by && args.checkpoint_every > 0 && last_checkpoint != scene.step) save(scene);
  const auto t2 = clock::now();
  const double setup = std::chrono::duration<double>(t1 - t0).count();
  const double loop = std::chrono::duration<double>(t2 - t1).count();
  const long done = scene.step - first;
  pipeline.print_timing(out);
  const double atom_steps = double(done) * double(scene.particles.size());
  out << "loop time " << std::fixed << std::setprecision(3) << loop << " s, "
      << std::setprecision(1) << (atom_steps > 0 ? loop * 1e9 / atom_steps : 0.0)
      << " ns per particle-step (steps " << first + 1 << ".." << scene.step << "; "
      << (args.restart ? "restart" : "setup and step 0") << ": " << std::setprecision(3) << setup
      << " s), " << scene.neighbors.builds() << " neighbour-list builds\n";
  if (scene.neighbors.cutoff > 0)
    out << "neighbours per particle within the cutoff " << std::setprecision(3)
        << scene.neighbors.cutoff << " Å: " << std::setprecision(1)
        << scene.neighbors.mean_neighbors(scene.particles.x(), scene.neighbors.cutoff) << "\n";
  out.unsetf(std::ios::floatfield);
  if (scene.box_growths > 0)
    err << "mdsph: the box grew " << scene.box_growths
        << " times along its shrink-wrapped axes; at the end it is (" << scene.box.lo.transpose()
        << ") to (" << scene.box.hi.transpose() << ") Å\n";
  if (last_checkpoint >= 0)
    err << "mdsph: checkpoint of step " << last_checkpoint << " in " << checkpoint_path.string()
        << " (" << checkpoints << " written, " << std::fixed << std::setprecision(3)
        << checkpoint_seconds / double(checkpoints) << " s each, in the loop time)\n"
        << std::defaultfloat;
  if (stopped_by) {
    record.set_message(std::string("stopped by ") + (stopped_by == SIGINT ? "SIGINT" : "SIGTERM") +
                       " after step " + std::to_string(scene.step) + " of " + std::to_string(last));
    err << "mdsph: stopped by " << (stopped_by == SIGINT ? "SIGINT" : "SIGTERM") << " after step "
        << scene.step << " of " << last << " (t = " << scene.time << " ps); the output files are "
        << "complete up to it; "
        << (last_checkpoint == scene.step
                ? "continue with --restart " + checkpoint_path.string() +
                      " (and the same scene and --set values)"
                : std::string("no checkpoint (checkpointing is off: --checkpoint-every N)"))
        << "\n";
    return stopped_by == SIGINT ? kExitInterrupted : kExitTerminated;
  }
  return kExitOk;
}

}  // namespace

int run_command(const SceneArgs& args, std::ostream& out, std::ostream& err) {
  RunRecord record(args);  // the start time and CPU time count from here
  LoadedScene loaded = load_scene(args);
  for (const auto& w : loaded.warnings) err << "mdsph: warning: " << w << "\n";
  for (const auto& n : loaded.notes) err << "mdsph: scene: " << n << "\n";
  Pipeline pipeline(std::move(loaded.engines));
  pipeline.reserve_files(reserved_output_names());
  const RunIdentity id = identity(args, loaded);
  record.loaded(loaded, id, *loaded.scene, pipeline);
  int status = 0;
  std::unique_ptr<OutputFolder> folder;  // locked by run_loaded, released after the record
  try {
    status = run_loaded(args, loaded, pipeline, id, record, folder, out, err);
  } catch (...) {
    record.write_failure(std::current_exception(), err);
    throw;
  }
  record.write(status);
  return status;
}

}  // namespace mdsph
