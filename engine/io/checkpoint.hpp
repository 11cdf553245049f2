// Checkpoints: the complete state of a run, from which `mdsph run --restart` continues it
// bit-identically (the same steps, the same sums in the same order, the same files).
//
// The state is the Scene (step, time, box, observables, groups, neighbour list, every allocated
// particle field: Scene::persist) and every engine's persist() entries. The file is
// mdsph's own binary format:
//
//   "MDSPHCKP"  u32 format version  u64 n  n bytes of run metadata  u64 m  m bytes of state
//   u64 FNV-1a checksum of every byte before it
//
// where metadata and state are StateIO entries (name, size, bytes; state_io.hpp). It is written
// as NAME.tmp, synced and renamed, so a run killed at any moment leaves the previous checkpoint
// whole. Reading checks the magic, the version and the checksum before anything is restored.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mdsph {

struct Scene;
class Pipeline;

inline constexpr std::uint32_t kCheckpointVersion = 2;  // 2: the step; History hashes
inline constexpr const char* kCheckpointFile = "checkpoint.mdsph";

// What a restart compares with the scene it is given.
struct RunIdentity {
  std::string scene_name;  // the scene file's name (its folder may differ)
  std::string scene_hash;  // FNV-1a of the scene file's text, hex
  std::vector<std::pair<std::string, std::string>> params;  // every parameter's final value
  long steps = 0;                                           // the run's last step
  long step = 0;    // the step of the checkpointed state (set by write_checkpoint)
  int threads = 0;  // OpenMP threads (sums depend on them)
  std::string version;
};

std::string fnv1a_hex(const std::string& text);

// Write the checkpoint of the current state to `path` (IOError on failure).
void write_checkpoint(const std::filesystem::path& path, const RunIdentity& id, Scene& scene,
                      Pipeline& pipeline);

struct Checkpoint {
  RunIdentity id;
  std::string state;  // the scene's and the engines' entries
};
// Read and verify a checkpoint file (ConfigError when it is not a valid checkpoint, IOError
// when it cannot be read).
Checkpoint read_checkpoint(const std::filesystem::path& path);

// Compare a checkpoint's identity with the run about to restart from it: a different scene,
// parameter value or format is a ConfigError naming it. Returns warnings (thread count).
std::vector<std::string> check_identity(const RunIdentity& saved, const RunIdentity& now);

// Restore the state into a scene and pipeline that were loaded and set up from the same scene
// (Pipeline::setup done, the step-0 pass not run).
void restore_checkpoint(const Checkpoint& c, Scene& scene, Pipeline& pipeline);

}  // namespace mdsph
