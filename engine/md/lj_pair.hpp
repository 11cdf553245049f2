// Lennard-Jones pair kernel (docs/physics.md §8), plain truncation at rc, optional energy shift.
//   phi(r) = 4 eps [(s/r)^12 - (s/r)^6] - shift,  f_ij = -phi'(r) x_ij / r = fpair(r2) x_ij.
#pragma once

#include <cmath>

namespace mdsph {

struct LJPair {
  double lj1, lj2, lj3, lj4, offset, rc2;

  LJPair(double epsilon, double sigma, double cutoff, bool shift) {
    const double s6 = std::pow(sigma, 6);
    lj1 = 48.0 * epsilon * s6 * s6;
    lj2 = 24.0 * epsilon * s6;
    lj3 = 4.0 * epsilon * s6 * s6;
    lj4 = 4.0 * epsilon * s6;
    rc2 = cutoff * cutoff;
    const double rc6inv = 1.0 / (rc2 * rc2 * rc2);
    offset = shift ? rc6inv * (lj3 * rc6inv - lj4) : 0.0;
  }
  // Force magnitude over distance: f_ij = fpair * x_ij (eV/Å²).
  double fpair(double r2) const {
    const double r2inv = 1.0 / r2;
    const double r6inv = r2inv * r2inv * r2inv;
    return r6inv * (lj1 * r6inv - lj2) * r2inv;
  }
  // The same force law (energy shifts aside): the same fpair at every r2.
  bool same_forces(const LJPair& o) const { return lj1 == o.lj1 && lj2 == o.lj2 && rc2 == o.rc2; }
  double energy(double r2) const {  // eV
    const double r6inv = 1.0 / (r2 * r2 * r2);
    return r6inv * (lj3 * r6inv - lj4) - offset;
  }
};

}  // namespace mdsph
