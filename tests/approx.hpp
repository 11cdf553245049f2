// A purely relative tolerance for the physics tests: |actual - expected| < tol * max(|actual|,
// |expected|). doctest::Approx(x).epsilon(tol) alone also grants tol * 1.0 of absolute slack (its
// default scale), which for values of order one or below loosens a "5 %" check to 10 % and more;
// every numeric comparison in tests/ goes through rel() instead.
#pragma once

#include <doctest/doctest.h>

namespace mdsph::test {

inline doctest::Approx rel(double expected, double tol) {
  return doctest::Approx(expected).epsilon(tol).scale(0.0);
}

}  // namespace mdsph::test
