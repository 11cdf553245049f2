// Scene: everything a run evolves — box, time, particle store, groups, neighbour list — plus the
// per-step demand flags that tell providers of optional fields whether anyone reads them now.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/neighbor/neighbor_list.hpp"
#include "engine/core/particle_store.hpp"

namespace mdsph {

// The SPH discretisation shared by all SPH engines of a scene, set by the Lua call sph{...}.
struct SPHSettings {
  bool defined = false;
  std::string kernel = "cubic_spline";  // cubic_spline | wendland_c2
  double spacing = 0;                   // Δx, initial particle spacing (Å)
  double h = 0;                         // smoothing length = h_factor · Δx (Å)
  double rho0 = 0;                      // reference density (amu/Å³)
  double support() const { return 2.0 * h; }
  // Set by SPHStress at setup from its material, read by SPHForce (viscosity, time step guard).
  double c0 = 0;  // bulk sound speed sqrt(K/ρ0), Å/ps
  double cL = 0;  // P-wave speed sqrt((K + 4G/3)/ρ0), Å/ps
};

// A global quantity an engine reports each step it runs; History writes one column per entry.
struct Observable {
  std::string name;  // column name, with its unit: "indenter_force[eV/A]"
  double value = 0;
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
  std::string scene_file;     // for messages and output metadata
  bool dry_run = false;       // `mdsph plan`: set up, but open no output files
  bool initial_pass = false;  // true during the step-0 pass (no time has elapsed)
  SPHSettings sph;

  // Observables, in registration order (History columns). register_observable returns a stable
  // index; engines write observables[index].value when they run.
  std::vector<Observable> observables;
  std::size_t register_observable(const std::string& name);

  // Groups: bit k of the `group` field = membership of group_names[k]. "all" is implicit.
  std::vector<std::string> group_names;
  std::uint32_t group_bit(const std::string& name);         // creates the group if new
  std::uint32_t find_group(const std::string& name) const;  // ConfigError if unknown; 0 = all

  // SPH pair forces of the last SPHForce step, per neighbour-list entry (eV/Å, the force on the
  // row particle; zero for pairs SPHForce did not compute). Kept only while `keep` is set, by
  // an engine that works on pair forces (TorqueScaling).
  struct PairForces {
    bool keep = false;
    std::vector<Vec3> f;
  } sph_pair_forces;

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
