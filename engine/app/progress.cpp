#include "engine/app/progress.hpp"

#include <cstdio>
#include <ostream>

namespace mdsph {

void Progress::operator()(const Scene& s) {
  const auto now = clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (s.step != s.last_step && since < (tty_ ? 0.25 : 5.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const long done = s.step - first_;
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (s.last_step - s.step) / rate : 0;
  char line[160];
  std::snprintf(line, sizeof line, "step %ld/%ld  t = %.4f ps  %.1f steps/s  ETA %.0f s", s.step,
                s.last_step, s.time, rate, eta);
  if (tty_)
    err_ << "\r" << line << "\033[K" << (s.step == s.last_step ? "\n" : "") << std::flush;
  else
    err_ << line << "\n" << std::flush;
}

}  // namespace mdsph
