// CellBinner: linked cells + half Verlet list with a skin (neighbor_list.hpp). Rebuilds when any
// particle has moved more than skin/2 since the last build; wraps positions into the periodic
// box at each rebuild. The list radius is the largest cutoff of the pair engines plus the skin.
#pragma once

#include "engine/core/engine.hpp"

namespace mdsph {

class CellBinner : public Engine {
 public:
  static constexpr const char* kDoc =
      "Bins particles into linked cells and keeps a half Verlet neighbour list (cutoff + skin), "
      "rebuilt when a particle has moved more than skin/2. Periodic per axis with explicit "
      "images, so boxes shorter than two cutoffs are exact.";
  static ParamSchema schema();
  explicit CellBinner(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;

 private:
  double skin_;
};

}  // namespace mdsph
