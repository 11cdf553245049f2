// CellBinner: linked cells + half Verlet list with a skin (neighbor_list.hpp). Rebuilds when any
// particle has moved more than skin/2 since the last build; wraps positions into the periodic
// box at each rebuild. The list radius is the largest cutoff of the pair engines plus the skin.
// At setup and before every `sort_every`-th rebuild (the first one included) it puts the
// particles in Morton order (spatial_sort.hpp) with ParticleStore::permute; the pipeline then
// calls every engine's reordered() hook.
#pragma once

#include "engine/core/engine.hpp"

namespace mdsph {

class CellBinner : public Engine {
 public:
  static constexpr const char* kDoc =
      "Bins particles into linked cells and keeps a half Verlet neighbour list (cutoff + skin), "
      "rebuilt when a particle has moved more than skin/2. Periodic per axis with explicit "
      "images, so boxes shorter than two cutoffs are exact. Sorts the particles into Morton "
      "(Z-curve) order at list rebuilds (sort_every), so that neighbours sit close in memory; "
      "every field follows its particle, and outputs identify particles by id. At setup it "
      "estimates the list's memory (cell grid, periodic image tables, pairs from the particles' "
      "density and the list radius) and refuses (exit status 2) a list larger than the machine's "
      "physical memory, naming the cutoff's parameter and what would fit.";
  static ParamSchema schema();
  explicit CellBinner(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

 private:
  void sort(Scene& scene);

  double skin_;
  long sort_every_;    // sort before every N-th rebuild (0 = never)
  bool sph_pairs_;     // list SPH-SPH pairs
  long rebuilds_ = 0;  // rebuilds done by this engine
};

}  // namespace mdsph
