// The stress of a particle file: the instantaneous stress, or its mean over the `window` steps
// of the engine's trigger that end at the file's step (VTKWriter and XYZWriter `average`). The
// window sum is per particle, so it follows the particles (reordered) and is checkpoint state
// (persist).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/particle_store.hpp"
#include "engine/core/state_io.hpp"
#include "engine/core/trigger.hpp"

namespace mdsph::io {

class StressWindow {
 public:
  // Call on every step the trigger fires. Adds this step's stress to the window (when the
  // window is longer than one step and the store has a stress) and returns true on the steps
  // the trigger reports, when a file is due; stress() is then the stress to write.
  bool sample(const ParticleStore& ps, const Trigger& trigger, long step);
  // The stress to write after sample() returned true: the window mean, the store's stress
  // (window 1), or nullptr when the store has no stress.
  const std::vector<Sym6>* stress() const { return stress_; }
  // Particle `old` is now at new_index_of_old[old]: the open window's sums follow.
  void reordered(const std::vector<std::int32_t>& new_index_of_old);
  // The open window (sums and sample count), under the entries "stress_sum" and "samples".
  void persist(StateIO& io);

 private:
  std::vector<Sym6> sum_, mean_;
  long samples_ = 0;
  const std::vector<Sym6>* stress_ = nullptr;
};

}  // namespace mdsph::io
