#include "engine/io/vtk_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <type_traits>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/tensor.hpp"
#include "engine/core/units.hpp"
#include "engine/io/output_fields.hpp"
#include "engine/io/output_files.hpp"
#include "engine/io/output_folder.hpp"

namespace mdsph {

namespace {

// One point array from a field's values (value i -> tuple i), scaled to the output unit.
template <class T>
void add_array(vtkPointData* pd, const io::OutputField& f, const std::vector<T>& data,
               std::size_t n) {
  const vtkIdType count = static_cast<vtkIdType>(n);
  if constexpr (std::is_same_v<T, std::int64_t>) {
    vtkNew<vtkTypeInt64Array> arr;
    arr->SetName(f.name.c_str());
    arr->SetNumberOfTuples(count);
    for (std::size_t i = 0; i < n; ++i) arr->SetValue(static_cast<vtkIdType>(i), data[i]);
    pd->AddArray(arr);
  } else if constexpr (std::is_integral_v<T>) {
    vtkNew<vtkIntArray> arr;
    arr->SetName(f.name.c_str());
    arr->SetNumberOfTuples(count);
    for (std::size_t i = 0; i < n; ++i)
      arr->SetValue(static_cast<vtkIdType>(i), static_cast<int>(data[i]));
    pd->AddArray(arr);
  } else {
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(f.name.c_str());
    const int nc = f.components;
    if (nc > 1) arr->SetNumberOfComponents(nc);
    const auto names = io::component_names(f, true);
    for (std::size_t c = 0; c < names.size(); ++c) arr->SetComponentName(int(c), names[c].c_str());
    arr->SetNumberOfTuples(count);
    const double scale = f.scale;
    double tuple[9];
    for (std::size_t i = 0; i < n; ++i) {
      if (f.von_mises) {
        if constexpr (std::is_same_v<T, Sym6>)
          arr->SetValue(static_cast<vtkIdType>(i), von_mises(data[i]) * scale);
      } else if constexpr (std::is_same_v<T, double>) {
        arr->SetValue(static_cast<vtkIdType>(i), scale * data[i]);
      } else {
        for (int c = 0; c < nc; ++c) tuple[c] = io::component(data[i], c) * scale;
        arr->SetTuple(static_cast<vtkIdType>(i), tuple);
      }
    }
    pd->AddArray(arr);
  }
}

}  // namespace

void write_particles_vtu(const Scene& scene, const std::vector<io::OutputField>& arrays,
                         const std::filesystem::path& path, const std::vector<Sym6>* stress) {
  const auto& ps = scene.particles;
  const std::size_t n = ps.size();
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) points->SetPoint(static_cast<vtkIdType>(i), ps.x()[i].data());
  grid->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  for (std::size_t i = 0; i < n; ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    cells->InsertNextCell(1, &id);
  }
  grid->SetCells(VTK_VERTEX, cells);

  auto* pd = grid->GetPointData();
  for (const auto& f : arrays) {
    if (stress && f.source->name == "stress") {  // possibly the window mean
      add_array(pd, f, *stress, n);
      continue;
    }
    ps.visit(f.source->name, [&](const auto& data) { add_array(pd, f, data, n); });
  }
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(scene.time);
  grid->GetFieldData()->AddArray(time);

  // VTK writes into memory and the file is written here, with every write checked (VTK's own
  // file error path crashes on a full disk).
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw IOError("VTKWriter: VTK could not encode " + path.string());
  write_file_atomically(path, writer->GetOutputString());
}

std::vector<io::OutputField> allocated_output_fields(const Scene& scene) {
  std::vector<io::OutputField> out;
  for (const auto& a : io::output_field_names()) {
    io::OutputField f = io::output_field(a, "VTKWriter");
    if (scene.particles.has(f.source->name)) out.push_back(std::move(f));
  }
  return out;
}

std::vector<std::string> VTKWriter::valid_arrays() {
  return io::output_field_names();
}

