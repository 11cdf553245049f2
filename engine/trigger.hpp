// When a periodic engine runs: "every N steps from step `start`", N = 0 meaning never.
// Kept apart from the engines so every writer schedules the same way.
#pragma once

#include <string>

namespace mdsph {

struct Trigger {
  long every = 1;  // steps; 0 = never
  long start = 0;  // first step on which it fires

  bool fires(long step) const { return every > 0 && step >= start && (step - start) % every == 0; }
  std::string describe() const {
    if (every == 0) return "never";
    if (every == 1 && start == 0) return "every step";
    return "every " + std::to_string(every) + " steps from step " + std::to_string(start);
  }
};

}  // namespace mdsph
