// LAMMPS data files (the `read_data` / `write_data` format), atom_style atomic, orthorhombic box.
// Reading: read_lammps_data (the scene function read_lammps_data{}); writing: format_lammps_data
// (the LAMMPSDataWriter engine, engine/io/lammps_data_writer.hpp).
//
// Ids and types: the atoms become mdsph particles in the order of their LAMMPS ids (the smallest
// LAMMPS id gets the next mdsph id, usually 0), so the mdsph id is the rank of the LAMMPS id; the
// LAMMPS id itself is kept in the particle field `lammps_id` and the atom type in `atom_type`, and
// the writer writes both back. Image flags are read (and checked to be integers) but not kept:
// mdsph wraps positions along periodic axes itself and does not count crossings.
#pragma once

#include <array>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "engine/core/scene.hpp"

namespace mdsph {

struct LammpsDataOptions {
  Kind kind = Kind::MD;
  // LAMMPS boundary letters per axis (parse_lammps_boundary): p periodic; f, s, m not.
  std::array<char, 3> boundary{'p', 'p', 'p'};
  // Masses by atom type (amu), one per type 1..M: replace the file's Masses section. Empty: the
  // Masses section must give every type.
  std::vector<double> masses;
};

struct LammpsDataResult {
  std::size_t atoms = 0;
  int types = 0;
  bool velocities = false;            // the file had a Velocities section
  std::vector<std::string> warnings;  // "path:line: skipped section 'Pair Coeffs' ..."
};

// "ppp", "pfp", "p s p": three letters from p, f, s, m (spaces between them allowed). ConfigError
// naming `what` (e.g. "read_lammps_data: boundary") otherwise.
std::array<char, 3> parse_lammps_boundary(const std::string& letters, const std::string& what);

// Sets the box (from xlo xhi, ylo yhi, zlo zhi; periodic along the `p` axes) and appends the atoms
// with their masses (by type) and velocities (Å/ps; zero without a Velocities section). Along a
// non-periodic axis every atom must lie inside [lo, hi]. ConfigError "path:line: ..." on bad input.
LammpsDataResult read_lammps_data(Scene& scene, const std::string& path,
                                  const LammpsDataOptions& options);
LammpsDataResult read_lammps_data(Scene& scene, std::istream& in, const std::string& path,
                                  const LammpsDataOptions& options);

// The particles of `kinds` (bit k = Kind k: 1 = MD only, 3 = MD and SPH) as a LAMMPS data file,
// atom_style atomic with image flags 0, Masses and Velocities; numbers printed with %.17g.
// Positions are wrapped into the box along periodic axes (Box::wrap; a no-op inside the box).
// Ids: `lammps_id` where every written particle has one (> 0, read from a data file), else
// mdsph id + 1. Types: `atom_type` where every written particle has one, else one type per
// distinct mass (ascending). ConfigError when a type would have two masses.
std::string format_lammps_data(const Scene& scene, unsigned kinds, const std::string& title);
// The type check of format_lammps_data alone (ConfigError when a type would have two masses).
void check_lammps_types(const Scene& scene, unsigned kinds);

}  // namespace mdsph
