// LJForce: Lennard-Jones forces between MD atoms (kind 0). Per-atom potential energy and per-atom
// virial stress are optional outputs, computed only on steps where an engine reads them.
#pragma once

#include "engine/core/engine.hpp"
#include "engine/md/lj_kernel.hpp"
#include "engine/md/lj_pair.hpp"

namespace mdsph {

class LJForce : public Engine {
 public:
  static constexpr const char* kDoc =
      "Lennard-Jones 12-6 forces between MD atoms, truncated at the cutoff, optional energy "
      "shift (forces unchanged). Provides per-atom potential_energy (eV, half of each pair) and "
      "per-atom virial stress (sigma_i = -1/(2 Omega) sum_j x_ij (x) f_ij, tension positive) on "
      "demand.";
  static ParamSchema schema();
  explicit LJForce(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;

  const LJPair& pair() const { return pair_; }

  // Which pair loop computes the forces: Auto picks (lj_force.cpp, LJForce::vector_kernel);
  // Scalar is central_pair_forces (pair_loop.hpp), Vector is lj_pair_forces_simd
  // (lj_kernel.hpp). For tests and timings that compare the two.
  enum class Kernel { Auto, Scalar, Vector };
  void set_kernel(Kernel k) { kernel_ = k; }

 private:
  template <bool kEnergy, bool kVirial, bool kFilter>
  void compute(Scene& scene);
  bool vector_kernel(const Scene& scene) const;
  void check_finite(const Scene& scene) const;

  LJPair pair_;
  double cutoff_, volume_;
  std::size_t atoms_ = 0;  // number of MD atoms (for atomic_volume = 0)
  bool filter_ = false;    // some particles are not MD atoms
  const bool* want_energy_ = nullptr;
  const bool* want_stress_ = nullptr;
  const bool* want_virial_ = nullptr;  // BridgeForce reads the pair virial (Scene::lj_virial)
  Kernel kernel_ = Kernel::Auto;
  // The vectorised kernel's buffers and per-thread copies of energy and stress, kept between
  // steps.
  LJWorkspace workspace_;
  // Per-thread copies of the scattered outputs, kept between steps.
  ScatterScratch<Vec3> force_scratch_;
  ScatterScratch<double> energy_scratch_;
  ScatterScratch<Sym6> stress_scratch_;
};

}  // namespace mdsph
