// Scene: everything a run evolves — box, time, particle store, groups, neighbour list — plus the
// per-step demand flags that tell providers of optional fields whether anyone reads them now.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/box.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particle_store.hpp"

namespace mdsph {

struct Scene {
  Box box;
  double dt = 1.0e-3;  // ps
  double time = 0.0;   // ps, simulated time of the current state
  long step = 0;       // index of the current state (0 = initial)
  long last_step = 0;  // index of the final state of this run
  ParticleStore particles;
  NeighborList neighbors;
  std::filesystem::path output_dir = ".";
  std::string scene_file;  // for messages and output metadata
  bool dry_run = false;    // `mdsph plan`: set up, but open no output files

  // Groups: bit k of the `group` field = membership of group_names[k]. "all" is implicit.
  std::vector<std::string> group_names;
  std::uint32_t group_bit(const std::string& name);         // creates the group if new
  std::uint32_t find_group(const std::string& name) const;  // ConfigError if unknown; 0 = all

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
