// What the output engines (VTKWriter, Probe) can write: every particle field of field_catalogue()
// by name, plus von_mises, derived from stress. Units come from the catalogue: fields in eV/Å³
// (stress-like) are written in GPa, all others in their internal unit.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/core/particle_store.hpp"
#include "engine/core/tensor.hpp"

namespace mdsph::io {

struct OutputField {
  std::string name;                   // array / column name
  const FieldInfo* source = nullptr;  // the catalogue field read (stress for von_mises)
  bool von_mises = false;             // the von Mises equivalent of `source`
  int components = 1;                 // 1, 3, 6 or 9
  double scale = 1.0;                 // internal unit -> output unit
  std::string unit;                   // output unit ("" = dimensionless)
};

// The output names, in the order files list them: catalogue order, von_mises after stress.
const std::vector<std::string>& output_field_names();
// The output `name`; ConfigError "<owner>: unknown field ..." listing the valid names.
OutputField output_field(const std::string& name, const std::string& owner);
// The fields an output writer writes: the `requested` names in catalogue order, or (empty) the
// default outputs and von Mises; only those the store holds, and none that `skip` names (a
// writer's fixed columns).
std::vector<OutputField> resolve_output_fields(
    const ParticleStore& ps, const std::vector<std::string>& requested, const std::string& owner,
    const std::function<bool(const std::string&)>& skip = nullptr);
// Component names of a tensor-valued output: VTK style (XX, XY...) or column style (x, xy...).
// Vec3 has none in VTK files (a plain 3-vector); Mat3 is listed row by row.
std::vector<std::string> component_names(const OutputField& f, bool vtk);
// The unit in ASCII for CSV headers (Å -> A, ³ -> ^3, ² -> ^2; "" -> "1").
std::string ascii_unit(const std::string& unit);

// Component c of one value, as a double (Mat3 row by row).
inline double component(double x, int) {
  return x;
}
inline double component(int x, int) {
  return double(x);
}
inline double component(std::int64_t x, int) {
  return double(x);
}
inline double component(std::uint32_t x, int) {
  return double(x);
}
inline double component(const Vec3& x, int c) {
  return x[c];
}
inline double component(const Sym6& x, int c) {
  return x[c];
}
inline double component(const Mat3& x, int c) {
  return x(c / 3, c % 3);
}

}  // namespace mdsph::io
