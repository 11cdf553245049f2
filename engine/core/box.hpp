// The simulation box: orthorhombic, periodic per axis.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace mdsph {

using Vec3 = Eigen::Vector3d;

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Ones();
  std::array<bool, 3> periodic{true, true, true};
  // Shrink-wrapped non-periodic axes (box{shrink_wrap}, engine/core/box_growth.hpp): the box
  // grows along them to hold every particle.
  std::array<bool, 3> grows{false, false, false};
  bool grows_any() const {
    return (grows[0] && !periodic[0]) || (grows[1] && !periodic[1]) || (grows[2] && !periodic[2]);
  }

  Vec3 length() const { return hi - lo; }
  double volume() const { return length().prod(); }

  // Map a position into the primary image along the periodic axes.
  Vec3 wrap(Vec3 x) const {
    const Vec3 L = length();
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      x[a] -= L[a] * std::floor((x[a] - lo[a]) / L[a]);
      if (x[a] >= hi[a]) x[a] = lo[a];  // guard against rounding up to hi
    }
    return x;
  }
};

}  // namespace mdsph
