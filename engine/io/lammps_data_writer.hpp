// LAMMPSDataWriter: the MD atoms as a LAMMPS data file (atom_style atomic with image flags,
// Masses, Velocities; numbers with %.17g), every `every` steps to PREFIX_NNNNNN.data and, by
// default, the final state of the run to PREFIX_final.data. The format is format_lammps_data
// (engine/build/lammps_data.hpp); LAMMPS reads the files with read_data.
#pragma once

#include <string>
#include <vector>

#include "engine/core/engine.hpp"

namespace mdsph {

class LAMMPSDataWriter : public Engine {
 public:
  static constexpr const char* kDoc =
      "Writes the MD atoms as a LAMMPS data file (read_data, atom_style atomic, metal units): "
      "the box (Å), Masses (amu), Atoms (id type x y z in Å, image flags 0: mdsph does not count "
      "boundary crossings), Velocities (Å/ps), all with %.17g. Every `every` steps (step 0 "
      "included) to PREFIX_NNNNNN.data, and with `final` at the end of the run to "
      "PREFIX_final.data. Ids and types are those read by read_lammps_data{}, else mdsph id + 1 "
      "and one type per distinct mass (ascending).";
  static ParamSchema schema();
  explicit LAMMPSDataWriter(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void finish(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

 private:
  std::string prefix_;
  bool final_ = true;
  unsigned kinds_ = 1;                // bit k = Kind k written
  std::vector<std::string> written_;  // PREFIX_NNNNNN.data files, in order

  void write(const Scene& scene, const std::string& file) const;
};

}  // namespace mdsph
