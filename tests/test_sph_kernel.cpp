// SPH kernels (docs/physics.md §1): normalisation, gradient vs finite differences, fcc lattice
// sums (correction matrix and Shepard sum), kernel names.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "approx.hpp"
#include "engine/core/tensor.hpp"
#include "engine/sph/sph_kernel.hpp"

using namespace mdsph;
using mdsph::sph::Kernel;
using mdsph::sph::KernelType;

namespace {

constexpr double kA0 = 4.05996;  // Å, LJ aluminium lattice constant (docs/physics.md §7.1, §8)
const double kVol = kA0 * kA0 * kA0 / 4.0;  // particle volume, Å³
const double kDx = std::cbrt(kVol);         // equivalent particle spacing, Å

const KernelType kBoth[] = {KernelType::CubicSpline, KernelType::WendlandC2};

// 4π ∫_0^{2h} W r² dr by composite Simpson on n (even) intervals.
double radial_integral(const Kernel& k, int n) {
  const double b = k.support(), dr = b / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double c = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += c * k.w(r) * r * r;
  }
  return 4.0 * std::numbers::pi * s * dr / 3.0;
}

// Σ W(|x|) dx³ over the Cartesian grid x = (i, j, k)·dx covering the support.
double cartesian_sum(const Kernel& k, double dx) {
  const int m = int(std::ceil(k.support() / dx)) + 1;
  double s = 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int l = -m; l <= m; ++l) s += k.w(dx * std::sqrt(double(i * i + j * j + l * l)));
  return s * dx * dx * dx;
}

// Lattice sums around one site of a perfect fcc lattice, built from lattice vectors (no box).
struct LatticeSums {
  Mat3 correction = Mat3::Zero();  // Σ_j V (x_j − x_i) ⊗ ∇_i W_ij
  double shepard = 0;              // Σ_j V W_ij, self term included
  int neighbours = 0;              // sites j ≠ i with r < 2h
};

LatticeSums fcc_sums(const Kernel& k) {
  static const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const int m = int(std::ceil(k.support() / kA0)) + 1;
  const Vec3 xi = Vec3::Zero();
  LatticeSums s;
  s.shepard = kVol * k.w(0.0);
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b)
      for (int c = -m; c <= m; ++c)
        for (const auto& e : basis) {
          const Vec3 xj = kA0 * Vec3(a + e[0], b + e[1], c + e[2]);
          const Vec3 xij = xi - xj;
          const double r = xij.norm();
          if (r == 0.0 || r >= k.support()) continue;
          ++s.neighbours;
          s.correction += kVol * (xj - xi) * k.grad(xij, r).transpose();
          s.shepard += kVol * k.w(r);
        }
  return s;
}

// Full-precision text for MESSAGE (doctest prints doubles with ~6 digits).
std::string num(double x) {
  std::ostringstream o;
  o.precision(10);
  o << x;
  return o.str();
}

std::string name(KernelType t) {
  return sph::kernel_name(t);
}

double max_off_diagonal(const Mat3& m) {
  double o = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (a != b) o = std::max(o, std::abs(m(a, b)));
  return o;
}

}  // namespace

TEST_CASE("sph kernel: normalisation ∫W dV = 1") {
  for (KernelType t : kBoth) {
    for (double h : {1.0, kDx * 1.3}) {
      const Kernel k{t, h};
      const double radial = radial_integral(k, 2000);
      const double cart = cartesian_sum(k, h / 20.0);
      MESSAGE(name(t), " h=", num(h), " A: radial Simpson(2000) ∫W dV − 1 = ", num(radial - 1.0),
              ", Cartesian sum (dx=h/20) − 1 = ", num(cart - 1.0));
      CHECK(std::abs(radial - 1.0) < 1e-4);
      // The 3D grid sum of these smooth compact kernels converges fast: it also meets 1e-4.
      CHECK(std::abs(cart - 1.0) < 1e-4);
    }
  }
}

TEST_CASE("sph kernel: exactly zero outside the support") {
  for (KernelType t : kBoth) {
    const Kernel k{t, 1.3};
    CHECK(k.support() == test::rel(2.6, 1e-5));
    for (double r : {2.6, 2.6 + 1e-12, 3.0, 100.0}) {
      CHECK(k.w(r) == 0.0);
      CHECK(k.dw_dr(r) == 0.0);
      CHECK(k.grad(Vec3(r, 0, 0), r) == Vec3::Zero());
    }
    CHECK(k.w(0.0) > 0.0);
    CHECK(k.dw_dr(0.0) == 0.0);
    CHECK(k.grad(Vec3::Zero(), 0.0) == Vec3::Zero());
    CHECK(k.grad(Vec3(1e-13, 0, 0), 1e-13) == Vec3::Zero());
  }
}

