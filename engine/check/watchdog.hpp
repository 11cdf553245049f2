// Watchdog: after every step (and the step-0 pass), cheap checks of the state that stop the run
// with a NumericalError (exit status 3) naming the step, time, particle (id, MD or SPH, groups)
// and the engine behind the value, and write the state at detection to watchdog_stepNNNNNN.vtu:
//
//   non-finite values  position, the stress-like fields and density, force, velocity (in the
//                      order a step computes them; the culprits are the engines that declare
//                      writes or provides of the field, or, for position and velocity, the
//                      engines that move the particle)
//   displacement       |x(step) - x(step - 1)| > max_displacement x the neighbour-list skin
//                      (x 1 Å without a CellBinner, or with skin 0: that list is rebuilt at
//                      every step in which anything moved, so no displacement makes it stale)
//   box                outside the box (beyond box_margin) along a non-periodic axis
//   density            SPH particles: rho / rho0 outside [density_min, density_max]
//   energy             kinetic + potential energy rising by more than energy_jump x (K + |U|)
//                      between two steps on which the potential energy was computed for an output
//                      (History, VTKWriter); off in a scene with an engine that does work
//                      (FieldAccess::does_work) or without a potential energy
//
// Every run has one: the pipeline appends a Watchdog with the default thresholds when the scene
// lists none (with_watchdog), and tells it every engine's declarations (brief_watchdog). A
// scene lists `Watchdog{ ... }` last to change thresholds, `Watchdog{ enabled = false }` to
// switch it off.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/particle_store.hpp"

namespace mdsph {

class Watchdog : public Engine {
 public:
  static constexpr const char* kDoc =
      "Checks the state after every step and stops the run (exit status 3) at the first "
      "non-finite position, stress, density, force or velocity; displacement in one step "
      "beyond a fraction of the neighbour-list skin; particle outside the box along a "
      "non-periodic axis; SPH density ratio rho/rho0 outside a range; or total energy (kinetic "
      "+ potential) jump in a scene where no engine does work. The message names the step, time "
      "(ps), particle id, kind (MD/SPH), groups and the engines that wrote the value (for "
      "position: the engines that move the particle); the state at detection is written to "
      "watchdog_stepNNNNNN.vtu in the output folder (the previous step passed every check). The "
      "pipeline appends one with these defaults when the scene lists none; list it last to "
      "change them.";
  static ParamSchema schema();
  explicit Watchdog(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void reordered(Scene& scene, const std::vector<std::int32_t>& new_index_of_old) override;
  void persist(Scene& scene, StateIO& io) override;

  // What the pipeline knows about the other engines, given before setup (brief_watchdog).
  struct EngineRecord {
    std::string name, origin;
    FieldAccess access;
  };
  void brief(std::vector<EngineRecord> engines) { engines_ = std::move(engines); }

  bool enabled() const { return enabled_; }
  // Whether the energy check runs in this scene (known after setup).
  bool energy_checked() const { return energy_on_; }

 private:
  struct Checked {  // a floating-point field, seen as a flat array of doubles
    std::string name;
    std::function<std::pair<const double*, std::size_t>()> data;  // first double, count
    int per_particle = 1;
  };
  // Engines as (name, scene file:line); empty = the scene's initial state.
  using Culprits = std::vector<std::pair<std::string, std::string>>;
  [[noreturn]] void trip(Scene& scene, std::size_t i, const Culprits& culprits,
                         const std::string& what);
  Culprits movers(const Scene& scene, std::size_t i) const;  // the engines that move particle i
  Culprits writers(const std::string& field) const;          // writers and providers of a field
  std::string group_names(const Scene& scene, std::size_t i) const;

  bool enabled_, box_, vtu_;
  double max_displacement_, box_margin_, density_min_, density_max_, energy_jump_;

  std::vector<EngineRecord> engines_;  // every engine of the pipeline but this one
  std::vector<Checked> checked_;       // in the order a step computes them
  std::vector<Vec3> previous_;         // positions after the last check
  long previous_step_ = 0;             // the step of that check
  std::vector<Vec3> moved_;            // scratch of reordered()
  struct Mover {
    std::pair<std::string, std::string> engine;
    std::uint32_t placed = 0, held = 0;  // group masks
    bool integrates = false;
  };
  std::vector<Mover> movers_;  // engines that write position, in list order
  bool energy_on_ = false;
  const bool* pe_due_ = nullptr;  // the demand flag of potential_energy
  bool have_energy_ = false;
  long energy_step_ = 0;
  double energy_ = 0, energy_scale_ = 0;
};

// The pipeline's hook (engine/core/pipeline.cpp). The engine list with a default Watchdog
// appended when it names none; an empty list stays empty.
std::vector<std::unique_ptr<Engine>> with_watchdog(std::vector<std::unique_ptr<Engine>> engines);
// After the engines declared: each Watchdog learns the others' declarations. ConfigError when a
// listed Watchdog is not the last engine or the scene lists two.
void brief_watchdog(const std::vector<std::unique_ptr<Engine>>& engines,
                    const std::vector<FieldAccess>& access);

}  // namespace mdsph
