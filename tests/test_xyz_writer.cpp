// XYZWriter: extended-XYZ frames read back with the project's own reader (read_extended_xyz) and
// parsed column by column; the header keys; the stress window; the files removed on restart and
// the names earlier_outputs() takes for a run's.
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "approx.hpp"
#include "engine/build/builders.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/tensor.hpp"
#include "engine/core/units.hpp"
#include "engine/io/output_files.hpp"
#include "engine/io/xyz_writer.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

constexpr double kA = 4.05996;  // Å, LJ aluminium

// A 4 x 3 x 4-cell fcc crystal (192 atoms, mass 26.9815 amu = Al), periodic in x and z, free
// surfaces in y, at 300 K; group "slab" = every atom, group "top" = none.
void build_crystal(Scene& s, const std::filesystem::path& dir) {
  s.box.lo = Vec3(0.0, -4.0, 0.0);
  s.box.hi = Vec3(4 * kA, 3 * kA + 4.0, 4 * kA);
  s.box.periodic = {true, false, true};
  FccSpec spec;
  spec.a = kA;
  spec.cells = {4, 3, 4};
  spec.groups = s.group_bit("slab");
  s.group_bit("top");
  build_fcc(s, spec);
  assign_velocities(s, 300.0, 7, 0);
  s.dt = 0.002;
  s.output_dir = dir;
}

// LJ forces, velocity Verlet and an XYZWriter with `params`.
std::unique_ptr<Pipeline> make_pipeline(std::map<std::string, ParamValue> params) {
  auto engines = test::lj_engines(true);
  engines.push_back(test::make("Integrator"));
  engines.push_back(test::make("XYZWriter", std::move(params)));
  return std::make_unique<Pipeline>(std::move(engines));
}

// One frame: the header's key=value pairs (quotes removed) and the rows' tokens.
struct Frame {
  long count = -1;
  std::map<std::string, std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Frame read_frame(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  Frame f;
  std::string line;
  std::getline(in, line);
  f.count = std::stol(line);
  std::getline(in, line);
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t eq = line.find('=', i);
    if (eq == std::string::npos) break;
    const std::string key = line.substr(i, eq - i);
    std::size_t end;
    std::string value;
    if (line[eq + 1] == '"') {
      end = line.find('"', eq + 2);
      value = line.substr(eq + 2, end - eq - 2);
      ++end;
    } else {
      end = line.find(' ', eq);
      if (end == std::string::npos) end = line.size();
      value = line.substr(eq + 1, end - eq - 1);
    }
    f.header[key] = value;
    i = end;
  }
  while (std::getline(in, line)) {
    std::istringstream is(line);
    std::vector<std::string> tok;
    for (std::string t; is >> t;) tok.push_back(t);
    if (!tok.empty()) f.rows.push_back(tok);
  }
  return f;
}

// Store index of every particle id.
std::map<std::int64_t, std::size_t> index_of_id(const ParticleStore& ps) {
  std::map<std::int64_t, std::size_t> m;
  for (std::size_t i = 0; i < ps.size(); ++i) m[ps.id()[i]] = i;
  return m;
}

}  // namespace

