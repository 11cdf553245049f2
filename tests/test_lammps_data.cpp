// LAMMPS data files: read_lammps_data against files LAMMPS wrote (tests/data/lammps, made by its
// generate_data.sh with the Debian lammps package), LJ forces against LAMMPS's run 0 to 1e-9
// eV/Å, the writer's round trips (own reader; LAMMPS read_data + write_data) and the refusals.
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "engine/app/cli.hpp"
#include "engine/build/builders.hpp"
#include "engine/build/lammps_data.hpp"
#include "engine/io/output_files.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

// An independent, minimal parse of a well-formed data file: the numbers as the file prints them.
struct DataFile {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  long atoms = 0, types = 0;
  std::map<int, double> masses;
  std::map<long, std::pair<int, Vec3>> atom;  // id -> (type, x)
  std::map<long, Vec3> velocity;
};

DataFile parse(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "missing " << path);
  DataFile d;
  std::string line, section;
  std::getline(in, line);  // title
  while (std::getline(in, line)) {
    const std::string text = line.substr(0, line.find('#'));
    std::istringstream is(text);
    std::vector<std::string> t;
    for (std::string w; is >> w;) t.push_back(w);
    if (t.empty()) continue;
    if (t[0] == "Masses" || t[0] == "Atoms" || t[0] == "Velocities" || t[0] == "Pair") {
      section = t[0];
      continue;
    }
    auto num = [&](std::size_t k) { return std::strtod(t[k].c_str(), nullptr); };
    if (section.empty()) {
      if (t.size() == 2 && t[1] == "atoms") d.atoms = std::stol(t[0]);
      if (t.size() == 3 && t[1] == "atom") d.types = std::stol(t[0]);
      if (t.size() == 4) {
        const int a = t[2][0] - 'x';
        d.lo[a] = num(0);
        d.hi[a] = num(1);
      }
    } else if (section == "Masses") {
      d.masses[std::stoi(t[0])] = num(1);
    } else if (section == "Atoms") {
      d.atom[std::stol(t[0])] = {std::stoi(t[1]), Vec3(num(2), num(3), num(4))};
    } else if (section == "Velocities") {
      d.velocity[std::stol(t[0])] = Vec3(num(1), num(2), num(3));
    }
  }
  return d;
}

std::string data_path(const std::string& name) {
  return test::source_path("tests/data/lammps/" + name);
}

LammpsDataOptions with_boundary(const std::string& b) {
  LammpsDataOptions o;
  o.boundary = parse_lammps_boundary(b, "test");
  return o;
}

// Index of each LAMMPS id in the store.
std::map<long, std::size_t> by_lammps_id(const Scene& s) {
  std::map<long, std::size_t> out;
  const auto& lid = s.particles.get<int>("lammps_id");
  for (std::size_t i = 0; i < s.particles.size(); ++i) out[lid[i]] = i;
  return out;
}

// The scene holds exactly the file's atoms, numbers equal to the last bit.
void check_equals_file(const Scene& s, const DataFile& d, bool velocities) {
  REQUIRE(long(s.particles.size()) == d.atoms);
  REQUIRE(d.atom.size() == std::size_t(d.atoms));
  CHECK(s.box.lo == d.lo);
  CHECK(s.box.hi == d.hi);
  const auto index = by_lammps_id(s);
  REQUIRE(index.size() == d.atom.size());
  const auto& type = s.particles.get<int>("atom_type");
  long rank = 0;
  // (No structured bindings in these loops: clang 14 does not let doctest's INFO/CHECK
  // lambdas capture them.)
  for (const auto& entry : d.atom) {  // ascending LAMMPS id
    const auto id = entry.first;
    const auto& ta = entry.second;
    REQUIRE(index.count(id) == 1);
    const std::size_t i = index.at(id);
    CHECK(s.particles.id()[i] == rank++);  // mdsph id = rank of the LAMMPS id
    CHECK(type[i] == ta.first);
    CHECK(s.particles.m()[i] == d.masses.at(ta.first));
    CHECK(s.particles.x()[i] == ta.second);
    if (velocities) CHECK(s.particles.v()[i] == d.velocity.at(id));
  }
}

