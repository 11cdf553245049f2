// The spatial sort (engine/neighbor/spatial_sort.hpp, CellBinner sort_every): Morton keys and
// order, ParticleStore::permute (every field follows its particle, storage stays put), and runs
// with the sort on against runs with it off, particles matched by id: the LJ neighbour pairs and
// forces of a crystal with thermal noise, an MD run with rebuilds, VTKWriter's stress average
// over a window with sorts in it, and a TLSPH block.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "engine/neighbor/spatial_sort.hpp"
#include "scene_util.hpp"

using namespace mdsph;
using test::load_text;
using test::Loaded;

namespace {

// Index of each id in a store.
std::vector<std::size_t> index_of_id(const ParticleStore& ps) {
  std::vector<std::size_t> at(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) at[std::size_t(ps.id()[i])] = i;
  return at;
}

bool reordered(const ParticleStore& ps) {
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.id()[i] != std::int64_t(i)) return true;
  return false;
}

// The listed pairs as unordered id pairs with the separation x_i - x_j - shift (Å), sorted.
std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, Vec3>> pairs_by_id(const Scene& s) {
  const auto& nl = s.neighbors;
  const auto& id = s.particles.id();
  const auto& x = s.particles.x();
  std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, Vec3>> out;
  for (std::size_t i = 0; i < nl.rows(); ++i)
    for (std::size_t k = nl.row[i]; k < nl.row[i + 1]; ++k) {
      const std::size_t j = std::size_t(nl.partner[k]);
      Vec3 d = x[i] - x[j] - nl.shift[std::size_t(nl.image[k])];
      std::pair<std::int64_t, std::int64_t> key{id[i], id[j]};
      if (key.first > key.second) std::swap(key.first, key.second), d = -d;
      out.push_back({key, d});
    }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

// LJ aluminium crystal, 6^3 fcc cells (864 atoms, box 24.4 Å > 2 list radii), 600 K.
std::string lj_scene(int sort_every, double skin) {
  return "local al = lj_aluminium\n"
         "local L = 6 * al.a0\n"
         "box { lo = {0, 0, 0}, hi = {L, L, L} }\n"
         "fcc { a = al.a0, cells = 6, mass = al.mass, kind = 'md' }\n"
         "velocities { temperature = 600, seed = 7 }\n"
         "simulation { dt = 0.002, steps = 1 }\n"
         "engines { ForceReset {}, CellBinner { skin = " +
         std::to_string(skin) + ", sort_every = " + std::to_string(sort_every) +
         " },\n"
         "  LJForce { epsilon = al.epsilon, sigma = al.sigma, cutoff = al.cutoff, shift = true },\n"
         "  Integrator {} }\n";
}

// Load (load_text sets the pipeline up: the first sort), displace every atom by a random vector
// of up to 0.15 Å per axis (drawn per id), allocate the per-atom outputs, set up again (sorting
// the displaced atoms), demand the outputs and compute the step-0 forces.
Loaded lj_crystal(const std::string& name, int sort_every, double skin) {
  Loaded s = load_text(name, lj_scene(sort_every, skin), false);
  Scene& sc = *s.scene.scene;
  auto& ps = sc.particles;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  std::vector<Vec3> disp(ps.size());
  for (auto& d : disp) d = Vec3(u(rng), u(rng), u(rng));
  for (std::size_t i = 0; i < ps.size(); ++i) ps.x()[i] += disp[std::size_t(ps.id()[i])];
  ps.allocate("potential_energy");
  ps.allocate("stress");
  s.pipeline->setup(sc);
  sc.demand["potential_energy"] = sc.demand["stress"] = true;
  s.pipeline->initialize(sc);
  return s;
}

}  // namespace

TEST_CASE("Morton keys interleave the bits; the order is stable and idempotent") {
  CHECK(morton_key(0, 0, 0) == 0);
  CHECK(morton_key(0, 0, 1) == 1);
  CHECK(morton_key(0, 1, 0) == 2);
  CHECK(morton_key(1, 0, 0) == 4);
  CHECK(morton_key(1, 1, 1) == 7);
  CHECK(morton_key(2, 0, 0) == 32);
  CHECK(morton_key((1u << 21) - 1, (1u << 21) - 1, (1u << 21) - 1) == (std::uint64_t(1) << 63) - 1);

  Box box;
  box.lo = Vec3(-5, 0, 0), box.hi = Vec3(5, 20, 10);
  box.periodic = {true, false, true};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(2000);
  for (auto& p : x) p = Vec3(-15 + 30 * u(rng), 40 * u(rng), 10 * u(rng));  // some out of the box
  x[7] = x[3];                                                              // a tie
  const auto order = morton_order(box, x);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> iota(x.size());
  std::iota(iota.begin(), iota.end(), std::size_t(0));
  CHECK(sorted == iota);  // a permutation
  CHECK(std::find(order.begin(), order.end(), 3) < std::find(order.begin(), order.end(), 7));
  std::vector<Vec3> y(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) y[k] = x[order[k]];
  CHECK(morton_order(box, y) == iota);  // sorting a sorted set changes nothing
  // Locality: consecutive particles are on average much closer than random pairs.
  double step = 0;
  for (std::size_t k = 1; k < y.size(); ++k) step += (box.wrap(y[k]) - box.wrap(y[k - 1])).norm();
  CHECK(step / double(y.size() - 1) < 3.0);  // random pairs: ~ 17 Å apart
}

