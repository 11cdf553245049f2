// Scene: everything a run evolves — box, time, particle store, groups, neighbour list — plus the
// per-step demand flags that tell providers of optional fields whether anyone reads them now.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/core/particle_store.hpp"
#include "engine/core/sph_settings.hpp"
#include "engine/neighbor/neighbor_list.hpp"

namespace mdsph {

class OutputFolder;  // engine/io/output_folder.hpp
struct LJPair;       // engine/md/lj_pair.hpp

// A global quantity an engine reports each step it runs; History writes one column per entry.
struct Observable {
  std::string name;  // column name, with its unit: "indenter_force[eV/A]"
  double value = 0;
  std::string source;  // the engine that registered it, "Probe (scene.lua:12)", for messages
};

struct Scene {
  Box box;
  double dt = 1.0e-3;  // ps
  double time = 0.0;   // ps, simulated time of the current state
  long step = 0;       // index of the current state (0 = initial)
  long last_step = 0;  // index of the final state of this run
  ParticleStore particles;
  NeighborList neighbors;
  std::filesystem::path output_dir = ".";
  // The output folder's lock and manifest while `mdsph run` holds it (engine/io/output_folder.hpp;
  // writers claim their files through io's output_path); null in `mdsph plan` and unit tests.
  OutputFolder* outputs = nullptr;
  std::string scene_file;     // for messages and output metadata
  bool dry_run = false;       // `mdsph plan`: set up, but open no output files
  bool initial_pass = false;  // true during the step-0 pass (no time has elapsed)
  SPHSettings sph;
  // How often the box grew along a shrink-wrapped axis (engine/core/box_growth.hpp) in this run,
  // and the messages of the growths not yet reported (drained by `mdsph run` into its log).
  long box_growths = 0;
  std::vector<std::string> log;

  // The resource "observables", in registration order (History columns). An engine that
  // declares writes("observables") registers its entries at setup (register_observable returns
  // a stable index) and writes observables[index].value when it runs.
  std::vector<Observable> observables;
  // ConfigError when another engine registered the same name (naming both engines).
  std::size_t register_observable(const std::string& name);
  // The engine whose setup runs now, "Name (file:line)" (set by the pipeline): the source of the
  // observables it registers.
  std::string setting_up;

  // Groups: bit k of the `group` field = membership of group_names[k]. "all" is implicit.
  std::vector<std::string> group_names;
  std::uint32_t group_bit(const std::string& name);         // creates the group if new
  std::uint32_t find_group(const std::string& name) const;  // ConfigError if unknown; 0 = all
  // The number of particles in a group (mask from find_group; 0 = all).
  std::size_t group_size(std::uint32_t mask) const;
  // find_group, and a ConfigError "group 'NAME' is empty (no particle selected at setup): WHY"
  // when it selects no particle. Groups are final at setup: the builder calls of the scene
  // script (box, fcc, select, read_xyz, ...) have all run by then.
  std::uint32_t find_nonempty_group(const std::string& name, const std::string& why) const;

  // Restart (engine/io/checkpoint.hpp): set while the run is being continued from a
  // checkpoint, so that writers continue their files instead of starting them.
  bool restarting = false;
  // Time, box, observables, groups, neighbour list and particle store, for checkpoints.
  void persist(StateIO& io);

  // The resource "sph_pair_forces": SPH pair forces of the last SPHForce step, per
  // neighbour-list entry (eV/Å, the force on the row particle; zero for pairs SPHForce did not
  // compute). SPHForce provides it on demand: it fills `f` on steps where an engine that reads
  // it (TorqueScaling) runs.
  struct PairForces {
    std::vector<Vec3> f;
  } sph_pair_forces;

  // The resource "lj_virial": on the steps an engine that reads it runs, LJForce leaves each
  // atom's pair virial W_i = sum_j fpair(r_ij^2) x_ij (x) x_ij (eV; the MD-MD pairs) in the
  // field `stress` as sigma_i = scale W_i, and records the step, the scale (1/Å³) and its pair
  // law here. BridgeForce reads it back for its transition atoms instead of summing the pairs
  // again (when its own LJ law is the same).
  struct LJVirial {
    long step = -1;
    double scale = 0;
    const LJPair* pair = nullptr;  // the provider's law (LJForce's own, lives as long as it)
  } lj_virial;

  // Bumped by the pipeline after every engine call that may have moved particles (an engine that
  // declares writes("position")). Caches of position-derived data (sph::pair_cache) compare it.
  long position_version = 0;

  // Kernel values of the neighbour-list pairs at the current positions (engine/sph/sph_pairs.hpp
  // computes and reads them), per list entry e: W (1/Å³) and W'(r)/r (1/Å⁵, so grad_i W_ij =
  // dwr x_ij); both 0 for entries beyond the kernel support.
  struct SPHPairs {
    std::vector<double> w, dwr;
    // What they were computed from.
    long version = -1, builds = -1, step = -1;
    std::size_t particles = 0;
    double h = 0;
  } sph_pairs;

  // Demand flags for optional ("provided") fields; true on steps where a reader runs.
  std::map<std::string, bool, std::less<>> demand;
  bool demanded(std::string_view field) const {
    auto it = demand.find(field);
    return it != demand.end() && it->second;
  }
  // A stable pointer to a demand flag, for engines to resolve once at setup.
  const bool* demand_flag(std::string_view field) { return &demand[std::string(field)]; }
};

}  // namespace mdsph