TEST_CASE("XYZWriter frames read back with read_extended_xyz: box, pbc, positions, masses, ids") {
  const auto dir = test::temp_dir("xyz_roundtrip");
  Scene s;
  build_crystal(s, dir);
  auto p = make_pipeline(
      {{"every", std::int64_t(1)},
       {"fields", std::vector<std::string>{"velocity", "force", "stress", "von_mises"}}});
  p->setup(s);
  p->run(s, 2);
  for (const char* f : {"particles_000000.xyz", "particles_000001.xyz", "particles_000002.xyz"})
    CHECK(std::filesystem::exists(dir / f));
  const auto file = dir / "particles_000002.xyz";
  const auto& ps = s.particles;
  const auto at = index_of_id(ps);

  // The project's reader: the box, the flags, the positions (in id order) and the masses (Al).
  Scene t;
  REQUIRE(read_extended_xyz(t, file.string(), Kind::MD, {}) == ps.size());
  for (int a = 0; a < 3; ++a) {
    CHECK(t.box.lo[a] == s.box.lo[a]);
    CHECK(std::abs(t.box.hi[a] - s.box.hi[a]) < 1e-12);
    CHECK(t.box.periodic[a] == s.box.periodic[a]);
  }
  for (std::size_t k = 0; k < t.particles.size(); ++k) {
    const std::size_t i = at.at(std::int64_t(k));  // rows in id order: row k is id k
    CHECK((t.particles.x()[k] - ps.x()[i]).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(t.particles.m()[k] == ps.m()[i]);
    CHECK((t.particles.v()[k] - ps.v()[i]).cwiseAbs().maxCoeff() < 1e-12);  // velo column
  }

  // The header and the fixed columns.
  const Frame f = read_frame(file);
  CHECK(f.count == long(ps.size()));
  REQUIRE(f.rows.size() == ps.size());
  CHECK(f.header.at("Properties") ==
        "species:S:1:pos:R:3:id:I:1:kind:I:1:group:I:1:velo:R:3:force:R:3:stress:R:6:"
        "von_mises:R:1");
  CHECK(f.header.at("pbc") == "T F T");
  CHECK(std::stod(f.header.at("Time")) == test::rel(2 * 0.002, 1e-12));
  CHECK(std::stol(f.header.at("Step")) == 2);
  CHECK(f.header.at("Groups") == "slab top");
  CHECK(f.header.at("Kinds") == "MD SPH");
  CHECK(f.header.at("Units") == "pos:A velo:A/ps force:eV/A stress:GPa von_mises:GPa Time:ps");
  for (std::size_t k = 0; k < f.rows.size(); ++k) {
    const auto& row = f.rows[k];
    REQUIRE(row.size() == 20);
    CHECK(row[0] == "Al");
    CHECK(std::stol(row[4]) == long(k));
    const std::size_t i = at.at(std::int64_t(k));
    CHECK(std::stol(row[5]) == ps.kind()[i]);
    CHECK(std::stoul(row[6]) == 1u);  // bit 0: slab
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("XYZWriter field columns equal the store: force, stress in GPa, von_mises") {
  const auto dir = test::temp_dir("xyz_fields");
  Scene s;
  build_crystal(s, dir);
  auto p = make_pipeline(
      {{"every", std::int64_t(2)},
       {"fields", std::vector<std::string>{"force", "stress", "von_mises", "potential_energy"}}});
  p->setup(s);
  p->run(s, 2);
  const auto& ps = s.particles;
  const auto at = index_of_id(ps);
  const Frame f = read_frame(dir / "particles_000002.xyz");
  CHECK(f.header.at("Properties") ==
        "species:S:1:pos:R:3:id:I:1:kind:I:1:group:I:1:force:R:3:potential_energy:R:1:"
        "stress:R:6:von_mises:R:1");
  const auto& stress = ps.get<Sym6>("stress");
  const auto& pe = ps.get<double>("potential_energy");
  double fmax = 0, smax = 0;
  REQUIRE(f.rows.size() == ps.size());
  for (const auto& row : f.rows) {
    REQUIRE(row.size() == 18);
    const std::size_t i = at.at(std::stol(row[4]));
    for (int c = 0; c < 3; ++c) CHECK(std::abs(std::stod(row[7 + c]) - ps.f()[i][c]) < 1e-12);
    CHECK(std::abs(std::stod(row[10]) - pe[i]) < 1e-12);
    for (int c = 0; c < 6; ++c)
      CHECK(std::abs(std::stod(row[11 + c]) - stress[i][c] * units::kEvPerA3ToGPa) < 1e-12);
    CHECK(std::abs(std::stod(row[17]) - von_mises(stress[i]) * units::kEvPerA3ToGPa) < 1e-12);
    fmax = std::max(fmax, ps.f()[i].norm());
    smax = std::max(smax, std::abs(stress[i][1]));
  }
  // The surfaces in y make the forces and stresses nonzero: the comparison means something.
  CHECK(fmax > 1e-3);
  CHECK(smax > 1e-4);

  // A particle's kind code in its row (an SPH particle written as 1).
  s.particles.kind()[at.at(5)] = int(Kind::SPH);
  const XYZWriter* w = nullptr;
  for (const auto& e : p->engines())
    if (e->name() == "XYZWriter") w = static_cast<const XYZWriter*>(e.get());
  REQUIRE(w != nullptr);
  std::istringstream text(w->frame(s));
  std::string line;
  for (int l = 0; l < 2 + 5 + 1; ++l) std::getline(text, line);  // count, header, ids 0..5
  std::istringstream is(line);
  std::vector<std::string> tok;
  for (std::string t; is >> t;) tok.push_back(t);
  CHECK(tok.at(4) == "5");
  CHECK(tok.at(5) == "1");
  std::filesystem::remove_all(dir);
}

TEST_CASE("XYZWriter average = 2 writes the mean stress of the two steps up to the file") {
  const auto dir = test::temp_dir("xyz_average");
  Scene s;
  build_crystal(s, dir);
  auto p = make_pipeline({{"every", std::int64_t(2)},
                          {"average", std::int64_t(2)},
                          {"fields", std::vector<std::string>{"stress"}}});
  p->setup(s);
  std::map<std::int64_t, Sym6> sum;  // by id: stress of steps 1 and 2
  p->run(s, 2, [&](Scene& sc) {
    const auto& st = sc.particles.get<Sym6>("stress");
    for (std::size_t i = 0; i < sc.particles.size(); ++i) {
      auto [it, fresh] = sum.try_emplace(sc.particles.id()[i], Sym6::Zero());
      it->second += st[i];
    }
    return true;
  });
  const auto& now = s.particles.get<Sym6>("stress");
  const auto at = index_of_id(s.particles);
  const Frame f = read_frame(dir / "particles_000002.xyz");
  double differs = 0;  // the mean is not the instantaneous stress
  for (const auto& row : f.rows) {
    const std::int64_t id = std::stol(row[4]);
    const Sym6 mean = sum.at(id) / 2.0 * units::kEvPerA3ToGPa;
    for (int c = 0; c < 6; ++c) CHECK(std::abs(std::stod(row[7 + c]) - mean[c]) < 1e-12);
    differs = std::max(differs, std::abs(now[at.at(id)][1] * units::kEvPerA3ToGPa - mean[1]));
  }
  CHECK(differs > 1e-6);
  std::filesystem::remove_all(dir);
}

TEST_CASE("XYZWriter on restart removes its files after the checkpoint step, nothing else") {
  const auto dir = test::temp_dir("xyz_restart");
  Scene s;
  build_crystal(s, dir);
  auto p = make_pipeline({{"every", std::int64_t(1)}});
  p->setup(s);
  p->run(s, 3);  // files 0..3
  for (const char* other : {"input.xyz", "run_12345.xyz", "frames_000007.xyz",
                            "particles_1000000.xyz", "particles_00001a.xyz"})
    std::ofstream(dir / other) << "1\n\nAl 0 0 0\n";

  // earlier_outputs(): the numbered frames of any prefix, not a user's input .xyz.
  std::vector<std::string> found;
  for (const auto& e : earlier_outputs(dir)) found.push_back(e.filename().string());
  const std::vector<std::string> expected = {"frames_000007.xyz",    "particles_000000.xyz",
                                             "particles_000001.xyz", "particles_000002.xyz",
                                             "particles_000003.xyz", "particles_1000000.xyz"};
  CHECK(found == expected);

  // The checkpoint was at step 1: the state saved then, loaded by the restarted run's writer.
  std::string state;
  Engine* writer = nullptr;
  for (const auto& e : p->engines())
    if (e->name() == "XYZWriter") writer = e.get();
  REQUIRE(writer != nullptr);
  StateIO saver = StateIO::saver(state);
  writer->persist(s, saver);
  s.step = 1;
  StateIO loader = StateIO::loader(state);
  writer->persist(s, loader);
  CHECK(loader.at_end());
  for (const char* kept : {"particles_000000.xyz", "particles_000001.xyz", "input.xyz",
                           "run_12345.xyz", "frames_000007.xyz", "particles_00001a.xyz"})
    CHECK_MESSAGE(std::filesystem::exists(dir / kept), kept);
  for (const char* gone : {"particles_000002.xyz", "particles_000003.xyz", "particles_1000000.xyz"})
    CHECK_MESSAGE(!std::filesystem::exists(dir / gone), gone);
  std::filesystem::remove_all(dir);
}

TEST_CASE("XYZWriter species by mass; bad parameters are ConfigErrors") {
  auto w = test::make("XYZWriter", {{"species", std::vector<std::string>{"Cu=63.5"}}});
  const auto& x = static_cast<const XYZWriter&>(*w);
  CHECK(x.species_of(63.5) == "Cu");
  CHECK(x.species_of(63.546) == "Cu");  // the table's Cu, too
  CHECK(x.species_of(26.9815) == "Al");
  CHECK(x.species_of(10.0) == "X");
  CHECK(x.file_name(1234567) == "particles_1234567.xyz");
  for (const char* bad : {"Cu", "Cu=", "Cu=-1", "=2", "C u=2", "Cu=2x"})
    CHECK_THROWS_AS(test::make("XYZWriter", {{"species", std::vector<std::string>{bad}}}),
                    ConfigError);
  CHECK_THROWS_AS(test::make("XYZWriter", {{"fields", std::vector<std::string>{"speed"}}}),
                  ConfigError);
  CHECK_THROWS_AS(
      test::make("XYZWriter", {{"every", std::int64_t(10)}, {"average", std::int64_t(20)}}),
      ConfigError);
  CHECK_THROWS_AS(test::make("XYZWriter", {{"prefix", std::string("a/b")}}), ConfigError);
}