// The reference forces of NAME.forces by LAMMPS id.
std::map<long, Vec3> read_forces(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "missing " << path);
  std::map<long, Vec3> f;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    long id;
    Vec3 v;
    is >> id >> v[0] >> v[1] >> v[2];
    REQUIRE(is);
    f[id] = v;
  }
  return f;
}

// The message of reading `text` (which must be refused) as file "bad.data".
std::string error_of(const std::string& text, const std::string& boundary = "ppp",
                     std::vector<double> masses = {}) {
  Scene s;
  std::istringstream in(text);
  LammpsDataOptions o = with_boundary(boundary);
  o.masses = std::move(masses);
  try {
    read_lammps_data(s, in, "bad.data", o);
  } catch (const ConfigError& e) {
    return e.message();
  }
  return "no ConfigError";
}

const std::string kHeader =
    "title\n\n2 atoms\n1 atom types\n\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n\n";
const std::string kMasses = "Masses\n\n1 26.9815\n\n";
const std::string kAtoms = "Atoms # atomic\n\n1 1 1 1 1\n2 1 3 3 3\n";

}  // namespace

TEST_CASE("read_lammps_data: files written by LAMMPS (write_data), periodic and p f p") {
  for (const auto& nb : std::vector<std::pair<std::string, std::string>>{
           {"lj_ppp", "ppp"}, {"lj_psp", "pfp"}, {"lj_psp", "psp"}}) {
    const std::string name = nb.first, boundary = nb.second;
    INFO(name << " boundary " << boundary);
    const DataFile d = parse(data_path(name + ".data"));
    Scene s;
    const auto r = read_lammps_data(s, data_path(name + ".data"), with_boundary(boundary));
    CHECK(r.atoms == std::size_t(d.atoms));
    CHECK(r.types == 1);
    CHECK(r.velocities);
    REQUIRE(r.warnings.size() == 1);  // LAMMPS writes a Pair Coeffs section
    CHECK(r.warnings[0].find("lj_" + name.substr(3) + ".data:") != std::string::npos);
    CHECK(r.warnings[0].find("skipped the Pair Coeffs section") != std::string::npos);
    check_equals_file(s, d, true);
    CHECK(s.box.periodic[0]);
    CHECK(s.box.periodic[1] == (boundary == "ppp"));
    CHECK(s.box.periodic[2]);
  }
  // The files have atoms across periodic boundaries: non-zero image flags, ids not in order.
  std::ifstream in(data_path("lj_ppp.data"));
  std::string line;
  int crossed = 0;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    std::vector<std::string> t;
    for (std::string w; is >> w;) t.push_back(w);
    if (t.size() == 8 && (t[5] != "0" || t[6] != "0" || t[7] != "0")) ++crossed;
  }
  CHECK(crossed > 10);
}

