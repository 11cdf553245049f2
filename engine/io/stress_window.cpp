#include "engine/io/stress_window.hpp"

#include <algorithm>

namespace mdsph::io {

bool StressWindow::sample(const ParticleStore& ps, const Trigger& trigger, long step) {
  const std::size_t n = ps.size();
  stress_ = ps.has("stress") ? &ps.get<Sym6>("stress") : nullptr;
  if (trigger.window <= 1 || !stress_) return trigger.reports(step);
  if (sum_.size() != n) sum_.assign(n, Sym6::Zero()), samples_ = 0;
  for (std::size_t i = 0; i < n; ++i) sum_[i] += (*stress_)[i];
  ++samples_;
  if (!trigger.reports(step)) return false;
  for (auto& x : sum_) x /= double(samples_);
  mean_.swap(sum_);
  sum_.assign(n, Sym6::Zero());
  samples_ = 0;
  stress_ = &mean_;
  return true;
}

void StressWindow::reordered(const std::vector<std::int32_t>& new_index_of_old) {
  if (sum_.size() != new_index_of_old.size()) return;  // no window open
  std::vector<Sym6> moved(sum_.size());
  for (std::size_t i = 0; i < sum_.size(); ++i) moved[std::size_t(new_index_of_old[i])] = sum_[i];
  std::copy(moved.begin(), moved.end(), sum_.begin());
}

void StressWindow::persist(StateIO& io) {
  io("stress_sum", sum_);
  io("samples", samples_);
}

}  // namespace mdsph::io
