// An output folder as one run (or batch) owns it: its lock and its manifest.
//
// The lock (lock.mdsph, an advisory flock held for the whole run or batch) keeps a second run or
// batch out of a folder in use: it is refused at once (ConfigError, exit status 2) naming the
// holder's PID, command and start time. The kernel releases the lock of a killed process, so a
// stale lock is taken over by the next run (with a note naming the process that left it). The
// file stays; it is emptied when its holder ends cleanly.
//
// The manifest (manifest.mdsph) lists, one name a line, every file mdsph wrote in the folder. A
// name is appended (and flushed) before its file is created, so a run killed at any moment has
// each of its files listed. `--overwrite` removes exactly the listed files and `--restart`
// truncates or replaces only listed files: a file the manifest does not list is never written,
// truncated or removed, whatever its name. A new file whose name is already taken by a file the
// manifest does not list (a user's own) is refused (ConfigError naming it).
//
// The first line of the manifest identifies it ("# mdsph manifest 1 ..."); a manifest.mdsph
// without it, or one that lists a name with '/' (which could point outside the folder), is
// refused.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace mdsph {

struct Scene;

inline constexpr const char* kManifestFile = "manifest.mdsph";
inline constexpr const char* kLockFile = "lock.mdsph";
inline constexpr const char* kRunRecordFile = "run.json";  // engine/app/run_record.hpp

class OutputFolder {
 public:
  // Lock `dir` (which must exist) for this process; `command` is written into the lock file for
  // whoever finds it held. `note` receives the sentence about a stale lock taken over (or "").
  // Then reads the manifest, if there is one.
  OutputFolder(std::filesystem::path dir, const std::string& command, std::string& note);
  ~OutputFolder();  // empties the lock file and releases the lock
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  bool has_manifest() const { return has_manifest_; }
  // True when the manifest lists `name` (a file name, no folder).
  bool wrote(const std::string& name) const { return names_.count(name) > 0; }
  // The listed files that are in the folder now, in the order first written.
  std::vector<std::string> present() const;

  // Before `name` is created or rewritten: list it in the manifest (once). ConfigError when it is
  // not listed yet and a file (or link) of that name, or of its temporary name NAME.tmp, is in
  // the folder: it is not this run's. Returns dir()/name.
  std::filesystem::path claim(const std::string& name);
  // --overwrite: remove every listed file that is in the folder, and its temporary file, then
  // start the manifest afresh. Returns how many files were removed.
  std::size_t remove_written();
  // A fresh run in a folder whose listed files are all gone: forget them (a later file of such
  // a name is not the run's).
  void start_afresh();
  // --restart: remove the temporary files (NAME.tmp) of the listed files, left by a killed run.
  std::size_t remove_temporaries();

 private:
  void append(const std::string& line);
  void read_manifest();

  std::filesystem::path dir_;
  int lock_fd_ = -1;
  int manifest_fd_ = -1;  // open for appending once the manifest exists in this run
  bool has_manifest_ = false;
  std::vector<std::string> order_;
  std::set<std::string> names_;
};

// For writer engines: the path of output file `name` in the scene's output folder, claimed in
// its manifest when the run has one (mdsph run; unit tests and `mdsph plan` have none).
std::filesystem::path output_path(const Scene& scene, const std::string& name);
// For a restart's clean-up: true when `name` is the run's own file (listed in the manifest), or
// when the scene has no output folder object (unit tests).
bool is_own_output(const Scene& scene, const std::string& name);

// The time now, ISO 8601, UTC, to the second: 2026-12-16T12:58:02Z (the lock's holder, run.json).
std::string utc_now();

// The names mdsph itself keeps in an output folder, with who writes them, for the setup check
// that no engine's file takes one (Pipeline::reserve_files).
std::vector<std::pair<std::string, std::string>> reserved_output_names();

}  // namespace mdsph