TEST_CASE("sph kernel: gradient equals central finite difference of W") {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  auto random_unit = [&] {
    Vec3 u;
    do u = Vec3(uni(rng), uni(rng), uni(rng));
    while (u.norm() < 0.1 || u.norm() > 1.0);
    return u.normalized();
  };
  for (KernelType t : kBoth) {
    const Kernel k{t, 1.3 * kDx};
    const double h = k.h, eps = 1e-5 * h;
    double worst_grad = 0, worst_dwdr = 0;
    for (int n = 0; n < 2000; ++n) {
      // r in [0.05h, 1.95h]: away from the origin and from the support edge.
      const double r = h * (1.0 + 0.95 * uni(rng));
      const Vec3 x = r * random_unit();
      const Vec3 u = random_unit();
      const Vec3 g = k.grad(x, x.norm());
      const double fd = (k.w((x + eps * u).norm()) - k.w((x - eps * u).norm())) / (2.0 * eps);
      const double e_grad = std::abs(fd - g.dot(u)) / g.norm();
      worst_grad = std::max(worst_grad, e_grad);
      CHECK(e_grad < 1e-6);
      // Full vector, one axis at a time.
      Vec3 fd_vec;
      for (int a = 0; a < 3; ++a) {
        const Vec3 ea = Vec3::Unit(a);
        fd_vec[a] = (k.w((x + eps * ea).norm()) - k.w((x - eps * ea).norm())) / (2.0 * eps);
      }
      CHECK((fd_vec - g).norm() < 1e-6 * g.norm());
      // dW/dr against the finite difference of w(r).
      const double fd_r = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
      const double e_dwdr = std::abs(fd_r - k.dw_dr(r)) / std::abs(k.dw_dr(r));
      worst_dwdr = std::max(worst_dwdr, e_dwdr);
      CHECK(e_dwdr < 1e-6);
      // Sign convention: ∇_i W_ij is antiparallel to x_ij (W' < 0).
      CHECK(g.dot(x) < 0.0);
    }
    MESSAGE(name(t), ": worst relative error ∇W·u vs FD = ", num(worst_grad),
            ", dW/dr vs FD = ", num(worst_dwdr));
  }
}

TEST_CASE("sph kernel: fcc lattice sums (a0 = 4.05996 Å)") {
  CHECK(kDx == test::rel(2.5576, 2e-5));

  SUBCASE("cubic spline, docs/physics.md §1 values") {
    struct Case {
      double ratio, diag;
    };
    for (const Case c : {Case{1.3, 1.0127}, Case{1.2, 1.0205}, Case{1.5, 0.9932}}) {
      const Kernel k{KernelType::CubicSpline, c.ratio * kDx};
      const LatticeSums s = fcc_sums(k);
      MESSAGE("cubic_spline h=", c.ratio, "dx=", num(k.h), " A: correction diag = (",
              num(s.correction(0, 0)), ", ", num(s.correction(1, 1)), ", ", num(s.correction(2, 2)),
              "), max off-diag = ", num(max_off_diagonal(s.correction)),
              ", shepard = ", num(s.shepard), ", neighbours = ", s.neighbours);
      for (int a = 0; a < 3; ++a) CHECK(std::abs(s.correction(a, a) - c.diag) < 5e-5);
      CHECK(max_off_diagonal(s.correction) < 1e-12);
      if (c.ratio == 1.3) {
        CHECK(std::abs(s.shepard - 1.0021) < 5e-5);
        // docs/physics.md §1.3: 78 fcc neighbours inside 2h = 6.650 Å.
        CHECK(k.support() == test::rel(6.650, 1e-4));
        CHECK(s.neighbours == 78);
      }
    }
  }

  SUBCASE("wendland C2 at h = 1.3 dx") {
    // docs/physics.md gives no reference values for Wendland C2: the sums are printed, and only
    // closeness to 1 (|sum − 1| < 0.05) is asserted.
    const Kernel k{KernelType::WendlandC2, 1.3 * kDx};
    const LatticeSums s = fcc_sums(k);
    MESSAGE("wendland_c2 h=1.3dx=", num(k.h), " A: correction diag = (", num(s.correction(0, 0)),
            ", ", num(s.correction(1, 1)), ", ", num(s.correction(2, 2)),
            "), max off-diag = ", num(max_off_diagonal(s.correction)),
            ", shepard = ", num(s.shepard), ", neighbours = ", s.neighbours);
    for (int a = 0; a < 3; ++a) CHECK(std::abs(s.correction(a, a) - 1.0) < 0.05);
    CHECK(max_off_diagonal(s.correction) < 1e-12);
    CHECK(std::abs(s.shepard - 1.0) < 0.05);
    CHECK(s.neighbours == 78);
  }
}

TEST_CASE("sph kernel: names") {
  for (KernelType t : kBoth) {
    KernelType back =
        t == KernelType::CubicSpline ? KernelType::WendlandC2 : KernelType::CubicSpline;
    REQUIRE(sph::kernel_from_name(sph::kernel_name(t), back));
    CHECK(back == t);
  }
  CHECK(std::string(sph::kernel_name(KernelType::CubicSpline)) == "cubic_spline");
  CHECK(std::string(sph::kernel_name(KernelType::WendlandC2)) == "wendland_c2");
  KernelType out = KernelType::WendlandC2;
  CHECK_FALSE(sph::kernel_from_name("gaussian", out));
  CHECK_FALSE(sph::kernel_from_name("Cubic_Spline", out));
  CHECK_FALSE(sph::kernel_from_name("", out));
  CHECK(out == KernelType::WendlandC2);  // untouched on failure

  const Kernel def;
  CHECK(def.type == KernelType::CubicSpline);
  CHECK(def.h == 1.0);
  CHECK(def.support() == 2.0);
}
