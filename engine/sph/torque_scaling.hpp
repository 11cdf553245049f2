// TorqueScaling: removes the spurious internal torque of the SPH pair forces of a deformable body
// (docs/physics.md §6.2, a RECONSTRUCTION of Hoover's torque scaling). List it after SPHForce and
// before the Integrator. Only pairs with both partners in the body count: pairs with a rigid
// driver, an indenter or fixed particles keep their physical torque (put those in `exclude`).
//   torque_fix = scale (T1, default): the non-central parts of the pair forces are scaled by s+
//     on pairs whose torque is along the net torque and by s- on the others, s+ Gamma+ + s-
//     Gamma- = 0; each pair stays equal and opposite (linear momentum exact).
//   torque_fix = gauss (T2): a global correction dF_i = m_i alpha x r_i, alpha = -I^-1 Gamma
//     (r_i from the body's centre of mass), which keeps sum F_i.
// axis = x|y|z restricts the fix to that torque component (plane rotation; the only meaningful
// component when the body is periodic along that axis); axis = all fixes all three.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"
#include "engine/neighbor/pair_loop.hpp"

namespace mdsph {

class TorqueScaling : public Engine {
 public:
  static constexpr const char* kDoc =
      "Hoover torque scaling (docs/physics.md §6.2): removes the internal torque of the SPH pair "
      "forces "
      "within a body. torque_fix = scale (T1): pairwise scaling of the non-central parts of the "
      "pair forces (equal and opposite, linear momentum exact); gauss (T2): global Gaussian "
      "correction m_i alpha x r_i. Pairs with particles outside `group` or in `exclude` (rigid "
      "driver, fixed layers) keep their torque. List after SPHForce. History: "
      "NAME_torque[eV] (|internal torque| before the fix).";
  static ParamSchema schema();
  explicit TorqueScaling(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

  // |internal torque| of the body before the fix at the last step (eV), and what is left after
  // it (recomputed from the stored pair forces; for tests).
  double torque_before() const { return before_; }
  double torque_after(const Scene& scene) const;

 private:
  Vec3 body_torque(const Scene& scene, const std::vector<Vec3>& pair_f) const;
  double measure(const Vec3& g) const { return axis_ < 0 ? g.norm() : std::abs(g[axis_]); }
  void scale_pairs(Scene& scene);
  void gauss(Scene& scene);

  bool gauss_ = false;
  int axis_ = -1;  // -1 = all three components
  std::uint32_t group_ = 0, exclude_ = 0;
  std::vector<char> in_body_;
  double before_ = 0;
  Vec3 gauss_torque_ = Vec3::Zero();  // torque of the T2 correction forces at the last step
  std::size_t obs_ = 0;
  // Per-thread partial sums of the torque sweeps, added in thread order (the same result run to
  // run), and of body_torque.
  struct TorqueSums {
    Vec3 gamma = Vec3::Zero();
    double total = 0, plus = 0, minus = 0;
  };
  std::vector<TorqueSums> partial_sums_;
  mutable std::vector<Vec3> partial_torque_;
  ScatterScratch<Vec3> scratch_;  // per-thread copies of the T1 force changes
};

}  // namespace mdsph
