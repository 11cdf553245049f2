// The two kinds of failure a run can end with, and their exit statuses.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace mdsph {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumerical = 3;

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

}  // namespace mdsph
