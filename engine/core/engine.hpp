// The Engine interface. A simulation step is one pass over the scene's ordered list of engines.
//
//   declare()   states the particle fields and scene resources (neighbour list, wave speeds,
//               pair forces, observables) the engine reads, writes, or provides on demand, and
//               the neighbour cutoff it needs; it may look at the scene's SPH settings. The
//               pipeline checks the order and allocates.
//   setup()     once, after allocation: resolve fields to typed references, check the scene.
//   pre_step()  at the start of every step, for every engine in list order (the integrator's
//               half kick and drift); most engines leave it empty.
//   step()      when the engine's trigger fires (default: every step), in list order.
//   finish()    once after the last step (flush files).
//   reordered() after an engine (CellBinner's spatial sort) permuted the particles: remap any
//               particle index or per-particle array the engine keeps outside the field store.
//               Particles are identified by `id`, never by index, outside one step.
//   persist()   the engine's evolving state outside the field store, for checkpoints (below).
//
// Parameters are validated against the engine's schema before construction (registry.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/core/params.hpp"
#include "engine/core/sph_settings.hpp"
#include "engine/core/state_io.hpp"
#include "engine/core/trigger.hpp"

namespace mdsph {

struct Scene;

// What an engine does to the field store and to the scene's other resources, recorded by
// declare(). Every name is an entry of field_catalogue(): a particle field, or a resource
// (FieldType::Resource: "neighbors", "sph_wave_speed", "sph_pair_forces", "observables") that is
// checked for order the same way but not allocated in the store.
class FieldAccess {
 public:
  FieldAccess() = default;  // a scene without SPH settings
  explicit FieldAccess(const SPHSettings& sph) : sph_(&sph) {}
  // For listing an engine's declarations outside a scene (docs, tests): SPH settings with
  // h = 1 Å stand in for the scene's.
  static FieldAccess for_documentation() {
    static const SPHSettings placeholder{true, "cubic_spline", 1.0 / 1.3, 1.0, 1.0};
    return FieldAccess(placeholder);
  }

  // The scene's SPH settings (kernel, h, rho0), for engines whose declaration depends on them
  // (the neighbour cutoff 2h). ConfigError when the scene has no sph{...}.
  const SPHSettings& sph() const {
    if (!sph_ || !sph_->defined)
      throw ConfigError("needs the SPH settings: call sph{ spacing = ..., rho0 = ... }");
    return *sph_;
  }

  void reads(std::string_view field) { reads_.emplace_back(field); }
  // Read if some earlier engine writes or provides it; otherwise the engine works without it.
  // Written only by a later engine is an error (the reader would see the previous step).
  void reads_if_available(std::string_view field) { optional_reads_.emplace_back(field); }
  // The same, but a later writer is no error: the engine checks at each step whether the value
  // is of this step (a shortcut such as BridgeForce's reuse of LJForce's pair virial).
  void reads_if_earlier(std::string_view field) {
    optional_reads_.emplace_back(field);
    shortcut_reads_.emplace_back(field);
  }
  // Read on the engine's own steps, and every earlier engine that provides the field on demand
  // computes its part then, even when other engines write the rest (e.g. atom stresses from
  // LJForce next to SPH stresses from SPHStress). Outputs (Probe, ControlVolume) sample.
  void samples(std::string_view field) {
    reads_.emplace_back(field);
    samples_.emplace_back(field);
  }
  // Writes: three kinds, checked by the pipeline at setup.
  //  writes(f)       the engine owns f: it sets the value (every particle it concerns) from
  //                  scratch. At most one engine of a scene may own a field (two Integrators
  //                  both own position and velocity: refused).
  //  accumulates(f)  the engine adds its contribution to f (forces += pair forces, history
  //                  columns to the observables). Any number of engines may accumulate. Force
  //                  engines also read `force`, so an owner listed after one (ForceReset, which
  //                  would discard the sum) is an order error.
  //  writes_part(f)  the engine corrects or fills in part of f next to its owner (CellBinner
  //                  wraps positions, RigidDriver places its group, BridgeForce writes the
  //                  transition atoms' stress). Any number.
  void writes(std::string_view field) { writes_.emplace_back(field); }
  void accumulates(std::string_view field) {
    writes_.emplace_back(field);
    accumulates_.emplace_back(field);
  }
  void writes_part(std::string_view field) {
    writes_.emplace_back(field);
    partial_.emplace_back(field);
  }
  // A file in the output folder the engine writes (a name or a pattern such as
  // "particles_NNNNNN.vtu", where NNNNNN stands for six or more digits); no two engines may write
  // files whose names can coincide (output_names_overlap), nor take a name mdsph keeps for
  // itself (Pipeline::reserve_files).
  void writes_file(std::string name) { files_.push_back(std::move(name)); }
  // An interaction that must be computed once: a second engine that declares the same key (a
  // second LJForce over the MD-MD pairs, TLSPH next to SPHForce) would double its forces.
  void computes_pairs(std::string key) { pair_sets_.push_back(std::move(key)); }
  // An optional output, computed only on steps where an engine that reads it runs.
  void provides(std::string_view field) { provides_.emplace_back(field); }
  // The neighbour cutoff the engine needs; `param` names the parameter it comes from ("cutoff"),
  // for messages about the list's size (empty: the engine's neighbour cutoff).
  void needs_neighbors(double cutoff, std::string_view param = {}) {
    if (cutoff > cutoff_) cutoff_ = cutoff, cutoff_param_ = param;
  }
  // Who moves which particles: an engine that places a group itself (RigidDriver), and a time
  // integrator that moves every particle except the groups it holds. The pipeline checks that
  // no integrator moves a placed group.
  void places_group(std::string_view group) { placed_groups_.emplace_back(group); }
  void integrates_all_but(std::vector<std::string> held) {
    integrates_ = true;
    held_groups_ = std::move(held);
  }
  // An engine that does work on the particles from outside (Indenter, RigidDriver, BoxDeform,
  // an Integrator with driven `moving` groups): the total energy is not conserved, so the
  // Watchdog's energy check is off in its scene.
  void does_work() { does_work_ = true; }

