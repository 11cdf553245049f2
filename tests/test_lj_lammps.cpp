// LJForce against LAMMPS reference data (tests/data/lammps, made by its generate.sh with the
// Debian lammps package): forces, per-atom energies and per-atom virials to 1e-9.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "engine/build/builders.hpp"
#include "test_util.hpp"

using namespace mdsph;

namespace {

struct Reference {
  bool shift = true;
  double total_pe = 0;
  std::vector<std::array<double, 10>> rows;  // fx fy fz pe vxx vyy vzz vxy vyz vxz
};

Reference read_reference(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "missing " << path);
  Reference ref;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      if (line.find("pair_modify shift no") != std::string::npos) ref.shift = false;
      continue;
    }
    std::istringstream is(line);
    if (line.rfind("total_pe", 0) == 0) {
      std::string key;
      is >> key >> ref.total_pe;
      continue;
    }
    std::size_t index;
    std::array<double, 10> r{};
    is >> index;
    for (auto& v : r) is >> v;
    REQUIRE(is);
    REQUIRE(index == ref.rows.size());
    ref.rows.push_back(r);
  }
  return ref;
}

void compare_with_lammps(const std::string& name) {
  const std::string base = test::source_path("tests/data/lammps/" + name);
  const Reference ref = read_reference(base + ".ref");
  Scene s;
  read_extended_xyz(s, base + ".xyz", Kind::MD, {});
  REQUIRE(s.particles.size() == ref.rows.size());
  const double omega = 16.7304;  // any volume: compare the virial sigma_i * Omega
  Pipeline p(test::lj_engines(ref.shift, omega));
  test::compute_forces(p, s);
  const auto& f = s.particles.f();
  const auto& pe = s.particles.get<double>("potential_energy");
  const auto& st = s.particles.get<Sym6>("stress");
  double total = 0, worst_f = 0, worst_e = 0, worst_w = 0;
  // Row k of the reference is the k-th atom of the file, our id k (CellBinner sorts the atoms).
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    const auto& r = ref.rows[std::size_t(s.particles.id()[i])];
    for (int a = 0; a < 3; ++a) worst_f = std::max(worst_f, std::abs(f[i][a] - r[a]));
    worst_e = std::max(worst_e, std::abs(pe[i] - r[3]));
    // LAMMPS stress/atom (virial only) is -W_i = sigma_i * Omega in our tension-positive form.
    for (int c = 0; c < 6; ++c) worst_w = std::max(worst_w, std::abs(st[i][c] * omega - r[4 + c]));
    total += pe[i];
  }
  INFO("case " << name);
  CHECK(worst_f < 1e-9);
  CHECK(worst_e < 1e-9);
  CHECK(worst_w < 1e-9);
  CHECK(std::abs(total - ref.total_pe) < 1e-9 * double(ref.rows.size()));
}

}  // namespace

TEST_CASE("LJForce matches LAMMPS: periodic crystal, with and without energy shift") {
  compare_with_lammps("fcc_periodic_shift");
  compare_with_lammps("fcc_periodic_noshift");
}

TEST_CASE("LJForce matches LAMMPS: box shorter than two cutoffs, and shorter than one") {
  compare_with_lammps("fcc_small_box");
  compare_with_lammps("fcc_tiny_box");
  compare_with_lammps("fcc_tiny_box_strained");
}

TEST_CASE("LJForce matches LAMMPS: open cluster and slab periodic in x and z") {
  compare_with_lammps("cluster_open");
  compare_with_lammps("slab_mixed");
}
