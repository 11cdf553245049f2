// The pipeline's wiring checks (fields and scene resources read before they are written, SPH
// settings at declare time) and the output engines driven by the field catalogue.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "approx.hpp"
#include "engine/app/cli.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/units.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

// Write `engines` (one engine per line, from line 6 on) into a small SPH scene and run `mdsph
// plan` on it; returns the exit status, stdout + stderr in `text`.
int plan(const std::string& name, const std::string& engines, std::string& text,
         bool with_sph = true) {
  const auto dir = test::temp_dir("pipeline_" + name);
  const auto path = dir / (name + ".lua");
  std::ofstream(path)
      << "box { lo = {0, 0, 0}, hi = {20, 20, 20} }\n"
      << "block { lo = {0, 0, 0}, hi = {10, 10, 10}, spacing = 2.5, density = 1.6 }\n"
      << (with_sph ? "sph { spacing = 2.5, h_factor = 1.3, rho0 = 1.6 }\n" : "--\n")
      << "simulation { dt = 0.001, steps = 1 }\n"
      << "engines {\n"
      << engines;
  std::ostringstream out, err;
  const int rc = run_cli({"plan", path.string(), "--out", (dir / "out").string()}, out, err);
  text = out.str() + err.str();
  std::filesystem::remove_all(dir);
  return rc;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const char* kStress = "  SPHStress(materials.saitoh2010),\n";

}  // namespace

TEST_CASE("TorqueScaling in a TLSPH scene fails at plan, naming TorqueScaling and its line") {
  // Nobody computes the SPH pair forces TorqueScaling works on (only SPHForce provides them).
  std::string text;
  const int rc = plan("torque_tlsph",
                      "  ForceReset {}, CellBinner {},\n"  // line 6
                      "  TLSPH(materials.saitoh2010),\n"   // line 7
                      "  TorqueScaling {},\n"              // line 8
                      "  Integrator {} }\n",
                      text);
  CHECK(rc == kExitBadInput);
  INFO(text);
  CHECK(has(text, "torque_tlsph.lua:8: TorqueScaling reads 'sph_pair_forces', which neither"));
  CHECK(has(text, "provided by SPHForce"));
}

TEST_CASE("TorqueScaling after SPHForce plans; the plan lists resources and cutoffs per engine") {
  std::string text;
  const int rc = plan("torque_sph",
                      std::string("  ForceReset {}, CellBinner {}, SPHDensity {},\n") + kStress +
                          "  SPHForce {},\n  TorqueScaling {},\n  Integrator {},\n"
                          "  History {} }\n",
                      text);
  INFO(text);
  REQUIRE(rc == 0);
  // SPHStress writes the wave speeds, SPHForce reads them and provides the pair forces, and
  // every SPH engine states the kernel support 2h = 6.5 Å as its cutoff.
  // The plan's lines for one engine: from "N. Engine   [file:line]" to the next engine.
  const auto block = [&](const std::string& engine) {
    const auto at = text.find(". " + engine + "   [");
    REQUIRE(at != std::string::npos);
    std::smatch next;
    const std::string rest = text.substr(at + 1);
    return std::regex_search(rest, next, std::regex("\n  [0-9]+\\. |\nneighbour list"))
               ? rest.substr(0, std::size_t(next.position(0)))
               : rest;
  };
  CHECK(has(block("SPHDensity"), "neighbour cutoff: 6.5 Å"));
  CHECK(has(block("SPHStress"), "writes resources: sph_wave_speed"));
  CHECK(has(block("SPHStress"), "neighbour cutoff: 6.5 Å"));
  CHECK(has(block("SPHForce"), "reads resources: neighbors sph_wave_speed"));
  CHECK(has(block("SPHForce"), "provides resources on demand: sph_pair_forces"));
  CHECK(has(block("TorqueScaling"), "reads resources: neighbors sph_pair_forces"));
  CHECK(has(block("TorqueScaling"), "adds to resources: observables"));
  CHECK(has(block("History"), "reads resources (optional, present in this scene): observables"));
}

TEST_CASE("reading the SPH wave speed before an engine writes it fails at plan") {
  std::string text;
  // BridgeForce needs the SPH particles' stress and the wave speed set by SPHStress.
  int rc = plan("wave_speed_order",
                "  ForceReset {}, CellBinner {}, SPHDensity {},\n"  // line 6
                "  BridgeForce {},\n"                               // line 7
                "  SPHStress(materials.saitoh2010),\n"              // line 8
                "  SPHForce {}, Integrator {} }\n",
                text);
  CHECK(rc == kExitBadInput);
  CHECK_MESSAGE(has(text,
                    "wave_speed_order.lua:7: BridgeForce reads 'sph_wave_speed', which is "
                    "written only by SPHStress"),
                text);
  CHECK_MESSAGE(has(text, "wave_speed_order.lua:8), listed after it; move BridgeForce after it"),
                text);
  // No engine sets it at all: SPHForce with the stress from LJForce.
  rc = plan("wave_speed_none",
            "  ForceReset {}, CellBinner {}, LJForce {}, SPHDensity {},\n"  // line 6
            "  SPHForce {},\n"                                              // line 7
            "  Integrator {} }\n",
            text);
  CHECK(rc == kExitBadInput);
  CHECK_MESSAGE(has(text,
                    "wave_speed_none.lua:7: SPHForce reads 'sph_wave_speed', which neither "
                    "the scene nor any engine in the list writes"),
                text);
}

