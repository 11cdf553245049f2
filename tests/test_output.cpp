// VTKWriter and History outputs, read back with VTK's own reader.
#include <doctest/doctest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "approx.hpp"
#include "engine/app/cli.hpp"
#include "engine/core/units.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const std::filesystem::path& path) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(path.string().c_str());
  reader->Update();
  return reader->GetOutput();
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("lj_crystal writes a PVD series whose VTU files carry every listed array") {
  const auto dir = test::temp_dir("vtk_series");
  std::ostringstream out, err;
  const int rc = run_cli({"run", test::source_path("scenes/lj_crystal.lua"), "--out", dir.string(),
                          "--set", "cells=2", "--set", "steps=20", "--set", "vtk_every=10"},
                         out, err);
  REQUIRE_MESSAGE(rc == 0, err.str());
  // The PVD lists the three files with their simulated times.
  const std::string pvd = slurp(dir / "particles.pvd");
  CHECK(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"particles_000000.vtu\"") !=
        std::string::npos);
  CHECK(pvd.find("timestep=\"0.01\" group=\"\" part=\"0\" file=\"particles_000010.vtu\"") !=
        std::string::npos);
  CHECK(pvd.find("timestep=\"0.02\" group=\"\" part=\"0\" file=\"particles_000020.vtu\"") !=
        std::string::npos);
  const std::string vtu = slurp(dir / "particles_000010.vtu");
  CHECK(vtu.find("format=\"binary\"") != std::string::npos);
  CHECK(vtu.find("vtkZLibDataCompressor") != std::string::npos);

  auto grid = read_vtu(dir / "particles_000020.vtu");
  REQUIRE(grid->GetNumberOfPoints() == 32);
  CHECK(grid->GetNumberOfCells() == 32);
  auto* pd = grid->GetPointData();
  const std::pair<const char*, int> arrays[] = {{"id", 1},       {"kind", 1},
                                                {"velocity", 3}, {"force", 3},
                                                {"mass", 1},     {"potential_energy", 1},
                                                {"stress", 6},   {"von_mises", 1}};
  for (const auto& entry : arrays) {  // not a structured binding: INFO captures it (clang 14)
    const char* name = entry.first;
    const int comps = entry.second;
    vtkDataArray* a = pd->GetArray(name);
    INFO("array " << name);
    REQUIRE(a != nullptr);
    CHECK(a->GetNumberOfComponents() == comps);
    CHECK(a->GetNumberOfTuples() == 32);
  }
  // Values: mass, kind, and von Mises consistent with the stress tensor (both in GPa).
  CHECK(pd->GetArray("mass")->GetTuple1(5) == test::rel(26.9815, 1e-5));
  CHECK(pd->GetArray("kind")->GetTuple1(5) == 0);
  double s[6];
  pd->GetArray("stress")->GetTuple(7, s);
  const double p = (s[0] + s[1] + s[2]) / 3;
  const double vm = std::sqrt(
      1.5 * ((s[0] - p) * (s[0] - p) + (s[1] - p) * (s[1] - p) + (s[2] - p) * (s[2] - p)) +
      3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
  CHECK(pd->GetArray("von_mises")->GetTuple1(7) == test::rel(vm, 1e-12));
  // Energy per atom near the 0 K value at 20 K: -2.9256 + O(kT) eV.
  double e = 0;
  for (int i = 0; i < 32; ++i) e += pd->GetArray("potential_energy")->GetTuple1(i);
  CHECK(e / 32 == test::rel(-2.9256, 0.01));

  // History: header names units; one row per 10 steps (steps 0, 10, 20).
  auto cols = test::read_csv(dir / "history.csv");
  CHECK(cols.at("step") == std::vector<double>{0, 10, 20});
  CHECK(cols.count("temperature[K]") == 1);
  CHECK(cols.at("temperature[K]")[0] == test::rel(20.0, 1e-5));
  CHECK(std::abs(cols.at("px[amu*A/ps]")[2]) < 1e-9);
  std::filesystem::remove_all(dir);
}

TEST_CASE("md_from_xyz with --steps 0 writes the step-0 forces of the file") {
  const auto dir = test::temp_dir("xyz_step0");
  std::ostringstream out, err;
  const std::string xyz = test::source_path("tests/data/lammps/fcc_small_box.xyz");
  const int rc = run_cli({"run", test::source_path("scenes/md_from_xyz.lua"), "--out", dir.string(),
                          "--set", "input=" + xyz, "--steps", "0"},
                         out, err);
  REQUIRE_MESSAGE(rc == 0, err.str());
  CHECK(std::filesystem::exists(dir / "particles_000000.vtu"));
  CHECK_FALSE(std::filesystem::exists(dir / "particles_000001.vtu"));
  auto grid = read_vtu(dir / "particles_000000.vtu");
  REQUIRE(grid->GetNumberOfPoints() == 32);
  // First atom of the LAMMPS reference (tests/data/lammps/fcc_small_box.ref, row 0): id 0, at
  // whatever point CellBinner's sort put it.
  vtkIdType first = -1;
  for (vtkIdType k = 0; k < grid->GetNumberOfPoints(); ++k)
    if (grid->GetPointData()->GetArray("id")->GetTuple1(k) == 0) first = k;
  REQUIRE(first >= 0);
  double f[3];
  grid->GetPointData()->GetArray("force")->GetTuple(first, f);
  CHECK(f[0] == test::rel(-0.70013183025053305, 1e-9));
  CHECK(f[1] == test::rel(1.1760124368644371, 1e-9));
  CHECK(f[2] == test::rel(0.56708157692578964, 1e-9));
  CHECK(grid->GetPointData()->GetArray("potential_energy")->GetTuple1(first) ==
        test::rel(-2.8790765523213149, 1e-9));
  // stress in GPa = virial [eV] / Omega [Å³] * 160.2177; reference vxx = -0.10393565179788807 eV.
  double s[6];
  grid->GetPointData()->GetArray("stress")->GetTuple(first, s);
  CHECK(s[0] ==
        test::rel(-0.10393565179788807 / (4.05996 * 4.05996 * 4.05996 / 4.0) * units::kEvPerA3ToGPa,
                  1e-5)
            .epsilon(1e-6));
  auto cols = test::read_csv(dir / "history.csv");
  CHECK(cols.at("step") == std::vector<double>{0});
  CHECK(cols.at("potential[eV]")[0] == test::rel(-90.124188158037143, 1e-12));
  std::filesystem::remove_all(dir);
}

