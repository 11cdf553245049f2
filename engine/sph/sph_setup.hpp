// Set-up shared by the SPH engines: the scene's SPH settings must exist; the kernel they define;
// the time-step guard. (Each SPH engine declares the neighbour cutoff, the kernel support
// FieldAccess::sph().support(), in its declare().)
#pragma once

#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/core/params.hpp"
#include "engine/core/scene.hpp"
#include "engine/sph/sph_kernel.hpp"

namespace mdsph::sph {

inline Kernel scene_kernel(const Scene& scene, const std::string& engine) {
  if (!scene.sph.defined)
    throw ConfigError(engine + " needs the SPH settings: call sph{ spacing = ..., rho0 = ... }");
  KernelType type{};
  if (!kernel_from_name(scene.sph.kernel, type))
    throw ConfigError(engine + ": unknown kernel '" + scene.sph.kernel + "'");
  return Kernel{type, scene.sph.h};
}

// The updated-Lagrangian engines (SPHDensity, SPHStress, SPHForce) use the one sph{} smoothing
// length: a ConfigError naming `engine` when some SPH particle carries another (graded
// resolution, field smoothing_length), which only TLSPH handles.
void require_uniform_resolution(const Scene& scene, const std::string& engine);
// The neighbour list must hold the SPH-SPH pairs (not CellBinner{sph_pairs = false}).
void require_sph_pairs(const Scene& scene, const std::string& engine);

// The SPH time-step guard (docs/physics.md §9.2): throws NumericalError (exit 3) naming `engine`,
// the step and the particle when dt > cfl h/(c_L + |v_i|) for some SPH particle or, with
// `with_forces`, dt > 0.25 sqrt(h/|a_i|). The message gives the limit and what set it.
void check_time_step(const Scene& scene, double h, double cfl, bool with_forces,
                     const std::string& engine);
// The same with a smoothing length per particle (graded resolution, `h_of[i]`) and, when `stride`
// is given, a step of stride[i] dt per particle (multiple time stepping; the forces then hold
// stride-weighted impulses, so |a| is taken as |f| / (m stride)).
void check_time_step(const Scene& scene, const std::vector<double>& h_of,
                     const std::vector<int>* stride, double cfl, bool with_forces,
                     const std::string& engine);

// The guard's parameters (cfl, check_every) and schedule, shared by SPHForce and TLSPH: check at
// setup, then every `every` steps after the forces (not on the initial pass).
struct TimeStepGuard {
  double cfl = 0.3;
  long every = 10;

  static void add_params(ParamSchema& schema);
  explicit TimeStepGuard(const ParamTable& p);
  void at_setup(const Scene& scene, double h, const std::string& engine) const;
  void after_forces(const Scene& scene, double h, const std::string& engine) const;
};

}  // namespace mdsph::sph