  const std::vector<std::string>& reads() const { return reads_; }
  const std::vector<std::string>& optional_reads() const { return optional_reads_; }
  const std::vector<std::string>& shortcut_reads() const { return shortcut_reads_; }
  const std::vector<std::string>& sampled() const { return samples_; }
  const std::vector<std::string>& writes() const { return writes_; }  // of every kind
  // Owned (exclusive) writes: writes() minus the accumulated and partial ones.
  bool owns(const std::string& field) const {
    for (const auto* v : {&accumulates_, &partial_})
      for (const auto& f : *v)
        if (f == field) return false;
    for (const auto& f : writes_)
      if (f == field) return true;
    return false;
  }
  const std::vector<std::string>& accumulated() const { return accumulates_; }
  const std::vector<std::string>& partial() const { return partial_; }
  const std::vector<std::string>& files() const { return files_; }
  const std::vector<std::string>& pair_sets() const { return pair_sets_; }
  const std::vector<std::string>& provides() const { return provides_; }
  double neighbor_cutoff() const { return cutoff_; }
  const std::string& neighbor_cutoff_param() const { return cutoff_param_; }
  const std::vector<std::string>& placed_groups() const { return placed_groups_; }
  bool integrates() const { return integrates_; }
  const std::vector<std::string>& held_groups() const { return held_groups_; }
  bool works() const { return does_work_; }

 private:
  const SPHSettings* sph_ = nullptr;
  std::vector<std::string> reads_, optional_reads_, shortcut_reads_, samples_, writes_, provides_;
  std::vector<std::string> accumulates_, partial_, files_, pair_sets_;
  std::vector<std::string> placed_groups_, held_groups_;
  bool integrates_ = false;
  bool does_work_ = false;
  double cutoff_ = 0.0;
  std::string cutoff_param_;
};

class Engine {
 public:
  virtual ~Engine() = default;
  Engine() = default;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  const std::string& name() const { return name_; }
  virtual void declare(FieldAccess& access) const = 0;
  virtual void setup(Scene&) {}
  virtual void pre_step(Scene&) {}
  virtual void step(Scene& scene) = 0;
  virtual void finish(Scene&) {}
  // After the particles were reordered (CellBinner's spatial sort: ParticleStore::permute), for
  // every engine of the pipeline, in list order, before the next engine runs: particle `old` is
  // now at new_index_of_old[old]. Fields move with their particles; an engine that keeps particle
  // indices or per-particle data outside the store across steps remaps them here.
  virtual void reordered(Scene&, const std::vector<std::int32_t>& /*new_index_of_old*/) {}
  // Checkpoint and restart (engine/io/checkpoint.hpp): list every member that evolves during a
  // run and is not in the field store or the Scene (flags, counters, window sums, file lists),
  // one io(name, member) call each; the same function saves and loads. On restart it runs after
  // setup() and after reordered() gave the setup-time data the checkpoint's particle order.
  // Caches derived from the store or the neighbour list need not be listed.
  virtual void persist(Scene&, StateIO&) {}
  // Lines `mdsph plan` prints under the engine after setup: what it derived (TLSPH's time
  // strides per level, ...). Nothing by default.
  virtual std::vector<std::string> plan_notes(const Scene&) const { return {}; }

  const Trigger& trigger() const { return trigger_; }
  const ParamTable& params() const { return params_; }
  const std::string& origin() const { return origin_; }
  void set_origin(std::string origin) { origin_ = std::move(origin); }

 protected:
  explicit Engine(const ParamTable& params) : params_(params) {}
  Trigger trigger_;

 private:
  friend class Registry;
  std::string name_;
  ParamTable params_;
  std::string origin_;  // scene file:line that created the engine, for messages
};

}  // namespace mdsph