ParamSchema VTKWriter::schema() {
  return {
      p_int("every", 100, 0, {}, "steps", "write every N steps (0 = never); step 0 included"),
      p_string("prefix", std::string("particles"), "file name prefix inside the output folder"),
      p_list("fields", {},
             "arrays to write: any particle field by name, or von_mises (default: id, kind, "
             "group, velocity, force, mass, potential_energy, stress, von_mises, density, "
             "pressure, plastic_strain, as the scene provides them)"),
      p_int("average", 1, 1, {}, "steps",
            "stress and von_mises are the mean stress over the last `average` steps up to each "
            "file (<= every; 1 = instantaneous; docs/physics.md §12 maps use 1000 steps = 1 ps)"),
  };
}

VTKWriter::VTKWriter(const ParamTable& p)
    : Engine(p), prefix_(p.get_string("prefix")), requested_(p.get_list("fields")) {
  trigger_.every = p.get_int("every");
  trigger_.window = p.get_int("average");
  if (trigger_.every > 0 && trigger_.window > trigger_.every)
    throw ConfigError("VTKWriter: average (" + std::to_string(trigger_.window) +
                      " steps) must not exceed every (" + std::to_string(trigger_.every) + ")");
  for (const auto& f : requested_) io::output_field(f, "VTKWriter: fields");
  if (prefix_.empty() || prefix_.find('/') != std::string::npos)
    throw ConfigError("VTKWriter: prefix must be a non-empty file name without '/'");
}

void VTKWriter::declare(FieldAccess& access) const {
  access.reads("position");
  access.writes_file(prefix_ + ".pvd");
  access.writes_file(prefix_ + "_NNNNNN.vtu");
  if (requested_.empty()) {
    for (const auto& f : field_catalogue())
      if (f.default_output()) access.reads_if_available(f.name);
    return;
  }
  for (const auto& a : requested_) access.reads(io::output_field(a, "VTKWriter").source->name);
}

void VTKWriter::setup(Scene& scene) {
  arrays_ = io::resolve_output_fields(scene.particles, requested_, "VTKWriter");
  written_.clear();
}

// The stress window sum is per particle: it follows the particles.
void VTKWriter::reordered(Scene&, const std::vector<std::int32_t>& new_index_of_old) {
  window_.reordered(new_index_of_old);
}

void VTKWriter::step(Scene& scene) {
  // Time average of the stress over the window ending at this file (or the instantaneous one).
  if (!window_.sample(scene.particles, trigger_, scene.step)) return;
  const std::vector<Sym6>* stress = window_.stress();
  char name[64];
  std::snprintf(name, sizeof name, "_%06ld.vtu", scene.step);
  const std::string file = prefix_ + name;
  write_particles_vtu(scene, arrays_, output_path(scene, file), stress);
  written_.emplace_back(scene.time, file);
  write_collection(scene);
}

void VTKWriter::write_collection(const Scene& scene) const {
  std::ostringstream pvd;
  pvd.precision(12);
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& [t, f] : written_)
    pvd << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  pvd << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(output_path(scene, prefix_ + ".pvd"), pvd.str());
}

// On restart: the files listed at the checkpoint stay; the ones a killed run wrote after it are
// removed (the restarted run writes them again), and the collection lists the kept ones.
void VTKWriter::persist(Scene& scene, StateIO& io) {
  io("written", written_);
  window_.persist(io);  // "stress_sum", "samples"
  if (!io.loading() || scene.dry_run) return;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(scene.output_dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = name.size() == prefix_.size() + 11 && name.rfind(prefix_ + "_", 0) == 0 &&
                      name.compare(name.size() - 4, 4, ".vtu") == 0;
    const bool kept = std::any_of(written_.begin(), written_.end(),
                                  [&](const auto& w) { return w.second == name; });
    if (ours && !kept && is_own_output(scene, name)) std::filesystem::remove(entry.path(), ec);
  }
  write_collection(scene);
}

}  // namespace mdsph
