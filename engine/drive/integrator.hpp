// Integrator: velocity Verlet (kick-drift-kick, docs/physics.md §9.1).
//   pre_step:  v += dt/2 a;  x += dt v     (start of the step, with the previous forces)
//   step:      v += dt/2 a                 (after the force engines of this step)
// Particles in the `fixed` groups keep position and velocity; particles in the `moving` groups
// keep their velocity (prescribed motion) and move with it, until `moving_until`, after which they
// stand still where they are.
#pragma once

#include <cstdint>

#include "engine/core/engine.hpp"

namespace mdsph {

class Integrator : public Engine {
 public:
  static constexpr const char* kDoc =
      "Velocity Verlet for all particles; the groups in `fixed` keep position and velocity, the "
      "groups in `moving` keep their velocity and move with it (until `moving_until`, then they "
      "are held). "
      "Stops the run (exit 3) when a velocity or position becomes non-finite.";
  static ParamSchema schema();
  explicit Integrator(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void pre_step(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

 private:
  double kick(Scene& scene);  // returns sum |v|^2 (non-finite if any velocity is)
  std::uint32_t fixed_mask_ = 0, moving_mask_ = 0;
  bool kicked_ = false;                         // the first half kick of this step has been applied
  double damping_ = 0.0, damping_until_ = 0.0;  // 1/ps, ps
  double moving_until_ = 0.0;                   // ps; 0 = the moving groups move all run
};

}  // namespace mdsph
