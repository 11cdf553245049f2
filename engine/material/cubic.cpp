// Cubic elasticity, orientation, Christoffel matrix and the LJ lattice constants
// (docs/physics.md §5.7).
#include "engine/material/cubic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include <Eigen/SVD>

#include "engine/core/errors.hpp"
#include "engine/core/units.hpp"
#include "engine/material/presets.hpp"

namespace mdsph::material {

namespace {

std::string gpa(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g GPa", v / units::kGPa);
  return buf;
}

}  // namespace

double CubicElastic::max_longitudinal_modulus() const {
  return std::max({C11, 0.5 * (C11 + C12 + 2.0 * C44), (C11 + 2.0 * C12 + 4.0 * C44) / 3.0});
}

Mat3 cubic_stress(const CubicElastic& c, const Mat3& Q, const Mat3& eps) {
  const Mat3 e = Q * eps * Q.transpose();
  Mat3 s;
  const double tr = e(0, 0) + e(1, 1) + e(2, 2);
  const double d = c.C11 - c.C12;
  for (int a = 0; a < 3; ++a) s(a, a) = d * e(a, a) + c.C12 * tr;
  const double g = 2.0 * c.C44;
  s(0, 1) = s(1, 0) = g * 0.5 * (e(0, 1) + e(1, 0));
  s(1, 2) = s(2, 1) = g * 0.5 * (e(1, 2) + e(2, 1));
  s(0, 2) = s(2, 0) = g * 0.5 * (e(0, 2) + e(2, 0));
  return Q.transpose() * s * Q;
}

Mat3 cubic_jaumann_trial(const Mat3& S_n, const Mat3& L, const CubicElastic& c, const Mat3& Q,
                         double dt) {
  const Mat3 D = 0.5 * (L + L.transpose());
  const Mat3 W = 0.5 * (L - L.transpose());
  const Mat3 rate = cubic_stress(c, Q, deviator(D)) + W * S_n - S_n * W;
  return S_n + dt * rate;
}

Mat3 rotate_with_spin(const Mat3& Q, const Mat3& L, double dt) {
  const Mat3 hW = (0.25 * dt) * (L - L.transpose());  // dt W / 2
  const Mat3 R = (Mat3::Identity() - hW).inverse() * (Mat3::Identity() + hW);
  return Q * R.transpose();
}

// Newton's iteration for the orthogonal polar factor, X <- (z X + X^-T / z) / 2 with the
// determinant scaling z = |det X|^(-1/3) (Higham 1986): quadratic convergence, 3-5 iterations
// for the near-rotations of a solid, several times cheaper than an SVD. It stops when a step
// changes X by <= 1e-9 (the error is then ~1e-18); the SVD remains for an F on which it does not
// converge within 30 iterations.
Mat3 polar_rotation(const Mat3& F) {
  Mat3 X = F;
  for (int k = 0; k < 30; ++k) {
    const double det = X.determinant();
    if (!(det > 0.0) || !std::isfinite(det)) break;
    const double z = k < 6 ? std::cbrt(1.0 / det) : 1.0;
    const Mat3 next = 0.5 * (z * X + X.inverse().transpose() / z);
    const double change = (next - X).lpNorm<Eigen::Infinity>();
    X = next;
    if (change <= 1e-9) return X;  // the next step would change X by ~change², below round-off
  }
  const Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

Mat3 christoffel(const CubicElastic& c, const Vec3& n) {
  // Gamma u = C : (u (x) n) n: the traction on the plane normal to n of the strain sym(u (x) n).
  Mat3 G;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = Vec3::Unit(k);
    const Mat3 eps = 0.5 * (u * n.transpose() + n * u.transpose());
    G.col(k) = cubic_stress(c, c.Q0, eps) * n;
  }
  return G;
}

void check_cubic(const CubicElastic& c, const std::string& owner) {
  if (!(c.C11 - c.C12 > 0))
    throw ConfigError(owner + ": C11 - C12 = " + gpa(c.C11 - c.C12) + " (C11 = " + gpa(c.C11) +
                      ", C12 = " + gpa(c.C12) +
                      ") must be > 0 (a cubic stiffness is positive definite only for C11 > C12)");
  if (!(c.C44 > 0)) throw ConfigError(owner + ": C44 = " + gpa(c.C44) + " must be > 0");
  if (!(c.C11 + 2.0 * c.C12 > 0))
    throw ConfigError(owner + ": C11 + 2 C12 = " + gpa(c.C11 + 2.0 * c.C12) +
                      " (C11 = " + gpa(c.C11) + ", C12 = " + gpa(c.C12) +
                      ") must be > 0 (the bulk modulus (C11 + 2 C12)/3 is positive)");
  const double off = (c.Q0 * c.Q0.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff();
  const double det = c.Q0.determinant();
  if (!(off < 1e-9) || !(std::abs(det - 1.0) < 1e-9)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "max |Q Q^T - I| = %.3g, det = %.6g", off, det);
    throw ConfigError(owner + ": orientation = {" + format_orientation(c.Q0) +
                      "} is not a rotation (" + buf +
                      "); valid: three orthonormal rows (the crystal axes in the box frame), "
                      "|Q Q^T - I| < 1e-9 and det = +1");
  }
}

Mat3 parse_orientation(const std::string& text, const std::string& owner) {
  std::vector<std::vector<double>> rows(1);
  std::string num;
  auto flush = [&] {
    if (num.empty()) return;
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(num, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != num.size())
      throw ConfigError(owner + ": orientation: '" + num +
                        "' is not a number; valid: three rows of three numbers, "
                        "orientation = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}");
    rows.back().push_back(v);
    num.clear();
  };
  for (char ch : text) {
    if (ch == ',') {
      flush();
      rows.emplace_back();
    } else if (ch == ' ' || ch == '\t') {
      flush();
    } else {
      num += ch;
    }
  }
  flush();
  bool ok = rows.size() == 3;
  for (const auto& r : rows) ok = ok && r.size() == 3;
  if (!ok)
    throw ConfigError(owner + ": orientation = '" + text +
                      "' is not three rows of three numbers; valid: "
                      "orientation = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}} (the crystal axes)");
  Mat3 Q;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) Q(a, b) = rows[std::size_t(a)][std::size_t(b)];
  return Q;
}

