// BridgeForce: MD atom <-> SPH particle forces across the transition region (docs/physics.md §7,
// Saitoh, Akagi, Okada §4.1 eqs. 4-5). MD-MD pairs stay with LJForce, SPH-SPH pairs with SPHForce;
// this engine handles only the mixed pairs, each once, equal and opposite:
//   option B (default): the SPH pair term (the paper's eq. 3) with the atom's stress and density,
//   option A: LJ across the interface, option C: the mean of A and B.
// Atoms with an SPH particle within 2h (the transition atoms) get a stress each step (§7.3):
//   virtual_sites (default): sigma_i = -(1/(2 Omega_i)) sum_j x_ij (x) f_ij over LJ neighbours
//     within rc, SPH particles included as virtual atoms (for the stress only, never a force);
//   interpolate: the Shepard average of the SPH neighbours' stresses.
// Omega_i = m_i/rho_i with rho_i from SPHDensity (atom_volume = "density") or m_i/rho0
// ("constant"). The atom stress is written to `stress` (read by outputs and control volumes).
// ghost_correction = "initial" subtracts the first step's ghost forces of the transition atoms
// (bridge minus LJ across) as dead loads (the field `ghost_force`), so the unstrained interface is
// in equilibrium; "current" subtracts this step's ghost forces (force-based coupling: the atoms
// feel LJ across, the SPH particles the bridge force, the pair imbalance spread over the
// transition atoms). Per-particle state is in the store (`transition`, `ghost_force`).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"
#include "engine/md/lj_pair.hpp"
#include "engine/neighbor/pair_list.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/artificial_terms.hpp"
#include "engine/sph/sph_kernel.hpp"

namespace mdsph {

class BridgeForce : public Engine {
 public:
  static constexpr const char* kDoc =
      "MD-SPH force bridging (docs/physics.md §7): forces between MD atoms and SPH particles "
      "within 2h, "
      "each pair once, equal and opposite. option B (default): the SPH pair term with the "
      "atom's virial stress and summation density; A: LJ across the interface; C: mean of A "
      "and B. Transition atoms (an SPH particle within 2h) get their stress each step "
      "(atom_stress = virtual_sites: LJ virial with SPH particles as virtual atoms; "
      "interpolate: Shepard average of SPH neighbours). Needs SPHDensity and SPHStress earlier.";
  static ParamSchema schema();
  explicit BridgeForce(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;
  // The candidate pairs hold particle indices: taken again at the next step (the list is rebuilt
  // after a sort anyway).
  void reordered(Scene&, const std::vector<std::int32_t>&) override { built_ = -1; }

  // Number of MD-SPH pairs within 2h and of transition atoms at the last step (for tests/logs).
  std::size_t pairs() const { return pairs_.size(); }
  std::size_t transition_atoms() const { return n_transition_; }

 private:
  void refresh_candidates(const Scene& scene);
  void refresh_md_md(const Scene& scene);
  void correct_ghost_forces(std::vector<Vec3>& f, const std::vector<Vec3>& before);
  static bool any_ghost_force(const std::vector<Vec3>& g);

  enum class Option { A, B, C };
  Option option_ = Option::B;
  bool virtual_sites_ = true, density_volume_ = true;
  sph::ArtificialTerms terms_;
  double cutoff_, core_;
  enum class Ghost { None, Initial, Current };
  Ghost ghost_ = Ghost::None;
  // Whether the dead loads are recorded: false until the first step, and at setup derived from
  // the store (some `ghost_force` entry nonzero), so restored fields would give it back.
  bool ghost_recorded_ = false;
  std::vector<Vec3>* ghost_force_ = nullptr;  // the field: dead load per particle (eV/Å), or zero
  LJPair lj_;
  sph::Kernel kernel_;
  double w_dp_ = 1.0;
  // Derived data, rebuilt from the positions and the neighbour list (not state): the MD-SPH pairs
  // within max(2h, rc) of this step (i the atom, j the SPH particle, dx = x_atom - x_sph) and the
  // candidate pairs (neighbour-list entries) since the last list build.
  SeparatedPairs pairs_;
  std::vector<SeparatedPairs> pairs_part_;  // per thread, concatenated in thread order
  // Per-step scratch, kept so that a step allocates nothing once sized.
  std::vector<Mat3> acc_;
  std::vector<Sym6> a_over_, R_;  // sigma/rho^2 and the artificial stress of the pairs' particles
  std::vector<Sym6> acc6_;        // virtual_sites: the transition atoms' virial sum_j x_ij (x) f_ij
  std::vector<double> wsum_;
  std::vector<char> partner_;
  std::vector<Vec3> before_, imbalance_;
  ScatterScratch<Vec3> scratch_;
  ScatterScratch<Sym6> scratch_sym_;
  ImagePairs mixed_, md_md_;
  std::vector<char> candidate_;  // atoms with an SPH particle in the list
  long built_ = -1;              // NeighborList::builds() the candidates were taken from
  long md_md_built_ = -1;        // and md_md_ (built only when LJForce leaves no virial)
  // The field `transition`: 1 for an atom with an SPH particle within 2h (this step), else 0.
  std::vector<int>* transition_ = nullptr;
  std::size_t n_transition_ = 0;
};

}  // namespace mdsph