TEST_CASE("ParticleStore::permute moves every field with its particle and keeps the storage") {
  ParticleStore ps;
  for (int k = 0; k < 50; ++k)
    ps.add(k % 3 ? Kind::MD : Kind::SPH, Vec3(k, 2 * k, -k), 1.0 + k, std::uint32_t(k % 5));
  for (const char* f : {"potential_energy", "stress", "yielded", "deformation_gradient", "spin"})
    ps.allocate(f);
  // Every field a function of the id.
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double q = double(ps.id()[i]);
    ps.v()[i] = Vec3(q, q + 0.5, q + 0.25);
    ps.f()[i] = Vec3(-q, 0, q);
    ps.get<double>("potential_energy")[i] = 3 * q;
    ps.get<Sym6>("stress")[i] = Sym6::Constant(q);
    ps.get<int>("yielded")[i] = int(ps.id()[i]) % 2;
    ps.get<Mat3>("deformation_gradient")[i] = Mat3::Constant(q) + Mat3::Identity();
    ps.get<Vec3>("spin")[i] = Vec3::Constant(-q);
  }
  std::map<std::string, const void*> storage;
  for (const auto& name : ps.allocated())
    ps.visit(name, [&](const auto& vec) { storage[name] = vec.data(); });
  std::vector<std::size_t> order(ps.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  ps.permute(order);
  CHECK(ps.permutations() == 1);
  for (const auto& name : ps.allocated())
    ps.visit(name, [&](const auto& vec) { CHECK_MESSAGE(storage[name] == vec.data(), name); });
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::int64_t id = ps.id()[i];
    const double q = double(id);
    CHECK(std::size_t(id) == order[i]);
    CHECK(std::size_t(ps.new_index_of_old()[std::size_t(id)]) == i);
    CHECK(ps.kind()[i] == (id % 3 ? 0 : 1));
    CHECK(ps.group()[i] == std::uint32_t(id % 5));
    CHECK(ps.x()[i] == Vec3(q, 2 * q, -q));
    CHECK(ps.m()[i] == 1.0 + q);
    CHECK(ps.v()[i] == Vec3(q, q + 0.5, q + 0.25));
    CHECK(ps.f()[i] == Vec3(-q, 0, q));
    CHECK(ps.get<double>("potential_energy")[i] == 3 * q);
    CHECK(ps.get<Sym6>("stress")[i] == Sym6::Constant(q));
    CHECK(ps.get<int>("yielded")[i] == int(id) % 2);
    CHECK(ps.get<Mat3>("deformation_gradient")[i] == Mat3::Constant(q) + Mat3::Identity());
    CHECK(ps.get<Vec3>("spin")[i] == Vec3::Constant(-q));
  }
  // A new particle continues the ids.
  CHECK(ps.id()[ps.add(Kind::MD, Vec3::Zero(), 1.0)] == 50);
  CHECK_THROWS_AS(ps.permute(std::vector<std::size_t>(ps.size(), 0)), std::logic_error);
  CHECK_THROWS_AS(ps.permute({0, 1}), std::logic_error);
}

