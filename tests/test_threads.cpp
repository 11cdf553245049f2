// Results do not depend on the thread count beyond rounding: the shipped nanoindentation (the
// README's main job) and the rotating cylinder, 1,000 steps on one thread and on two, positions
// compared particle by particle (by id). Pair sums scattered to both partners are added in a
// fixed order for a given thread count (ScatterBuffer, parallel_sum), so a second run on the
// same thread count is bit-identical; between thread counts the partial sums split differently,
// a rounding-level difference that the chaotic MD part amplifies over the run.
#include <doctest/doctest.h>

#include <omp.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "engine/core/pipeline.hpp"
#include "lua/scene_script.hpp"
#include "test_util.hpp"

namespace mdsph {
namespace {

// Positions by id after `steps` steps of a scene file on `threads` threads.
std::map<std::int64_t, Vec3> positions_after(const std::string& scene, long steps, int threads,
                                             const std::map<std::string, std::string>& sets) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  SceneOptions options;
  options.sets = sets;
  options.steps = steps;
  LoadedScene loaded = load_scene(test::source_path(scene), options);
  Scene& s = *loaded.scene;
  s.dry_run = true;  // no output files
  s.output_dir = test::temp_dir("threads");
  Pipeline pipeline(std::move(loaded.engines));
  pipeline.setup(s);
  s.last_step = s.step + steps;
  pipeline.initialize(s);
  pipeline.run(s, steps);
  omp_set_num_threads(before);
  std::map<std::int64_t, Vec3> out;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    out[s.particles.id()[i]] = s.particles.x()[i];
  return out;
}

double largest_difference(const std::map<std::int64_t, Vec3>& a,
                          const std::map<std::int64_t, Vec3>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (const auto& [id, x] : a) {
    const auto it = b.find(id);
    REQUIRE(it != b.end());
    worst = std::max(worst, (x - it->second).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

TEST_CASE("nanoindentation (README scene, recommended scheme): 1 and 2 threads agree") {
  const std::map<std::string, std::string> sets;  // the shipped defaults
  const auto one = positions_after("scenes/nanoindent.lua", 1000, 1, sets);
  const auto two = positions_after("scenes/nanoindent.lua", 1000, 2, sets);
  const auto again = positions_after("scenes/nanoindent.lua", 1000, 2, sets);
  const double d = largest_difference(one, two);
  MESSAGE("nanoindent, 1000 steps: largest position difference 1 vs 2 threads " << d << " Å");
  // Rounding of the partial sums, amplified by the MD part: 3e-12 Å before this was measured.
  CHECK(d <= 3e-12);
  CHECK(largest_difference(two, again) == 0.0);  // run to run: bit-identical
}

TEST_CASE("rotating cylinder (total-Lagrangian and corrected updated SPH): 1 and 2 threads agree") {
  for (const auto& sets : {std::map<std::string, std::string>{{"formulation", "total"}},
                           std::map<std::string, std::string>{{"correction", "full"}}}) {
    const auto one = positions_after("scenes/rotating_cylinder.lua", 1000, 1, sets);
    const auto two = positions_after("scenes/rotating_cylinder.lua", 1000, 2, sets);
    const double d = largest_difference(one, two);
    MESSAGE("rotating cylinder " << sets.begin()->first << "=" << sets.begin()->second
                                 << ", 1000 steps: largest position difference " << d << " Å");
    CHECK(d <= 1e-12);
  }
}

}  // namespace mdsph
