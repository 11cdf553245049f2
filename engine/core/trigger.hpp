// When a periodic engine runs: "every N steps from step `start`", N = 0 meaning never; with a
// window W > 1 also on the W - 1 steps before each of those (time averages ending there).
// Kept apart from the engines so every writer schedules the same way.
#pragma once

#include <string>

namespace mdsph {

struct Trigger {
  long every = 1;   // steps; 0 = never
  long start = 0;   // first step on which it fires
  long window = 1;  // steps per firing, ending at the step itself (1 <= window <= every)

  bool fires(long step) const {
    if (every <= 0 || step < start) return false;
    const long phase = (step - start) % every;
    return phase == 0 || phase > every - window;
  }
  // True on the last step of a window (the step "every" names).
  bool reports(long step) const {
    return every > 0 && step >= start && (step - start) % every == 0;
  }
  std::string describe() const {
    if (every == 0) return "never";
    if (every == 1 && start == 0) return "every step";
    std::string d = "every " + std::to_string(every) + " steps from step " + std::to_string(start);
    if (window > 1) d += ", averaged over the " + std::to_string(window) + " steps ending there";
    return d;
  }
};

}  // namespace mdsph
