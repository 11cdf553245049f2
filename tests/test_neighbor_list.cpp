// CellBinner / NeighborList against a brute-force O(N^2) search over periodic images.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "engine/neighbor/neighbor_list.hpp"

using namespace mdsph;

namespace {

using Key = std::tuple<std::size_t, std::size_t, int, int, int>;

std::set<Key> brute_force(const Box& box, const std::vector<Vec3>& x, double rl) {
  std::set<Key> pairs;
  const Vec3 L = box.length();
  std::array<int, 3> k{};
  for (int a = 0; a < 3; ++a) k[a] = box.periodic[a] ? int(std::ceil(rl / L[a])) + 1 : 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i; j < x.size(); ++j)
      for (int w0 = -k[0]; w0 <= k[0]; ++w0)
        for (int w1 = -k[1]; w1 <= k[1]; ++w1)
          for (int w2 = -k[2]; w2 <= k[2]; ++w2) {
            const std::array<int, 3> w{w0, w1, w2};
            if (i == j) {  // self image: count +w and -w once
              if (w == std::array<int, 3>{0, 0, 0}) continue;
              const bool positive = w0 > 0 || (w0 == 0 && (w1 > 0 || (w1 == 0 && w2 > 0)));
              if (!positive) continue;
            }
            const Vec3 s(w0 * L[0], w1 * L[1], w2 * L[2]);
            if ((x[i] - x[j] - s).squaredNorm() < rl * rl) pairs.insert({i, j, w0, w1, w2});
          }
  return pairs;
}

void check_against_brute_force(Box box, std::size_t n, double cutoff, double skin, unsigned seed,
                               int threads) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (auto& p : x)
    for (int a = 0; a < 3; ++a) {
      // Non-periodic axes: particles may stray outside the box.
      const double margin = box.periodic[a] ? 0.0 : 3.0;
      p[a] = box.lo[a] - margin + (box.length()[a] + 2 * margin) * u(rng);
    }
  NeighborList list;
  list.cutoff = cutoff;
  list.skin = skin;
  list.build(box, x, threads);
  std::set<Key> found;
  std::size_t self = 0;
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (std::size_t k = list.row[i]; k < list.row[i + 1]; ++k) {
      struct {
        std::size_t j;
        int image;
      } e{std::size_t(list.partner[k]), list.image[k]};
      CHECK((k < list.shifted[i]) == (e.image == 0));  // unshifted entries first
      const auto& w = list.images[e.image];
      const std::size_t a = std::min<std::size_t>(i, e.j), b = std::max<std::size_t>(i, e.j);
      // Normalise to i <= j: the pair (j, i, -w) is the same pair as (i, j, w).
      const int s = (std::size_t(e.j) < i) ? -1 : 1;
      const bool inserted = found.insert({a, b, s * w[0], s * w[1], s * w[2]}).second;
      CHECK_MESSAGE(inserted, "pair listed twice: " << i << " " << e.j);
      if (std::size_t(e.j) == i) ++self;
    }
  const auto expected = brute_force(box, x, cutoff + skin);
  CHECK(found.size() == expected.size());
  CHECK(found == expected);
  for (const auto& key : expected)
    if (std::get<0>(key) == std::get<1>(key)) --self;
  CHECK(self == 0);  // every self-image pair matches a brute-force self-image pair
}

}  // namespace

TEST_CASE("neighbour list equals brute force: periodic box larger than two cutoffs") {
  Box box{Vec3::Zero(), Vec3(20, 22, 24), {true, true, true}};
  check_against_brute_force(box, 400, 6.55, 1.0, 1, 1);
  check_against_brute_force(box, 400, 6.55, 1.0, 2, 2);
}

TEST_CASE("neighbour list equals brute force: non-periodic and mixed boxes") {
  check_against_brute_force(Box{Vec3(-5, 0, 3), Vec3(15, 18, 21), {false, false, false}}, 300, 6.55,
                            1.0, 3, 2);
  check_against_brute_force(Box{Vec3::Zero(), Vec3(18, 25, 18), {true, false, true}}, 300, 6.55,
                            0.5, 4, 2);
}

TEST_CASE("neighbour list equals brute force: box shorter than two cutoffs") {
  // 9 Å < 2 (6.55 + 1): several images of the same partner.
  check_against_brute_force(Box{Vec3::Zero(), Vec3(9, 10, 30), {true, true, true}}, 60, 6.55, 1.0,
                            5, 2);
  // 4 Å < cutoff: images of the particle itself, several layers of images.
  check_against_brute_force(Box{Vec3::Zero(), Vec3(4, 5, 4.5), {true, true, true}}, 5, 6.55, 1.0, 6,
                            1);
  // thin along one axis only, non-periodic elsewhere
  check_against_brute_force(Box{Vec3::Zero(), Vec3(3.0, 20, 20), {true, false, false}}, 50, 6.55,
                            1.0, 7, 2);
}

TEST_CASE("neighbour list has no self pairs without images and rebuild criterion is skin/2") {
  Box box{Vec3::Zero(), Vec3(30, 30, 30), {true, true, true}};
  std::vector<Vec3> x = {Vec3(1, 1, 1), Vec3(2, 1, 1), Vec3(10, 10, 10)};
  NeighborList list;
  list.cutoff = 2.0;
  list.skin = 1.0;
  CHECK(list.needs_rebuild(x));
  list.build(box, x, 1);
  CHECK(list.pairs() == 1);
  CHECK(list.partner[0] == 1);
  CHECK_FALSE(list.needs_rebuild(x));
  x[2][0] += 0.49;
  CHECK_FALSE(list.needs_rebuild(x));
  x[2][0] += 0.02;  // 0.51 > skin/2
  CHECK(list.needs_rebuild(x));
}