TEST_CASE("CellBinner sort: the same LJ pairs and the same forces per id as without it") {
  Loaded off = lj_crystal("sort_lj_off", 0, 1.0);
  Loaded on = lj_crystal("sort_lj_on", 1, 1.0);
  const Scene &a = *off.scene.scene, &b = *on.scene.scene;
  REQUIRE(a.particles.size() == 864);
  CHECK_FALSE(reordered(a.particles));
  CHECK(reordered(b.particles));           // the sort did something
  CHECK(b.particles.permutations() == 2);  // at both setups; the step-0 build found it sorted

  // Every field follows its particle: mass, kind, velocity (set before the sort) per id.
  const auto at = index_of_id(b.particles);
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const std::size_t k = at[std::size_t(a.particles.id()[i])];
    CHECK(b.particles.m()[k] == a.particles.m()[i]);
    CHECK(b.particles.kind()[k] == a.particles.kind()[i]);
    CHECK(b.particles.v()[k] == a.particles.v()[i]);
    CHECK(b.particles.x()[k] == a.particles.x()[i]);
  }

  // The same pairs, by id, with the same separations.
  const auto pa = pairs_by_id(a), pb = pairs_by_id(b);
  REQUIRE(pa.size() == pb.size());
  std::size_t same_key = 0;
  double worst_dx = 0;
  for (std::size_t p = 0; p < pa.size(); ++p) {
    same_key += pa[p].first == pb[p].first;
    worst_dx = std::max(worst_dx, (pa[p].second - pb[p].second).norm());
  }
  CHECK(same_key == pa.size());
  CHECK(worst_dx < 1e-12);

  // The same forces, energies and stresses per id, to 1e-12 of each atom's own magnitude.
  const auto& ea = a.particles.get<double>("potential_energy");
  const auto& eb = b.particles.get<double>("potential_energy");
  const auto& sa = a.particles.get<Sym6>("stress");
  const auto& sb = b.particles.get<Sym6>("stress");
  double worst_f = 0, worst_e = 0, worst_s = 0, smallest_f = 1e300;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const std::size_t k = at[std::size_t(a.particles.id()[i])];
    const Vec3 fa = a.particles.f()[i];
    smallest_f = std::min(smallest_f, fa.norm());
    worst_f = std::max(worst_f, (b.particles.f()[k] - fa).norm() / fa.norm());
    worst_e = std::max(worst_e, std::abs(eb[k] - ea[i]) / std::abs(ea[i]));
    worst_s = std::max(worst_s, (sb[k] - sa[i]).norm() / sa[i].norm());
  }
  CHECK(smallest_f > 1e-3);  // thermal noise: no atom sits at a force-free lattice site
  CHECK(worst_f < 1e-12);
  CHECK(worst_e < 1e-12);
  CHECK(worst_s < 1e-12);
}

TEST_CASE("CellBinner sort: an LJ run with rebuilds and re-sorts follows the unsorted one") {
  // Skin 0.3 Å at 600 K: the list is rebuilt (and re-sorted) every few steps.
  Loaded off = lj_crystal("sort_md_off", 0, 0.3);
  Loaded on = lj_crystal("sort_md_on", 1, 0.3);
  Scene &a = *off.scene.scene, &b = *on.scene.scene;
  off.pipeline->run(a, 60);
  on.pipeline->run(b, 60);
  CHECK(b.neighbors.builds() >= 4);
  CHECK(b.particles.permutations() >= 2);  // sorted again at a rebuild
  const auto at = index_of_id(b.particles);
  double worst_x = 0, worst_v = 0, vscale = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const std::size_t k = at[std::size_t(a.particles.id()[i])];
    Vec3 d = b.particles.x()[k] - a.particles.x()[i];
    for (int ax = 0; ax < 3; ++ax)  // both are wrapped into the box
      d[ax] -= a.box.length()[ax] * std::nearbyint(d[ax] / a.box.length()[ax]);
    worst_x = std::max(worst_x, d.norm());
    worst_v = std::max(worst_v, (b.particles.v()[k] - a.particles.v()[i]).norm());
    vscale = std::max(vscale, a.particles.v()[i].norm());
  }
  // 60 steps of a chaotic system amplify rounding differences, but by far less than 1e4.
  CHECK(worst_x < 1e-10);
  CHECK(worst_v < 1e-10 * vscale);
}

