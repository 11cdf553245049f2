// VTKWriter: one binary, zlib-compressed VTU file per output step (points with vertex cells and
// one point array per field) and one PVD collection listing every file with its simulated time,
// so ParaView opens the series at once. Stress is written in GPa; von_mises is derived from it.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"
#include "engine/io/output_fields.hpp"
#include "engine/io/stress_window.hpp"

namespace mdsph {

// One VTU file of the particles' current state: the points, one array per entry of `arrays`
// (the stress array from `stress` when given: VTKWriter's window mean), the time as field data;
// written under a temporary name, then renamed. VTKWriter's files and the Watchdog's state at
// detection both go through it.
void write_particles_vtu(const Scene& scene, const std::vector<io::OutputField>& arrays,
                         const std::filesystem::path& path,
                         const std::vector<Sym6>* stress = nullptr);
// Every output array whose field the scene allocates, in file order (von_mises after stress).
std::vector<io::OutputField> allocated_output_fields(const Scene& scene);

class VTKWriter : public Engine {
 public:
  static constexpr const char* kDoc =
      "Writes PREFIX_NNNNNN.vtu (binary, zlib) every `every` steps and PREFIX.pvd listing them "
      "with their simulated times (ps). Default arrays: id, kind, group, velocity (Å/ps), force "
      "(eV/Å), mass (amu), potential_energy (eV), stress (GPa, xx yy zz xy yz xz, tension "
      "positive), von_mises (GPa), density (amu/Å³), pressure (GPa), plastic_strain, as the "
      "scene's engines provide them; `fields` names any particle field of the catalogue "
      "instead (units as the catalogue's, eV/Å³ written as GPa; 3x3 tensors as 9 components, "
      "row by row).";
  static ParamSchema schema();
  explicit VTKWriter(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void reordered(Scene& scene, const std::vector<std::int32_t>& new_index_of_old) override;
  void persist(Scene& scene, StateIO& io) override;

  // Array names a writer can be asked for.
  static std::vector<std::string> valid_arrays();

 private:
  std::string prefix_;
  std::vector<std::string> requested_;                   // empty = everything available
  std::vector<io::OutputField> arrays_;                  // resolved at setup
  std::vector<std::pair<double, std::string>> written_;  // (time, file name)
  io::StressWindow window_;                              // stress window sum and mean

  void write_collection(const Scene& scene) const;  // PREFIX.pvd listing written_
};

}  // namespace mdsph
