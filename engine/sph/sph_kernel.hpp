// SPH smoothing kernels in 3D (docs/physics.md §1): M4 cubic spline and Wendland C2 (PySPH
// "WendlandQuintic"), both with support radius 2h. Pure inline functions, no state beyond h.
//
// Pair convention (docs/physics.md §0): x_ij = x_i − x_j, r = |x_ij|, ∇_i W_ij = W'(r) x_ij / r.
#pragma once

#include <numbers>
#include <string>

#include "engine/core/particle_store.hpp"

namespace mdsph::sph {

enum class KernelType { CubicSpline, WendlandC2 };

// "cubic_spline" / "wendland_c2"; returns false (out untouched) for other names.
inline bool kernel_from_name(const std::string& name, KernelType& out) {
  if (name == "cubic_spline") {
    out = KernelType::CubicSpline;
    return true;
  }
  if (name == "wendland_c2") {
    out = KernelType::WendlandC2;
    return true;
  }
  return false;
}

inline const char* kernel_name(KernelType t) {
  switch (t) {
    case KernelType::CubicSpline:
      return "cubic_spline";
    case KernelType::WendlandC2:
      return "wendland_c2";
  }
  return "unknown";
}

struct Kernel {
  KernelType type = KernelType::CubicSpline;
  double h = 1.0;  // smoothing length, Å; support radius 2h for both kernels

  double support() const { return 2.0 * h; }

  // 3D normalisation α3, 1/Å³: 1/(π h³) (cubic spline), 21/(16 π h³) (Wendland C2).
  double alpha3() const {
    const double c = type == KernelType::CubicSpline ? 1.0 : 21.0 / 16.0;
    return c * std::numbers::inv_pi / (h * h * h);
  }

  // W(r, h), 1/Å³, and dW/dr, 1/Å⁴; exactly 0 for q = r/h ≥ 2 (formulas in KernelTable).
  double w(double r) const;
  double dw_dr(double r) const;

  // ∇_i W_ij for x_ij = x_i − x_j with r = |x_ij|: dW/dr · x_ij / r; zero when r < 1e-12 Å.
  Vec3 grad(const Vec3& xij, double r) const {
    if (r < 1e-12) return Vec3::Zero();
    return (dw_dr(r) / r) * xij;
  }
};

// The same kernel with its constants precomputed (1/h, α3, α3/h): what the pair loops use.
// Identical values to Kernel (tests/test_sph_kernel.cpp checks both).
struct KernelTable {
  explicit KernelTable(const Kernel& k)
      : cubic(k.type == KernelType::CubicSpline),
        h(k.h),
        inv_h(1.0 / k.h),
        a3(k.alpha3()),
        a3_h(k.alpha3() / k.h) {}
  bool cubic;
  double h, inv_h, a3, a3_h;

  double support() const { return 2.0 * h; }
  double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (cubic) {
      if (q < 1.0) return a3 * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      const double t = 2.0 - q;
      return a3 * 0.25 * t * t * t;
    }
    const double t = 1.0 - 0.5 * q, t2 = t * t;
    return a3 * t2 * t2 * (2.0 * q + 1.0);
  }
  double dw_dr(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (cubic) {
      if (q < 1.0) return a3_h * (-3.0 * q + 2.25 * q * q);
      const double t = 2.0 - q;
      return a3_h * (-0.75 * t * t);
    }
    const double t = 1.0 - 0.5 * q;
    return a3_h * (-5.0 * q * t * t * t);
  }
  Vec3 grad(const Vec3& xij, double r) const {
    if (r < 1e-12) return Vec3::Zero();
    return (dw_dr(r) / r) * xij;
  }
};

inline double Kernel::w(double r) const {
  return KernelTable(*this).w(r);
}
inline double Kernel::dw_dr(double r) const {
  return KernelTable(*this).dw_dr(r);
}

}  // namespace mdsph::sph
