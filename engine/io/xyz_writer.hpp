// XYZWriter: one extended-XYZ text file per output step (PREFIX_NNNNNN.xyz, the step numbering
// of VTKWriter's VTUs), the format OVITO, ASE and the scene function read_xyz{} read. Line 2
// carries the box (Lattice, Origin, pbc), the column list (Properties), Time (ps), Step, the
// units of the columns, the kind codes and the group names of the `group` bits. Columns:
// species, pos (Å), id, kind, group, then the chosen fields (output_fields.hpp: eV/Å³ written
// as GPa), particles in id order, every real number in its shortest form that reads back to the
// same double. docs/outputs.md describes the file.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/io/output_fields.hpp"
#include "engine/io/stress_window.hpp"

namespace mdsph {

class XYZWriter : public Engine {
 public:
  static constexpr const char* kDoc =
      "Writes PREFIX_NNNNNN.xyz (extended XYZ, one file per output step: OVITO loads the series "
      "as PREFIX_*.xyz, ASE reads each frame) every `every` steps. Line 2: Lattice, Origin (Å), "
      "Properties, pbc, Time (ps), Step, Units, Kinds (0 MD, 1 SPH), Groups (the names of the "
      "group bits). Columns: species (by mass, see `species`), pos (Å), id, kind, group, then "
      "`fields` (default: velocity as velo (Å/ps), force (eV/Å), mass (amu), potential_energy "
      "(eV), stress (GPa, xx yy zz xy yz xz, tension positive), von_mises (GPa), density "
      "(amu/Å³), pressure (GPa), plastic_strain, as the scene's engines provide them); rows in "
      "id order, numbers in shortest round-trip form.";
  static ParamSchema schema();
  explicit XYZWriter(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void reordered(Scene& scene, const std::vector<std::int32_t>& new_index_of_old) override;
  void persist(Scene& scene, StateIO& io) override;

  // The file name of step `step`: PREFIX_NNNNNN.xyz (at least 6 digits).
  std::string file_name(long step) const;
  // The frame of the scene's current state, as the file holds it; the stress columns from
  // `stress` when given (the window mean), else from the store.
  std::string frame(const Scene& scene, const std::vector<Sym6>* stress = nullptr) const;
  // The column name of an output field in the Properties key (velocity -> velo, else its name).
  static std::string column_name(const io::OutputField& f);
  // The species written for a particle of mass `mass` (amu).
  const std::string& species_of(double mass) const;

 private:
  std::string prefix_;
  std::vector<std::string> requested_;                   // empty = the default fields
  std::vector<std::pair<std::string, double>> species_;  // name, mass (amu): given, then table
  std::vector<io::OutputField> columns_;                 // resolved at setup, after group
  io::StressWindow window_;
  mutable std::vector<std::size_t> order_;  // scratch: indices in id order
};

}  // namespace mdsph
