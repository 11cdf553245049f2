// SPHDensity: density of SPH particles by the continuity equation (default) or by summation.
#pragma once

#include "engine/core/engine.hpp"
#include "engine/neighbor/pair_list.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/sph_kernel.hpp"

namespace mdsph {

class SPHDensity : public Engine {
 public:
  static constexpr const char* kDoc =
      "SPH density. continuity (default): drho_i/dt = sum_j m_j (v_i - v_j).grad_i W_ij, "
      "integrated with the step's mid-point velocities; summation: rho_i = sum_j m_j W_ij (self "
      "included). Needs sph{...} in the scene. Sets rho = rho0 at setup. With MD atoms in the "
      "scene "
      "(atoms = true): SPH particles sum over atoms too, and atoms get a normalised summation "
      "density (MD-SPH coupling, docs/physics.md §7.3).";
  static ParamSchema schema();
  explicit SPHDensity(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;

 private:
  bool summation_, couple_atoms_, sph_particles_, near_only_;
  std::vector<char> near_;  // near_sph_only: atoms with an SPH particle in the list (at rebuilds)
  bool atoms_ = false;  // coupling on and the scene has atoms and SPH particles
  sph::Kernel kernel_;
  std::vector<double> acc_;  // per-step scratch: the pair sums
  ImagePairs atom_pairs_;    // sph = false: the list entries with an atom (at each rebuild)
  long atom_pairs_built_ = -1;
  ScatterScratch<double> scratch_;
};

}  // namespace mdsph
