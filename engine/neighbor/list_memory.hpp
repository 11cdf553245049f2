// The memory a neighbour-list build needs, estimated at setup from the box, the list radius
// (largest cutoff + skin) and the particles before anything is allocated, and the limit it is
// checked against (CellBinner::setup): a cutoff or box far beyond the machine's memory is a
// ConfigError naming the parameter and the estimate, not a std::bad_alloc after gigabytes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/core/box.hpp"

namespace mdsph {

// What NeighborList::build allocates, in bytes (double: the counts of a bad scene overflow
// integers). The pair count is an estimate (the particles' mean density times the sphere of the
// list radius); the rest is exact for the grid build() uses.
struct ListEstimate {
  std::array<double, 3> cells{};  // cell grid per axis (build(): at most 1024)
  double cell_bytes = 0;          // cell offsets and fill pointers
  double images = 0;              // entries of the periodic image tables
  double image_bytes = 0;
  double neighbours = 0;      // mean partners per particle within the list radius (both directions)
  double pairs = 0;           // entries of the half list
  double pair_bytes = 0;      // at the build's peak: per-thread entry buffers and the list
  double particle_bytes = 0;  // per-particle arrays of the build
  double total() const { return cell_bytes + image_bytes + pair_bytes + particle_bytes; }
};

// The estimate for a list of radius `radius` (Å) over particles x in `box`. The density is the
// particle count over the box volume along periodic axes and over the particles' extent along
// open ones (at least the sphere's diameter there: a thin layer has no partners beyond it).
ListEstimate estimate_list(const Box& box, const std::vector<Vec3>& x, double radius);

// The machine's physical memory in bytes (sysconf(_SC_PHYS_PAGES) x sysconf(_SC_PAGESIZE)),
// 0 when unknown.
double physical_memory_bytes();

// ConfigError when the estimate for cutoff + skin exceeds limit_bytes: names the parameter that
// sets the cutoff (`cutoff_source`, e.g. "LJForce{cutoff}", located at
// `cutoff_origin`, the scene's file:line) or the box, the estimate in GiB and what would fit.
// limit_bytes <= 0: no check.
void check_list_memory(const Box& box, const std::vector<Vec3>& x, double cutoff, double skin,
                       const std::string& cutoff_source, const std::string& cutoff_origin,
                       double limit_bytes);

}  // namespace mdsph
