#include "engine/io/vtk_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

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
#include "engine/io/output_files.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/tensor.hpp"
#include "engine/core/units.hpp"

namespace mdsph {

namespace {

const std::vector<std::string> kArrays = {
    "id",     "kind",      "group",   "velocity", "force",         "mass", "potential_energy",
    "stress", "von_mises", "density", "pressure", "plastic_strain"};

}  // namespace

std::vector<std::string> VTKWriter::valid_arrays() {
  return kArrays;
}

ParamSchema VTKWriter::schema() {
  return {
      p_int("every", 100, 0, {}, "steps", "write every N steps (0 = never); step 0 included"),
      p_string("prefix", std::string("particles"), "file name prefix inside the output folder"),
      p_list("fields", {}, "arrays to write (default: all the scene provides)"),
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
  for (const auto& f : requested_) {
    bool ok = false;
    for (const auto& a : kArrays) ok = ok || a == f;
    if (!ok) {
      std::string valid;
      for (const auto& a : kArrays) valid += (valid.empty() ? "" : ", ") + a;
      throw ConfigError("VTKWriter: unknown array '" + f + "' in fields; valid arrays: " + valid);
    }
  }
  if (prefix_.empty() || prefix_.find('/') != std::string::npos)
    throw ConfigError("VTKWriter: prefix must be a non-empty file name without '/'");
}

void VTKWriter::declare(FieldAccess& access) const {
  access.reads("position");
  if (requested_.empty()) {
    for (const auto& a : kArrays)
      if (a != "von_mises") access.reads_if_available(a);
    return;
  }
  for (const auto& a : requested_) access.reads(a == "von_mises" ? "stress" : a);
}

void VTKWriter::setup(Scene& scene) {
  arrays_.clear();
  for (const auto& a : kArrays) {
    const bool wanted = requested_.empty() ||
                        std::find(requested_.begin(), requested_.end(), a) != requested_.end();
    const std::string field = a == "von_mises" ? "stress" : a;
    if (wanted && scene.particles.has(field)) arrays_.push_back(a);
  }
  written_.clear();
}

void VTKWriter::step(Scene& scene) {
  const auto& ps = scene.particles;
  const std::size_t n = ps.size();
  // Time average of the stress over the window ending at this file (or the instantaneous one).
  const std::vector<Sym6>* stress = ps.has("stress") ? &ps.get<Sym6>("stress") : nullptr;
  if (trigger_.window > 1 && stress) {
    if (sum_.size() != n) sum_.assign(n, Sym6::Zero()), samples_ = 0;
    for (std::size_t i = 0; i < n; ++i) sum_[i] += (*stress)[i];
    ++samples_;
    if (!trigger_.reports(scene.step)) return;
    for (auto& x : sum_) x /= double(samples_);
    mean_.swap(sum_);
    sum_.assign(n, Sym6::Zero());
    samples_ = 0;
    stress = &mean_;
  } else if (!trigger_.reports(scene.step)) {
    return;
  }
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
  auto vec3 = [&](const char* name, const std::vector<Vec3>& data) {
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(name);
    arr->SetNumberOfComponents(3);
    arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i) arr->SetTuple(static_cast<vtkIdType>(i), data[i].data());
    pd->AddArray(arr);
  };
  for (const auto& a : arrays_) {
    if (a == "id") {
      vtkNew<vtkTypeInt64Array> arr;
      arr->SetName("id");
      arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
      for (std::size_t i = 0; i < n; ++i) arr->SetValue(static_cast<vtkIdType>(i), ps.id()[i]);
      pd->AddArray(arr);
    } else if (a == "kind" || a == "group") {
      vtkNew<vtkIntArray> arr;
      arr->SetName(a.c_str());
      arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
      for (std::size_t i = 0; i < n; ++i)
        arr->SetValue(static_cast<vtkIdType>(i),
                      a == "kind" ? ps.kind()[i] : static_cast<int>(ps.group()[i]));
      pd->AddArray(arr);
    } else if (a == "velocity") {
      vec3("velocity", ps.v());
    } else if (a == "force") {
      vec3("force", ps.f());
    } else if (a == "mass" || a == "potential_energy" || a == "density" || a == "pressure" ||
               a == "plastic_strain") {
      const auto& data = ps.get<double>(a);
      const double scale = a == "pressure" ? units::kEvPerA3ToGPa : 1.0;
      vtkNew<vtkDoubleArray> arr;
      arr->SetName(a.c_str());
      arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
      for (std::size_t i = 0; i < n; ++i) arr->SetValue(static_cast<vtkIdType>(i), scale * data[i]);
      pd->AddArray(arr);
    } else if (a == "stress") {
      const auto& s = *stress;
      vtkNew<vtkDoubleArray> arr;
      arr->SetName("stress");
      arr->SetNumberOfComponents(6);
      const char* comp[] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
      for (int c = 0; c < 6; ++c) arr->SetComponentName(c, comp[c]);
      arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
      for (std::size_t i = 0; i < n; ++i) {
        const Sym6 g = s[i] * units::kEvPerA3ToGPa;
        arr->SetTuple(static_cast<vtkIdType>(i), g.data());
      }
      pd->AddArray(arr);
    } else if (a == "von_mises") {
      const auto& s = *stress;
      vtkNew<vtkDoubleArray> arr;
      arr->SetName("von_mises");
      arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
      for (std::size_t i = 0; i < n; ++i)
        arr->SetValue(static_cast<vtkIdType>(i), von_mises(s[i]) * units::kEvPerA3ToGPa);
      pd->AddArray(arr);
    }
  }
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(scene.time);
  grid->GetFieldData()->AddArray(time);

  char name[64];
  std::snprintf(name, sizeof name, "_%06ld.vtu", scene.step);
  const std::string file = prefix_ + name;
  const auto path = scene.output_dir / file;
  const std::string tmp = path.string() + ".tmp";
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw std::runtime_error("VTKWriter: cannot write " + tmp);
  commit_file(tmp, path);

  written_.emplace_back(scene.time, file);
  std::ostringstream pvd;
  pvd.precision(12);
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& [t, f] : written_)
    pvd << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  pvd << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(scene.output_dir / (prefix_ + ".pvd"), pvd.str());
}

}  // namespace mdsph