TEST_CASE("an SPH engine in a scene without sph{...} fails at plan with its line") {
  std::string text;
  const int rc = plan("no_sph",
                      "  ForceReset {}, CellBinner {},\n"  // line 6
                      "  SPHDensity {},\n"                 // line 7
                      "  Integrator {} }\n",
                      text, false);
  CHECK(rc == kExitBadInput);
  CHECK_MESSAGE(has(text, "no_sph.lua:7: SPHDensity: needs the SPH settings: call sph{"), text);
}

TEST_CASE("History listed before an engine that reports observables fails at plan") {
  std::string text;
  const int rc = plan("history_first",
                      "  ForceReset {},\n"             // line 6
                      "  History {},\n"                // line 7
                      "  Probe { name = \"p\" } }\n",  // line 8
                      text);
  CHECK(rc == kExitBadInput);
  CHECK_MESSAGE(has(text,
                    "history_first.lua:7: History reads 'observables', which is written "
                    "only by Probe"),
                text);
}

namespace {

// Stands in for an engine that keeps a full tensor and an int flag in the store: F_i = (i + 1)
// [1 2 3; 4 5 6; 7 8 9], yielded_i = i % 2, deviatoric stress xx = 0.01 (i + 1) eV/Å³.
class WriteState : public Engine {
 public:
  WriteState() : Engine(ParamTable{}) {}
  void declare(FieldAccess& access) const override {
    access.writes("deformation_gradient");
    access.writes("yielded");
    access.writes("deviatoric_stress");
  }
  void step(Scene& scene) override {
    auto& ps = scene.particles;
    auto& F = ps.get<Mat3>("deformation_gradient");
    auto& y = ps.get<int>("yielded");
    auto& s = ps.get<Sym6>("deviatoric_stress");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      F[i] << 1, 2, 3, 4, 5, 6, 7, 8, 9;
      F[i] *= double(i + 1);
      y[i] = int(i % 2);
      s[i] = Sym6::Zero();
      s[i][0] = 0.01 * double(i + 1);
    }
  }
};

double observable(const Scene& s, const std::string& name) {
  for (const auto& o : s.observables)
    if (o.name == name) return o.value;
  FAIL("no observable " << name);
  return 0;
}

}  // namespace

TEST_CASE("VTKWriter and Probe write any catalogue field: a 3x3 tensor, an int, a stress") {
  const auto dir = test::temp_dir("catalogue_outputs");
  Scene s;
  s.box.hi = Vec3(10, 10, 10);
  for (int i = 0; i < 3; ++i) s.particles.add(Kind::SPH, Vec3(1.0 + i, 2, 3), 1.5);
  s.output_dir = dir;
  std::vector<std::unique_ptr<Engine>> engines;
  engines.push_back(std::make_unique<WriteState>());
  engines.push_back(test::make(
      "VTKWriter", {{"every", std::int64_t(1)},
                    {"fields", std::vector<std::string>{"deformation_gradient", "yielded", "kind",
                                                        "deviatoric_stress"}}}));
  engines.push_back(test::make(
      "Probe", {{"name", std::string("F")}, {"field", std::string("deformation_gradient")}}));
  engines.push_back(test::make("Probe", {{"name", std::string("Y")},
                                         {"field", std::string("yielded")},
                                         {"reduce", std::string("sum")}}));
  engines.push_back(test::make("Probe", {{"name", std::string("S")},
                                         {"field", std::string("deviatoric_stress")},
                                         {"reduce", std::string("max")}}));
  Pipeline p(std::move(engines));
  p.setup(s);
  p.initialize(s);

  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((dir / "particles_000000.vtu").string().c_str());
  reader->Update();
  auto* pd = reader->GetOutput()->GetPointData();
  vtkDataArray* F = pd->GetArray("deformation_gradient");
  REQUIRE(F != nullptr);
  CHECK(F->GetNumberOfComponents() == 9);
  CHECK(std::string(F->GetComponentName(1)) == "XY");
  double t[9];
  F->GetTuple(1, t);  // particle 1: 2 [1 2 3; 4 5 6; 7 8 9], row by row
  for (int c = 0; c < 9; ++c) CHECK(t[c] == 2.0 * (c + 1));
  vtkDataArray* y = pd->GetArray("yielded");
  REQUIRE(y != nullptr);
  CHECK(y->GetNumberOfComponents() == 1);
  CHECK(y->GetTuple1(1) == 1);
  CHECK(y->GetTuple1(2) == 0);
  REQUIRE(pd->GetArray("kind") != nullptr);
  CHECK(pd->GetArray("kind")->GetTuple1(0) == 1);
  CHECK(pd->GetArray("velocity") == nullptr);  // not asked for
  // The catalogue says eV/Å³: written in GPa.
  vtkDataArray* dev = pd->GetArray("deviatoric_stress");
  REQUIRE(dev != nullptr);
  CHECK(dev->GetNumberOfComponents() == 6);
  CHECK(dev->GetComponent(2, 0) == test::rel(0.03 * units::kEvPerA3ToGPa, 1e-14));
  // The arrays come in catalogue order.
  CHECK(std::string(pd->GetArrayName(0)) == "kind");
  CHECK(std::string(pd->GetArrayName(3)) == "deformation_gradient");

  // Probe: one column per component (row by row for Mat3), unit from the catalogue.
  CHECK(observable(s, "F_xy[1]") == test::rel(4.0, 1e-14));  // mean of 2, 4, 6
  CHECK(observable(s, "F_zx[1]") == test::rel(14.0, 1e-14));
  CHECK(observable(s, "Y[1]") == 1.0);
  CHECK(observable(s, "S_xx[GPa]") == test::rel(0.03 * units::kEvPerA3ToGPa, 1e-14));
  std::filesystem::remove_all(dir);
}

