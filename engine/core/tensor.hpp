// Small tensor helpers: symmetric tensors stored as Sym6 (xx yy zz xy yz xz) and full 3x3 Mat3.
#pragma once

#include <cmath>

#include <Eigen/Dense>

#include "engine/core/particle_store.hpp"

namespace mdsph {

inline Mat3 to_mat3(const Sym6& s) {
  Mat3 m;
  m << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  return m;
}

// The symmetric part of m as Sym6.
inline Sym6 to_sym6(const Mat3& m) {
  Sym6 s;
  s << m(0, 0), m(1, 1), m(2, 2), 0.5 * (m(0, 1) + m(1, 0)), 0.5 * (m(1, 2) + m(2, 1)),
      0.5 * (m(0, 2) + m(2, 0));
  return s;
}

// s · v for a symmetric s.
inline Vec3 sym_times(const Sym6& s, const Vec3& v) {
  return Vec3(s[0] * v[0] + s[3] * v[1] + s[5] * v[2], s[3] * v[0] + s[1] * v[1] + s[4] * v[2],
              s[5] * v[0] + s[4] * v[1] + s[2] * v[2]);
}

inline Mat3 deviator(const Mat3& m) {
  return m - (m.trace() / 3.0) * Mat3::Identity();
}

// Von Mises equivalent stress sqrt(3/2 S:S) of a stress tensor (deviator taken inside).
inline double von_mises(const Mat3& sigma) {
  const Mat3 s = deviator(sigma);
  return std::sqrt(1.5 * s.cwiseProduct(s).sum());
}

inline double von_mises(const Sym6& s) {
  const double p = (s[0] + s[1] + s[2]) / 3.0;
  const double a = s[0] - p, b = s[1] - p, c = s[2] - p;
  const double j2 = 0.5 * (a * a + b * b + c * c) + s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  return std::sqrt(3.0 * j2);
}

}  // namespace mdsph
