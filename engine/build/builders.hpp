// Scene builders: particle creation and initial conditions, called from Lua scene scripts.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>

#include "engine/core/scene.hpp"

namespace mdsph {

struct FccSpec {
  double a = 4.05996;                 // lattice constant, Å
  std::array<int, 3> cells{1, 1, 1};  // conventional cells along x, y, z
  Vec3 origin = Vec3::Zero();         // Å, corner of the block
  double mass = 26.9815;              // amu
  Kind kind = Kind::MD;
  std::uint32_t groups = 0;
  // Sites inside this box (lo inclusive, hi exclusive, Å) are left out: the hole a finer level
  // or the MD region fills (nested shells of graded SPH).
  std::optional<std::array<Vec3, 2>> exclude;
};
// x[100] y[010] z[001]; atoms at (0,0,0), (½,½,0), (½,0,½), (0,½,½)·a per cell, cells in x-y-z
// order. Returns the number of particles created.
std::size_t build_fcc(Scene& scene, const FccSpec& spec);

struct Selection {
  std::optional<std::array<int, 2>> layers;  // inclusive layer range along `axis`
  int axis = 1;                              // 0 x, 1 y, 2 z
  double spacing = 0;                        // layer spacing, Å (required with layers)
  std::optional<Vec3> region_lo, region_hi;  // box region, Å (lo inclusive, hi exclusive)
};
// Layers are counted from the lowest particle along `axis`: layer k holds particles whose
// coordinate rounds to min + k·spacing. Returns the selected particle indices.
std::vector<std::size_t> select_particles(const Scene& scene, const Selection& sel);

// Gaussian velocities at `temperature` (K) for the particles in `group_mask` (0 = all),
// zero net momentum, rescaled to the exact temperature with 3N-3 degrees of freedom.
void assign_velocities(Scene& scene, double temperature, std::uint64_t seed,
                       std::uint32_t group_mask);
// Put the particles in a random order (reproducible with the seed): every field, id included,
// moves with its particle. For benchmarks of memory locality (CellBinner sorts them back).
void shuffle_particles(Scene& scene, std::uint64_t seed);

// Extended XYZ: line 1 N (at least 1); line 2 with Lattice="..." (orthorhombic), optional
// Origin="...", Properties=species:S:1:pos:R:3 (other columns, declared there, allowed; mass:R:1,
// velo:R:3 and id:I:1 are read), pbc="T T F". Sets the box and appends the atoms. Masses by
// species from `masses` or a built-in table (a mass column: every mass > 0). ConfigError on bad
// input, with file:line: among others an atom count on line 1 that disagrees with the atom lines
// (fewer lines, or more non-blank lines after them: one frame only), an atom line with more or
// fewer columns than Properties declares, an id of the id column that appears twice. The path
// must name a regular file (require_regular_file).
std::size_t read_extended_xyz(Scene& scene, const std::string& path, Kind kind,
                              const std::map<std::string, double>& masses);
// The same from a stream; `path` names it in the messages.
std::size_t read_extended_xyz(Scene& scene, std::istream& in, const std::string& path, Kind kind,
                              const std::map<std::string, double>& masses);

double standard_mass(const std::string& species);  // amu, 0 if unknown
// The built-in table of standard_mass (species -> amu), which read_extended_xyz falls back on.
const std::map<std::string, double>& standard_masses();

}  // namespace mdsph