std::string format_orientation(const Mat3& Q) {
  std::ostringstream o;
  for (int a = 0; a < 3; ++a) {
    o << (a ? ", {" : "{");
    for (int b = 0; b < 3; ++b) o << (b ? ", " : "") << Q(a, b);
    o << "}";
  }
  return o.str();
}

LatticeConstants lj_fcc_constants(double epsilon, double sigma, double rc) {
  static const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  // phi'(r) and phi''(r) of 4 eps [(s/r)^12 - (s/r)^6].
  auto d1 = [&](double r) {
    const double s6 = std::pow(sigma / r, 6);
    return 4.0 * epsilon * (-12.0 * s6 * s6 + 6.0 * s6) / r;
  };
  auto d2 = [&](double r) {
    const double s6 = std::pow(sigma / r, 6);
    return 4.0 * epsilon * (156.0 * s6 * s6 - 42.0 * s6) / (r * r);
  };
  // Sums over the sites within rc of one atom: virial sum r phi'(r), and the Born sums.
  auto sums = [&](double a, double& vir, double& s11, double& s12) {
    vir = s11 = s12 = 0;
    const int m = int(std::ceil(rc / a)) + 1;
    for (int i = -m; i <= m; ++i)
      for (int j = -m; j <= m; ++j)
        for (int k = -m; k <= m; ++k)
          for (const auto& b : basis) {
            const Vec3 x = a * Vec3(i + b[0], j + b[1], k + b[2]);
            const double r = x.norm();
            if (!(r > 0) || !(r < rc)) continue;
            vir += r * d1(r);
            const double w = (d2(r) - d1(r) / r) / (r * r);
            s11 += w * x[0] * x[0] * x[0] * x[0];
            s12 += w * x[0] * x[0] * x[1] * x[1];
          }
  };
  // Zero pressure: the virial sum vanishes; it is negative (repulsion, phi' < 0) below a0 and
  // positive above. Bisection around the nearest-neighbour distance 2^(1/6) sigma (a = r_nn sqrt
  // 2).
  double lo = 0.9 * std::pow(2.0, 1.0 / 6.0) * sigma * std::sqrt(2.0), hi = lo / 0.9 * 1.1;
  double vir = 0, s11 = 0, s12 = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    sums(mid, vir, s11, s12);
    (vir < 0 ? lo : hi) = mid;
  }
  LatticeConstants out;
  out.a0 = 0.5 * (lo + hi);
  sums(out.a0, vir, s11, s12);
  const double omega = out.a0 * out.a0 * out.a0 / 4.0;
  out.C11 = s11 / (2.0 * omega);
  out.C12 = s12 / (2.0 * omega);
  out.C44 = out.C12;  // the same sum x^2 y^2: the Cauchy relation
  return out;
}

const LatticeConstants& lj_aluminium_constants() {
  static const LatticeConstants c =
      lj_fcc_constants(LJAluminium::epsilon, LJAluminium::sigma, LJAluminium::cutoff);
  return c;
}

}  // namespace mdsph::material
