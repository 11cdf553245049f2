// J2 plasticity, hardening laws, Jaumann predictor and EOS (docs/physics.md §2.4–2.5, §5).
#include "engine/material/constitutive.hpp"

#include <algorithm>
#include <cmath>

namespace mdsph::material {

namespace {

constexpr double kLudwikFloor = 1e-6;  // ε̄p floor in the Ludwik modulus (docs/physics.md §5.2)
constexpr double kReturnTol = 1e-10;   // |g| < kReturnTol σ_y (docs/physics.md §5.4)
constexpr int kMaxNewton = 50;

// Uncapped flow stress.
double raw_flow_stress(const J2Material& m, double eps_p) {
  switch (m.hardening) {
    case Hardening::None:
      return m.sigma_y;
    case Hardening::Linear:
      return m.sigma_y + m.H * eps_p;
    case Hardening::Swift:
      return m.F * std::pow(m.eps0() + eps_p, m.n);
    case Hardening::Ludwik:
      return m.sigma_y + m.F * std::pow(std::max(eps_p, 0.0), m.n);
  }
  return m.sigma_y;
}

// The derivative the Newton iteration of the return map uses: H' itself, except that the Ludwik
// modulus is floored (at ε̄p = 1e-6, as hardening_modulus) only where it is infinite, at ε̄p = 0.
// Flooring it wherever ε̄p < 1e-6 makes Newton a chord iteration with a too-small slope (up to
// (1e-6/ε̄p)^(1−n) times too small), which oscillates and does not meet |g| < 1e-10 σ_y within 50
// iterations for increments ending below ε̄p = 1e-6.
double newton_modulus(const J2Material& m, double eps_p) {
  if (m.hardening != Hardening::Ludwik || !(eps_p > 0)) return hardening_modulus(m, eps_p);
  if (m.sigma_max > 0 && raw_flow_stress(m, eps_p) >= m.sigma_max) return 0.0;
  return m.n * m.F * std::pow(eps_p, m.n - 1.0);
}

double equivalent(const Mat3& S) {
  return std::sqrt(1.5 * S.squaredNorm());
}

}  // namespace

bool hardening_from_name(const std::string& name, Hardening& out) {
  for (Hardening h : {Hardening::None, Hardening::Linear, Hardening::Swift, Hardening::Ludwik}) {
    if (name == hardening_name(h)) {
      out = h;
      return true;
    }
  }
  return false;
}

const char* hardening_name(Hardening h) {
  switch (h) {
    case Hardening::None:
      return "none";
    case Hardening::Linear:
      return "linear";
    case Hardening::Swift:
      return "swift";
    case Hardening::Ludwik:
      return "ludwik";
  }
  return "?";
}

double J2Material::eps0() const {
  if (F <= 0 || n <= 0 || sigma_y <= 0) return 0.0;
  return std::pow(sigma_y / F, 1.0 / n);
}

double flow_stress(const J2Material& m, double eps_p) {
  const double s = raw_flow_stress(m, eps_p);
  return m.sigma_max > 0 ? std::min(s, m.sigma_max) : s;
}

double hardening_modulus(const J2Material& m, double eps_p) {
  if (m.sigma_max > 0 && raw_flow_stress(m, eps_p) >= m.sigma_max) return 0.0;
  switch (m.hardening) {
    case Hardening::None:
      return 0.0;
    case Hardening::Linear:
      return m.H;
    case Hardening::Swift:
      return m.n * m.F * std::pow(m.eps0() + eps_p, m.n - 1.0);
    case Hardening::Ludwik:
      return m.n * m.F * std::pow(std::max(eps_p, kLudwikFloor), m.n - 1.0);
  }
  return 0.0;
}

double pressure_linear(double rho, double rho0, double K) {
  return K * (rho / rho0 - 1.0);
}

double pressure_tait(double rho, double rho0, double K, double nT) {
  if (nT == 0.0) return K * std::log(rho / rho0);
  return (K / nT) * (std::pow(rho / rho0, nT) - 1.0);
}

Mat3 jaumann_trial(const Mat3& S_n, const Mat3& L, double G, double dt) {
  const Mat3 D = 0.5 * (L + L.transpose());
  const Mat3 W = 0.5 * (L - L.transpose());
  const Mat3 rate = 2.0 * G * deviator(D) + W * S_n - S_n * W;
  return S_n + dt * rate;
}

ReturnResult j2_return_map(const Mat3& S_trial, double eps_p_n, const J2Material& m) {
  ReturnResult r;
  r.S = S_trial;
  if (m.hardening == Hardening::None) return r;

  const double sbar = equivalent(S_trial);
  const double sf_n = flow_stress(m, eps_p_n);
  if (!(sbar > sf_n)) return r;  // elastic (also catches NaN trial states)

  const double G3 = 3.0 * m.G();
  double d = 0.0;
  if (m.hardening == Hardening::Linear) {
    // σ̄* − 3G Δ − (σ_f(ε̄p_n) + H Δ) = 0, or on the cap σ̄* − 3G Δ − σ_max = 0.
    const bool capped = m.sigma_max > 0;
    if (capped && sf_n >= m.sigma_max) {
      d = (sbar - m.sigma_max) / G3;
    } else {
      d = (sbar - sf_n) / (G3 + m.H);
      if (capped && flow_stress(m, eps_p_n + d) >= m.sigma_max) d = (sbar - m.sigma_max) / G3;
    }
  } else {
    // Newton on g(Δ) = σ̄* − 3GΔ − σ_f(ε̄p_n + Δ), decreasing in Δ, g(0) > 0 ≥ g(σ̄*/(3G)).
    // A Newton iterate outside the current bracket (lo, hi) is replaced by the false-position
    // point of the bracket (Illinois variant: the g of an end kept twice in a row is halved), or
    // by the midpoint if that is not inside either. Plain bisection is not enough for Ludwik at
    // first yield: the root can lie 20+ decades below the first Newton iterate (Δ ~ 1e-25 for a
    // 1e-8 relative overstress at ε̄p_n = 0), which 50 halvings do not reach.
    const double tol = kReturnTol * (m.sigma_y > 0 ? m.sigma_y : sbar);
    double lo = 0.0, hi = sbar / G3;
    double g_lo = sbar - sf_n, g_hi = -flow_stress(m, eps_p_n + hi);
    bool fallback = false;  // the current d came from the bracket, not from Newton
    int side = 0;           // +1: the last g was > 0 (lo moved), −1: it was < 0 (hi moved)
    for (int it = 0; it < kMaxNewton; ++it) {
      const double g = sbar - G3 * d - flow_stress(m, eps_p_n + d);
      if (std::abs(g) < tol) break;
      const int s = g > 0 ? 1 : -1;
      if (s > 0) {
        lo = d;
        g_lo = g;
      } else {
        hi = d;
        g_hi = g;
      }
      if (fallback && s == side) (s > 0 ? g_hi : g_lo) *= 0.5;  // Illinois
      side = s;
      double next = d + g / (G3 + newton_modulus(m, eps_p_n + d));
      fallback = !(next > lo && next < hi);
      if (fallback) {
        next = lo + (hi - lo) * g_lo / (g_lo - g_hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      }
      d = next;
    }
  }
  d = std::max(d, 0.0);
  r.S = (flow_stress(m, eps_p_n + d) / sbar) * S_trial;
  r.d_eps_p = d;
  r.yielded = true;
  return r;
}

ReturnResult j2_update(const Mat3& S_n, double eps_p_n, const Mat3& L, double dt,
                       const J2Material& m) {
  return j2_return_map(jaumann_trial(S_n, L, m.G(), dt), eps_p_n, m);
}

}  // namespace mdsph::material
