// The progress line of `mdsph run` on stderr: redrawn in place on a terminal, one line every few
// seconds otherwise.
#pragma once

#include <chrono>
#include <iosfwd>

#include "engine/core/scene.hpp"

namespace mdsph {

class Progress {
 public:
  // `tty`: `err` is a terminal (redraw the line in place, four times a second at most).
  Progress(std::ostream& err, bool tty) : err_(err), tty_(tty) {}
  // The step the run starts from (the rate counts the steps after it).
  void start(long step) { first_ = step; }
  // Called after every step; prints when the last line is old enough, and at the last step.
  void operator()(const Scene& s);

 private:
  using clock = std::chrono::steady_clock;
  std::ostream& err_;
  bool tty_;
  clock::time_point start_ = clock::now(), last_ = clock::now();
  long first_ = 0;
};

}  // namespace mdsph