// 10^3 particles compressed along y (yields), 150 steps, with and without CellBinner's sort;
// TLSPH's reference pairs are built after the setup sort (so in Morton order), and remapped at
// every later sort. mts: TLSPH{mts = true} (its stride schedule is rebuilt at every sort; the
// setup sort comes before TLSPH's own setup, which once crashed there).
static void check_tlsph_sort(bool mts) {
  auto scene = [mts](int sort_every) {
    return "local al = lj_aluminium\n"
           "local L = 10 * al.spacing\n"
           "box { lo = {-L, -L, -L}, hi = {2 * L, 2 * L, 2 * L}, periodic = {false, false, false} "
           "}\n"
           "block { lo = {0, 0, 0}, hi = {L, L, L}, spacing = al.spacing, density = al.rho0 }\n"
           "set_velocity { fn = function(x, y, z) return 0.3 * (x - L / 2), -1.0 * (y - L / 2), "
           "0 end }\n"
           "sph { spacing = al.spacing, h_factor = 1.3, rho0 = al.rho0 }\n"
           "simulation { dt = 0.001, steps = 1 }\n"
           "engines { ForceReset {}, CellBinner { skin = 0.2, sort_every = " +
           std::to_string(sort_every) +
           " }, TLSPH(with(materials.saitoh2010, { mts = " + (mts ? "true" : "false") +
           " })), Integrator {} }\n";
  };
  const std::string tag = mts ? "sort_tl_mts" : "sort_tl";
  Loaded off = load_text(tag + "_off", scene(0));
  Loaded on = load_text(tag + "_on", scene(1));
  Scene &a = *off.scene.scene, &b = *on.scene.scene;
  off.pipeline->run(a, 150);
  on.pipeline->run(b, 150);
  CHECK(reordered(b.particles));
  CHECK(b.neighbors.builds() >= 3);
  const auto at = index_of_id(b.particles);
  const auto& sa = a.particles.get<Sym6>("stress");
  const auto& sb = b.particles.get<Sym6>("stress");
  const auto& pa = a.particles.get<double>("plastic_strain");
  const auto& pb = b.particles.get<double>("plastic_strain");
  double worst_x = 0, worst_v = 0, worst_s = 0, worst_p = 0, vmax = 0, smax = 0, pmax = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const std::size_t k = at[std::size_t(a.particles.id()[i])];
    worst_x = std::max(worst_x, (b.particles.x()[k] - a.particles.x()[i]).norm());
    worst_v = std::max(worst_v, (b.particles.v()[k] - a.particles.v()[i]).norm());
    worst_s = std::max(worst_s, (sb[k] - sa[i]).norm());
    worst_p = std::max(worst_p, std::abs(pb[k] - pa[i]));
    vmax = std::max(vmax, a.particles.v()[i].norm());
    smax = std::max(smax, sa[i].norm());
    pmax = std::max(pmax, pa[i]);
  }
  MESSAGE("TLSPH" << std::string(mts ? " mts" : "") << " sort on/off, 150 steps: |dx| " << worst_x
                  << " Å, |dv|/vmax " << worst_v / vmax << ", |dsigma|/max " << worst_s / smax
                  << ", |deps_p|/max " << worst_p / pmax);
  CHECK(pmax > 0);  // it yielded
  // Rounding differences only (the reference sums run in another order).
  CHECK(worst_x < 1e-11);
  CHECK(worst_v < 1e-10 * vmax);
  CHECK(worst_s < 1e-10 * smax);
  CHECK(worst_p < 1e-10 * pmax);
}

TEST_CASE("CellBinner sort: a TLSPH block with the sort equals the one without") {
  check_tlsph_sort(false);
}

TEST_CASE("CellBinner sort: a TLSPH block with multiple time stepping, sorted and not") {
  check_tlsph_sort(true);
}

TEST_CASE("CellBinner sort: VTKWriter's stress average follows the particles through sorts") {
  // 30-step stress averages with the list rebuilt (and the atoms re-sorted) inside the windows.
  auto run = [](int sort_every) {
    const auto dir = test::temp_dir("sort_vtk_" + std::to_string(sort_every));
    const auto scene = dir / "scene.lua";
    // The LJ scene with a writer after the integrator.
    std::string text = lj_scene(sort_every, 0.3);
    const std::string last = "  Integrator {} }";
    text.replace(text.find(last), last.size(),
                 "  Integrator {}, VTKWriter { every = 30, average = 30, fields = { 'id', "
                 "'stress' } } }");
    std::ofstream(scene) << text;
    std::ostringstream out, err;
    const int rc = run_cli(
        {"run", scene.string(), "--out", (dir / "out").string(), "--steps", "60", "--threads", "1"},
        out, err);
    REQUIRE_MESSAGE(rc == 0, err.str());
    const std::string log = out.str();
    const auto at = log.find(" neighbour-list builds");
    REQUIRE(at != std::string::npos);
    const long builds = std::stol(log.substr(log.rfind(' ', at - 1) + 1));
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName((dir / "out" / "particles_000060.vtu").string().c_str());
    reader->Update();
    vtkUnstructuredGrid* g = reader->GetOutput();
    std::map<long, Sym6> by_id;
    for (vtkIdType k = 0; k < g->GetNumberOfPoints(); ++k) {
      Sym6 v;
      g->GetPointData()->GetArray("stress")->GetTuple(k, v.data());
      by_id[long(g->GetPointData()->GetArray("id")->GetTuple1(k))] = v;
    }
    std::filesystem::remove_all(dir);
    return std::make_pair(builds, by_id);
  };
  const auto [builds_off, off] = run(0);
  const auto [builds_on, on] = run(1);
  CHECK(builds_on >= 4);  // sorts inside the second window
  REQUIRE(off.size() == 864);
  REQUIRE(on.size() == 864);
  double worst = 0, scale = 0;
  for (const auto& [id, v] : off) {
    worst = std::max(worst, (on.at(id) - v).norm());
    scale = std::max(scale, v.norm());
  }
  MESSAGE("VTKWriter average, sort on/off: worst |dsigma| / max |sigma| = " << worst / scale);
  CHECK(worst < 1e-9 * scale);
}
