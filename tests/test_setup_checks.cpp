// The checks of a built scene before it runs (engine/build/setup_checks.hpp): the particle cap,
// particles outside a non-periodic box, atoms that wrapping puts onto other atoms.
#include <doctest/doctest.h>

#include <string>

#include "engine/build/builders.hpp"
#include "engine/build/setup_checks.hpp"
#include "engine/core/errors.hpp"

using namespace mdsph;

namespace {

// The message of the ConfigError fn() throws, or "" when it throws none.
template <class Fn>
std::string config_error(Fn&& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A 4 x 4 x 4-cell fcc crystal (256 atoms) filling a periodic box exactly.
Scene crystal() {
  Scene s;
  s.box.lo = Vec3::Zero();
  s.box.hi = Vec3::Constant(16.0);
  FccSpec spec;
  spec.a = 4.0;
  spec.cells = {4, 4, 4};
  build_fcc(s, spec);
  return s;
}

}  // namespace

TEST_CASE("the particle cap is checked with the particles already built") {
  Scene s = crystal();
  CHECK(config_error([&] { check_particle_cap(s, 1000, "fcc"); }).empty());
  const std::string msg = config_error([&] { check_particle_cap(s, kMaxParticles, "fcc: cells"); });
  INFO(msg);
  CHECK(has(msg, "fcc: cells adds 5e+07 particles to the 256 already built"));
  CHECK(has(msg, "more than the limit of 5e+07 particles"));
  // Absurd counts do not overflow.
  CHECK(has(config_error([&] { check_particle_cap(s, 4e30, "fcc"); }), "4e+30"));
}

TEST_CASE("a particle outside a non-periodic box is refused, with its id and its builder") {
  Scene s = crystal();
  s.box.periodic = {true, false, true};
  CHECK(config_error([&] { check_initial_positions(s, {}); }).empty());
  s.particles.x()[7][1] = -0.5;
  const std::int64_t id = s.particles.id()[7];
  const std::string msg = config_error([&] {
    check_initial_positions(s, [](std::int64_t) { return std::string("fcc{} at s.lua:3"); });
  });
  INFO(msg);
  CHECK(has(msg, "particle id " + std::to_string(id) + " at ("));
  CHECK(has(msg, "along y, which is not periodic, it must lie in [0, 16] Å"));
  CHECK(has(msg, "created by fcc{} at s.lua:3"));
  // Along a periodic axis the same position is fine (it is wrapped onto an empty site).
  s.box.periodic = {true, true, true};
  s.particles.x()[7][1] = 16.0;  // outside; wrapped to y = 0, 2 Å from the nearest atom
  CHECK(config_error([&] { check_initial_positions(s, {}); }).empty());
}

TEST_CASE("an atom that wrapping puts onto another is refused; coinciding atoms inside are not") {
  Scene s = crystal();
  // One more atom a box length beyond atom 0 along x, 0.1 Å off: wrapped, 0.1 Å from it.
  s.particles.add(Kind::MD, Vec3(16.1, 0, 0), 26.98);
  const std::string msg = config_error([&] { check_initial_positions(s, {}); });
  INFO(msg);
  CHECK(has(msg, "are 0.1 Å apart once wrapped into the box"));
  CHECK(has(msg, "id 256 lies outside the periodic box"));
  // 0.6 Å off is beyond kMinAtomSeparation.
  s.particles.x()[256] = Vec3(16.6, 0, 0);
  CHECK(config_error([&] { check_initial_positions(s, {}); }).empty());
  // Across the lower face too (minimum image): -0.2 wraps to 15.8, 0.2 Å from atom 0.
  s.particles.x()[256] = Vec3(-0.2, 0, 0);
  CHECK(has(config_error([&] { check_initial_positions(s, {}); }), "0.2 Å apart"));
  // Two atoms on one site inside the box are left to LJForce (exit status 3 with their ids).
  s.particles.x()[256] = s.particles.x()[5];
  CHECK(config_error([&] { check_initial_positions(s, {}); }).empty());
}
