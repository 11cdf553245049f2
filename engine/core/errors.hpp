// The kinds of failure a run can end with, and their exit statuses.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace mdsph {

inline constexpr int kExitOk = 0;
inline constexpr int kExitSomeRowsFailed = 1;  // mdsph batch: a row's run failed (summary.csv)
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumerical = 3;
inline constexpr int kExitIO = 4;  // a write or read of an output/checkpoint failed
// An allocation failed (std::bad_alloc) beyond what the set-up estimates caught
// (engine/neighbor/list_memory.hpp refuses a neighbour list larger than the memory, exit 2).
inline constexpr int kExitOutOfMemory = 5;
inline constexpr int kExitInterrupted = 130;  // SIGINT (128 + 2)
inline constexpr int kExitTerminated = 143;   // SIGTERM (128 + 15)

// Bad input: a scene, parameter, file or command line that cannot be run. Exit status 2.
// `where` is "file:line" of the scene statement responsible, when known.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what, std::string where = {})
      : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }
  std::string message() const { return where_.empty() ? what() : where_ + ": " + what(); }

 private:
  std::string where_;
};

// Numerical failure during a run (non-finite value, time step too large...). Exit status 3.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& engine, long step, std::int64_t particle_id,
                 const std::string& what)
      : std::runtime_error("step " + std::to_string(step) + ", particle id " +
                           std::to_string(particle_id) + ", engine " + engine + ": " + what) {}
};

// An output or checkpoint could not be written (full disk, permissions, I/O error), or a
// checkpoint could not be read back. Exit status 4. The message names the file and the reason.
class IOError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mdsph