TEST_CASE("VTKWriter writes a valid file for an empty particle set") {
  const auto dir = test::temp_dir("vtk_empty");
  const auto scene = dir / "empty.lua";
  std::ofstream(scene) << "box { lo = {0,0,0}, hi = {10,10,10} }\n"
                          "simulation { dt = 0.001, steps = 2 }\n"
                          "engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {},\n"
                          "          VTKWriter { every = 1 }, History { every = 1 } }\n";
  std::ostringstream out, err;
  const int rc = run_cli({"run", scene.string(), "--out", (dir / "out").string()}, out, err);
  REQUIRE_MESSAGE(rc == 0, err.str());
  auto grid = read_vtu(dir / "out" / "particles_000002.vtu");
  CHECK(grid->GetNumberOfPoints() == 0);
  CHECK(grid->GetPointData()->GetArray("velocity") != nullptr);
  CHECK(test::read_csv(dir / "out" / "history.csv").at("step").size() == 3);
  std::filesystem::remove_all(dir);
}

TEST_CASE("VTKWriter average = N writes the mean stress of the last N steps") {
  // A TLSPH column under a prescribed uniaxial strain rate: sigma_yy grows linearly with the
  // step, sigma(k) = C k (C = (K + 4G/3) rate dt). The file at step 20 with average = 10 holds
  // the mean over steps 11..20, C * 15.5; with average = 1 it holds C * 20.
  auto run = [&](int average) {
    const auto dir = test::temp_dir("vtk_average_" + std::to_string(average));
    const auto scene = dir / "avg.lua";
    std::ofstream(scene)
        << "box { lo = {0, -20, 0}, hi = {10, 60, 10}, periodic = {true, false, true} }\n"
           "block { lo = {0, 0, 0}, hi = {10, 40, 10}, spacing = 2.5, density = 1.6, group = "
           "\"col\" }\n"
           "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n"
           "simulation { dt = 0.001, steps = 20 }\n"
           "set_velocity { fn = function(x, y, z) return 0, 0.01 * (y - 20), 0 end }\n"
           "engines { ForceReset {}, TLSPH(with(materials.saitoh2010, { hardening = \"none\" "
           "})),\n"
           "  Integrator { moving = {\"col\"} }, VTKWriter { every = 20, average = "
        << average << " } }\n";
    std::ostringstream out, err;
    const int rc = run_cli({"run", scene.string(), "--out", (dir / "out").string()}, out, err);
    REQUIRE_MESSAGE(rc == 0, err.str());
    auto grid = read_vtu(dir / "out" / "particles_000020.vtu");
    const double syy = grid->GetPointData()->GetArray("stress")->GetComponent(0, 1);
    std::filesystem::remove_all(dir);
    return syy;
  };
  const double now = run(1), mean = run(10);
  // Tension: (K + 4G/3) rate t = 525.4 GPa * 0.01/ps * 0.020 ps = 0.1051 GPa at step 20.
  CHECK(now == test::rel(0.1051, 0.01));
  CHECK(mean / now == test::rel(15.5 / 20.0, 0.01));
}

TEST_CASE("every run prints the per-engine timing table") {
  const auto dir = test::temp_dir("timing");
  std::ostringstream out, err;
  const int rc = run_cli({"run", test::source_path("scenes/lj_crystal.lua"), "--out", dir.string(),
                          "--set", "cells=2", "--set", "steps=10", "--set", "vtk_every=0"},
                         out, err);
  REQUIRE(rc == 0);
  const std::string t = out.str();
  CHECK(t.find("per-engine timing") != std::string::npos);
  for (const char* e :
       {"ForceReset", "CellBinner", "LJForce", "Integrator", "VTKWriter", "History"})
    CHECK(std::regex_search(t, std::regex(std::string("\n") + e + " +[0-9]+ +[0-9.]+")));
  CHECK(std::regex_search(t, std::regex("\nLJForce +11 ")));   // step 0 + 10 steps
  CHECK(std::regex_search(t, std::regex("\nVTKWriter +0 ")));  // vtk_every = 0: never
  std::filesystem::remove_all(dir);
}