TEST_CASE("LJ forces on LAMMPS data files equal LAMMPS's run 0 forces to 1e-9 eV/Å") {
  for (const auto& nb :
       std::vector<std::pair<std::string, std::string>>{{"lj_ppp", "ppp"}, {"lj_psp", "pfp"}}) {
    const std::string name = nb.first, boundary = nb.second;
    const auto ref = read_forces(data_path(name + ".forces"));
    Scene s;
    read_lammps_data(s, data_path(name + ".data"), with_boundary(boundary));
    REQUIRE(ref.size() == s.particles.size());
    Pipeline p(test::lj_engines(true));
    test::compute_forces(p, s);
    const auto& lid = s.particles.get<int>("lammps_id");
    double worst = 0, largest = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const Vec3& r = ref.at(lid[i]);
      worst = std::max(worst, (s.particles.f()[i] - r).cwiseAbs().maxCoeff());
      largest = std::max(largest, r.cwiseAbs().maxCoeff());
    }
    MESSAGE(name << " (" << boundary << "): max |F_mdsph - F_lammps| = " << worst
                 << " eV/Å (largest component " << largest << " eV/Å)");
    CHECK(largest > 0.1);  // a heated crystal: the forces are not all zero
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("LAMMPS data writer -> reader: ids, types, masses, box, positions, velocities exact") {
  SUBCASE("a file read from LAMMPS, written and read again (p f p)") {
    Scene a;
    read_lammps_data(a, data_path("lj_psp.data"), with_boundary("pfp"));
    const std::string text = format_lammps_data(a, 1u, "round trip");
    Scene b;
    std::istringstream in(text);
    const auto r = read_lammps_data(b, in, "mem.data", with_boundary("pfp"));
    CHECK(r.warnings.empty());
    REQUIRE(b.particles.size() == a.particles.size());
    CHECK(b.box.lo == a.box.lo);
    CHECK(b.box.hi == a.box.hi);
    CHECK(b.box.periodic == a.box.periodic);
    for (std::size_t i = 0; i < a.particles.size(); ++i) {  // same order: ids sorted both times
      CHECK(b.particles.id()[i] == a.particles.id()[i]);
      CHECK(b.particles.get<int>("lammps_id")[i] == a.particles.get<int>("lammps_id")[i]);
      CHECK(b.particles.x()[i] == a.particles.x()[i]);
      CHECK(b.particles.v()[i] == a.particles.v()[i]);
      CHECK(b.particles.m()[i] == a.particles.m()[i]);
    }
  }
  SUBCASE("a scene built by fcc{}: ids id + 1, one type per mass, SPH left out by default") {
    Scene a;
    a.box.hi = Vec3(8.11992, 8.11992, 8.11992);
    a.box.periodic = {true, false, true};
    FccSpec spec;
    spec.cells = {2, 2, 2};
    build_fcc(a, spec);
    for (std::size_t i = 16; i < 32; ++i) a.particles.m()[i] = 63.546;  // a second species
    a.particles.kind()[31] = int(Kind::SPH);
    assign_velocities(a, 300, 7, 0);
    const std::string text = format_lammps_data(a, 1u, "fcc");
    CHECK(text.find("31 atoms\n2 atom types\n") != std::string::npos);
    Scene b;
    std::istringstream in(text);
    read_lammps_data(b, in, "mem.data", with_boundary("pfp"));
    REQUIRE(b.particles.size() == 31);
    CHECK(b.box.periodic == a.box.periodic);
    CHECK(b.box.lo == a.box.lo);
    CHECK(b.box.hi == a.box.hi);
    for (std::size_t i = 0; i < 31; ++i) {
      CHECK(b.particles.get<int>("lammps_id")[i] == a.particles.id()[i] + 1);
      CHECK(b.particles.get<int>("atom_type")[i] == (i < 16 ? 1 : 2));
      CHECK(b.particles.x()[i] == a.particles.x()[i]);
      CHECK(b.particles.v()[i] == a.particles.v()[i]);
      CHECK(b.particles.m()[i] == a.particles.m()[i]);
    }
    // With sph: all 32, the SPH particle as an atom.
    CHECK(format_lammps_data(a, 3u, "all").find("32 atoms\n") != std::string::npos);
  }
}

TEST_CASE("mdsph's data file read by LAMMPS (read_data + write_data) reads back the same") {
  Scene ours, theirs;
  read_lammps_data(ours, data_path("mdsph_written.data"), with_boundary("ppp"));
  const auto r =
      read_lammps_data(theirs, data_path("mdsph_written_lmp.data"), with_boundary("ppp"));
  CHECK(r.velocities);
  REQUIRE(ours.particles.size() == theirs.particles.size());
  CHECK(ours.box.lo == theirs.box.lo);
  CHECK(ours.box.hi == theirs.box.hi);
  double dx = 0, dv = 0;
  for (std::size_t i = 0; i < ours.particles.size(); ++i) {
    CHECK(ours.particles.get<int>("lammps_id")[i] == theirs.particles.get<int>("lammps_id")[i]);
    CHECK(ours.particles.get<int>("atom_type")[i] == theirs.particles.get<int>("atom_type")[i]);
    CHECK(ours.particles.m()[i] == theirs.particles.m()[i]);
    dx = std::max(dx, (ours.particles.x()[i] - theirs.particles.x()[i]).cwiseAbs().maxCoeff());
    dv = std::max(dv, (ours.particles.v()[i] - theirs.particles.v()[i]).cwiseAbs().maxCoeff());
  }
  MESSAGE("mdsph -> LAMMPS -> mdsph: max position difference " << dx << " Å, velocity " << dv
                                                               << " Å/ps");
  CHECK(dx <= 1e-12);
  CHECK(dv <= 1e-12);
}

TEST_CASE("read_lammps_data: bad files give ConfigError with file:line and what is expected") {
  // A good file reads.
  {
    Scene s;
    std::istringstream in(kHeader + kMasses + kAtoms);
    CHECK(read_lammps_data(s, in, "good.data", with_boundary("ppp")).atoms == 2);
  }
  auto has = [](const std::string& msg, const std::string& part) {
    INFO(msg);
    CHECK(msg.find(part) != std::string::npos);
  };
  const std::string box3 = "0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n";
  // triclinic
  has(error_of("t\n2 atoms\n1 atom types\n" + box3 + "0 0 0 xy xz yz\n\n" + kMasses + kAtoms),
      "bad.data:7: triclinic boxes ('xy xz yz' tilt factors) are not supported");
  // other atom styles: the hint, and the column count without a hint
  has(error_of(kHeader + kMasses + "Atoms # full\n\n1 1 1 0 1 1 1\n2 1 1 0 3 3 3\n"),
      "bad.data:14: the Atoms section is of style 'full'; only atom_style atomic is supported");
  has(error_of(kHeader + kMasses + "Atoms # charge\n\n1 1 0 1 1 1\n2 1 0 3 3 3\n"),
      "style 'charge'");
  has(error_of(kHeader + kMasses + "Atoms\n\n1 1 0 1 1 1\n2 1 0 3 3 3\n"),
      "bad.data:16: an Atoms line (atom_style atomic) has 5 columns 'id type x y z' or 8");
  // missing sections
  has(error_of(kHeader + kMasses), "bad.data:13: the file has no Atoms section");
  has(error_of(kHeader + kAtoms), "bad.data:4: no mass for atom type 1: the file has no Masses");
  has(error_of("t\n1 atom types\n" + box3 + kMasses + kAtoms),
      "bad.data:6: the header has no 'N atoms'");
  has(error_of("t\n2 atoms\n1 atom types\n0 10 xlo xhi\n0 10 zlo zhi\n" + kMasses + kAtoms),
      "the header has no 'ylo yhi' line");
  // counts that disagree with the lines
  has(error_of(kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1\n\nVelocities\n\n1 0 0 0\n"),
      "bad.data:17: the Atoms section (line 14) ends after 1 lines, but the header declares 2 "
      "atoms");
  has(error_of(kHeader + kMasses + kAtoms + "3 1 5 5 5\n"),
      "bad.data:18: the Atoms section has more lines than the 2 atoms the header declares");
  has(error_of(kHeader + kMasses + kAtoms + "\nVelocities\n\n1 0 0 0\n"),
      "bad.data:21: the Velocities section (line 19) ends after 1 lines");
  // duplicated ids, types
  has(error_of(kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1\n1 1 3 3 3\n"),
      "bad.data:17: atom id 1 appears twice (first at line 16)");
  has(error_of(kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1\n2 2 3 3 3\n"),
      "bad.data:17: atom type 2 is outside 1..1 (the header's atom types, line 4)");
  has(error_of(kHeader + "Masses\n\n1 26.9815\n2 12\n\n" + kAtoms), "the Masses section has more");
  // masses given by the scene replace the section, one per type
  {
    Scene s;
    std::istringstream in(kHeader + kAtoms);
    LammpsDataOptions o;
    o.masses = {12.5};
    read_lammps_data(s, in, "m.data", o);
    CHECK(s.particles.m()[0] == 12.5);
  }
  has(error_of(kHeader + kAtoms, "ppp", {1.0, 2.0}),
      "bad.data: masses gives 2 masses, but the file has 1 atom types");
  // bonds and other molecular sections
  has(error_of("t\n2 atoms\n1 atom types\n1 bonds\n" + box3 + kMasses + kAtoms),
      "bad.data:4: '1 bonds': bonds belong to molecular atom styles");
  has(error_of(kHeader + kMasses + kAtoms + "\nBonds\n\n1 1 1 2\n"),
      "bad.data:19: the Bonds section belongs to another atom style");
  has(error_of(kHeader + kMasses + kAtoms + "\nFrobnicate\n\n1 1 1 2\n"),
      "bad.data:19: unknown section 'Frobnicate'");
  // non-numeric fields, NaN
  has(error_of(kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1\n2 1 3 abc 3\n"),
      "bad.data:17: y (Å) is not a number: 'abc'");
  has(error_of(kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1\n2 1 3 nan 3\n"),
      "bad.data:17: y (Å) must be finite, got 'nan'");
  has(error_of(kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1\nx 1 3 3 3\n"),
      "bad.data:17: the atom id must be a whole number, got 'x'");
  has(error_of(kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1 0 0 0\n2 1 3 3 3 0 0.5 0\n"),
      "bad.data:17: an image flag must be a whole number, got '0.5'");
  has(error_of(kHeader + "Masses\n\n1 nan\n\n" + kAtoms),
      "bad.data:12: the mass (amu) must be finite");
  // non-periodic axes: f refuses atoms outside, s grows the box
  const std::string outside = kHeader + kMasses + "Atoms # atomic\n\n1 1 1 1 1\n2 1 3 12 3\n";
  has(error_of(outside, "pfp"), "bad.data:17: atom id 2 has y = 12 Å, outside the box [0, 10]");
  {
    Scene s;
    std::istringstream in(outside);
    read_lammps_data(s, in, "s.data", with_boundary("psp"));
    CHECK(s.box.hi[1] == 12.0);
    CHECK(s.box.lo[1] == 0.0);
    CHECK_FALSE(s.box.periodic[1]);
  }
  // boundary letters
  CHECK_THROWS_WITH_AS(parse_lammps_boundary("xyz", "read_lammps_data: boundary"),
                       doctest::Contains("read_lammps_data: boundary must be three LAMMPS "
                                         "boundary letters"),
                       ConfigError);
  CHECK_THROWS_AS(parse_lammps_boundary("pp", "b"), ConfigError);
  CHECK(parse_lammps_boundary("p f p", "b") == std::array<char, 3>{'p', 'f', 'p'});
  // empty file
  has(error_of(""), "bad.data:1: empty file");
}

TEST_CASE("md_from_lammps_data.lua --steps 0: exit 0, final data file = the input") {
  const auto dir = test::temp_dir("lammps_data_scene");
  std::ostringstream out, err;
  const std::string input = data_path("lj_ppp.data");
  const int rc = run_cli({"run", test::source_path("scenes/md_from_lammps_data.lua"), "--out",
                          dir.string(), "--set", "input=" + input, "--steps", "0"},
                         out, err);
  REQUIRE_MESSAGE(rc == 0, err.str());
  CHECK(err.str().find("skipped the Pair Coeffs section") != std::string::npos);
  REQUIRE(std::filesystem::exists(dir / "atoms_final.data"));
  // A second run into the folder is refused: the data file counts as an earlier output.
  const auto earlier = earlier_outputs(dir);
  CHECK(std::find(earlier.begin(), earlier.end(), dir / "atoms_final.data") != earlier.end());
  Scene s;
  read_lammps_data(s, (dir / "atoms_final.data").string(), with_boundary("ppp"));
  check_equals_file(s, parse(input), true);
  std::filesystem::remove_all(dir);
}

TEST_CASE("LAMMPSDataWriter every N steps: PREFIX_NNNNNN.data files and the final one") {
  const auto dir = test::temp_dir("lammps_data_every");
  const auto scene = dir / "s.lua";
  std::ofstream(scene) << "box { lo = { 0, 0, 0 }, hi = { 8.11992, 8.11992, 8.11992 } }\n"
                          "fcc { a = 4.05996, cells = 2, mass = 26.9815 }\n"
                          "velocities { temperature = 300, seed = 3 }\n"
                          "simulation { dt = 0.001, steps = 4 }\n"
                          "engines { ForceReset {}, CellBinner {}, LJForce {}, Integrator {},\n"
                          "  LAMMPSDataWriter { every = 2, prefix = \"md\" } }\n";
  std::ostringstream out, err;
  const int rc = run_cli({"run", scene.string(), "--out", (dir / "out").string()}, out, err);
  REQUIRE_MESSAGE(rc == 0, err.str());
  for (const char* f : {"md_000000.data", "md_000002.data", "md_000004.data", "md_final.data"})
    CHECK_MESSAGE(std::filesystem::exists(dir / "out" / f), f);
  CHECK_FALSE(std::filesystem::exists(dir / "out" / "md_000001.data"));
  // The last step file and the final file hold the same state.
  std::ifstream a(dir / "out" / "md_000004.data"), b(dir / "out" / "md_final.data");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  const std::string ta = sa.str(), tb = sb.str();
  CHECK(ta.substr(ta.find('\n')) == tb.substr(tb.find('\n')));  // all but the title
  CHECK(ta.find("32 atoms\n1 atom types\n") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("LAMMPSDataWriter restart: files after the checkpoint are removed, the rest identical") {
  const auto dir = test::temp_dir("lammps_data_restart");
  const auto scene = dir / "s.lua";
  std::ofstream(scene) << "box { lo = { 0, 0, 0 }, hi = { 8.11992, 8.11992, 8.11992 } }\n"
                          "fcc { a = 4.05996, cells = 2, mass = 26.9815 }\n"
                          "velocities { temperature = 300, seed = 3 }\n"
                          "simulation { dt = 0.001, steps = 6 }\n"
                          "engines { ForceReset {}, CellBinner { sort_every = 1 }, LJForce {},\n"
                          "  Integrator {}, LAMMPSDataWriter { every = 2, prefix = \"md\" } }\n";
  auto run = [&](std::vector<std::string> args) {
    std::ostringstream out, err;
    args.insert(args.begin(), {"run", scene.string()});
    const int rc = run_cli(args, out, err);
    REQUIRE_MESSAGE(rc == 0, err.str());
  };
  auto text = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const auto full = dir / "full", part = dir / "part";
  run({"--out", full.string(), "--steps", "5"});
  run({"--out", part.string(), "--steps", "4", "--checkpoint-every", "4"});
  // What a run killed after the checkpoint may leave: a later step file and a final file,
  // each listed in the manifest before it was written (a file it does not list is not the
  // run's, and stays: the user's, below).
  std::ofstream(part / "md_000006.data") << "stale\n";
  std::ofstream(part / "md_final.data") << "stale\n";
  std::ofstream(part / "manifest.mdsph", std::ios::app) << "md_000006.data\n";
  std::ofstream(part / "md_000008.data") << "the user's\n";
  run({"--restart", (part / "checkpoint.mdsph").string(), "--steps", "5"});
  CHECK_FALSE(std::filesystem::exists(part / "md_000006.data"));
  CHECK(text(part / "md_000008.data") == "the user's\n");
  for (const char* f : {"md_000000.data", "md_000002.data", "md_000004.data", "md_final.data"})
    CHECK_MESSAGE(text(part / f) == text(full / f), f);
  CHECK(text(part / "md_final.data").find("step 5,") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("read_lammps_data: several atom types keep their masses and types through the writer") {
  const std::string text =
      "two species\n\n3 atoms\n2 atom types\n\n-5 5 xlo xhi\n-5 5 ylo yhi\n0 10 zlo zhi\n\n"
      "Masses\n\n2 63.546 # Cu\n1 26.9815 # Al\n\nAtoms # atomic\n\n7 2 0 0 1\n3 1 2 0 1\n"
      "5 2 0 2 1\n";
  Scene a;
  std::istringstream in(text);
  const auto r = read_lammps_data(a, in, "two.data", with_boundary("ppp"));
  CHECK(r.types == 2);
  CHECK_FALSE(r.velocities);
  REQUIRE(a.particles.size() == 3);
  // mdsph ids by LAMMPS id: 3 -> 0, 5 -> 1, 7 -> 2.
  const std::vector<int> lid = a.particles.get<int>("lammps_id");
  CHECK(lid == std::vector<int>{3, 5, 7});
  CHECK(a.particles.get<int>("atom_type") == std::vector<int>{1, 2, 2});
  CHECK(a.particles.m() == std::vector<double>{26.9815, 63.546, 63.546});
  CHECK(a.particles.v()[0] == Vec3::Zero());
  CHECK(a.box.lo == Vec3(-5, -5, 0));
  Scene b;
  std::istringstream again(format_lammps_data(a, 1u, "again"));
  read_lammps_data(b, again, "again.data", with_boundary("ppp"));
  CHECK(b.particles.get<int>("lammps_id") == lid);
  CHECK(b.particles.get<int>("atom_type") == std::vector<int>{1, 2, 2});
  CHECK(b.particles.m() == a.particles.m());
  CHECK(b.particles.x() == a.particles.x());
}