TEST_CASE("an unknown output field lists the valid ones") {
  try {
    test::make("VTKWriter", {{"fields", std::vector<std::string>{"deformation_gradiant"}}});
    FAIL("no error");
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    CHECK(has(m, "unknown field 'deformation_gradiant'"));
    CHECK(has(m, "valid fields: id, kind, group, position, velocity"));
    CHECK(has(m, "stress, von_mises, density"));
    CHECK(has(m, "deformation_gradient"));
    CHECK_FALSE(has(m, "neighbors"));  // resources are not particle fields
  }
  try {
    test::make("Probe", {{"name", std::string("p")}, {"field", std::string("nope")}});
    FAIL("no error");
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    CHECK(has(m, "\"nope\""));
    CHECK(has(m, "valid values: id, kind, group, position"));
    CHECK(has(m, "velocity_gradient"));
  }
}

TEST_CASE("the store holds 3x3 tensors, zero for new particles") {
  ParticleStore ps;
  ps.add(Kind::SPH, Vec3::Zero(), 1.0);
  ps.allocate("velocity_gradient");
  ps.add(Kind::SPH, Vec3::Ones(), 1.0);
  const auto& L = ps.get<Mat3>("velocity_gradient");
  REQUIRE(L.size() == 2);
  CHECK(L[0].isZero(0.0));
  CHECK(L[1].isZero(0.0));
  CHECK(ps.type_of("velocity_gradient") == FieldType::Mat3);
  CHECK(components(FieldType::Mat3) == 9);
  CHECK(find_field("atom_norm") != nullptr);
  CHECK(find_field("sph_wave_speed")->resource());
}

TEST_CASE("wiring: one owner per field, file and pair set; both engines named with file:line") {
  std::string text;
  // Two integrators would kick and drift twice per step.
  int rc = plan("two_integrators",
                "  ForceReset {}, CellBinner {}, SPHDensity {},\n"  // line 6
                "  Integrator {},\n"                                // line 7
                "  Integrator {} }\n",                              // line 8
                text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text, "two_integrators.lua:8: Integrator writes 'position', which Integrator ("));
  CHECK(has(text, "two_integrators.lua:7) already writes: two time integrators"));
  // Forces are a sum: several force engines may add to them, but the same pairs only once.
  rc = plan("two_sph_forces",
            std::string("  ForceReset {}, CellBinner {}, SPHDensity {},\n") + kStress +
                "  SPHForce {},\n"  // line 8
                "  SPHForce {},\n"  // line 9
                "  Integrator {} }\n",
            text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text,
            "two_sph_forces.lua:9: SPHForce computes the SPH forces of the SPH-SPH pairs, "
            "which SPHForce ("));
  CHECK(has(text, "two_sph_forces.lua:8) already computes"));
  // An owner after an accumulator would discard the sum: the accumulator reads the field first.
  rc = plan("reset_late",
            std::string("  CellBinner {}, SPHDensity {},\n") + kStress +
                "  SPHForce {},\n"    // line 8
                "  ForceReset {},\n"  // line 9
                "  Integrator {} }\n",
            text);
  CHECK(rc == kExitBadInput);
  CHECK(has(text, "reset_late.lua:8: SPHForce reads 'force', which is written only by ForceReset"));
  // Two writers of one output file; two History files with their own names plan.
  rc = plan("two_files",
            "  ForceReset {}, Integrator {},\n"
            "  History {},\n"               // line 7
            "  History { every = 5 } }\n",  // line 8
            text);
  CHECK(rc == kExitBadInput);
  CHECK(
      has(text, "two_files.lua:8: History writes the output file 'history.csv', which History ("));
  rc = plan("two_named_files",
            "  ForceReset {}, Integrator {},\n"
            "  History {},\n"
            "  History { every = 5, file = \"coarse.csv\" } }\n",
            text);
  INFO(text);
  CHECK(rc == 0);
  CHECK(has(text, "output files: coarse.csv"));
}
