// J2 plasticity, hardening laws, Jaumann rate and EOS of one material point (docs/physics.md
// §2.4–2.6, §5): constants of the paper material, the §5 material-point tests (a)–(c) for every
// hardening law, Jaumann objectivity (§2 test c) and the robustness of the return map.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "approx.hpp"
#include "engine/core/units.hpp"
#include "engine/material/constitutive.hpp"

using namespace mdsph;
using namespace mdsph::material;

namespace {

constexpr double kGPa = units::kGPa;
constexpr double kToGPa = units::kEvPerA3ToGPa;
constexpr double kRho0 = 1.61273;  // amu/Å³ (docs/physics.md §13); only ρ/ρ0 enters

// |value − quoted| within half a unit of the last digit quoted.
void check_digits(double value, double quoted, double last_digit, const char* what) {
  INFO(what << ": " << value << " vs quoted " << quoted);
  CHECK(std::abs(value - quoted) <= 0.5 * last_digit);
}

J2Material paper_law(Hardening h) {
  J2Material m = saitoh2010();
  m.hardening = h;
  if (h == Hardening::Linear) m.H = 10.0 * kGPa;
  return m;
}

const Hardening kAllLaws[] = {Hardening::Swift, Hardening::Ludwik, Hardening::Linear,
                              Hardening::None};

std::string name(Hardening h) {
  return hardening_name(h);
}

double equivalent(const Mat3& S) {
  return std::sqrt(1.5 * S.squaredNorm());
}

// Root of an increasing function f on [lo, hi] (f(lo) ≤ 0 ≤ f(hi)) by bisection.
template <class Fn>
double bisect(Fn f, double lo, double hi) {
  for (int it = 0; it < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)) + 1e-300; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// ---- material-point driver ---------------------------------------------------------------------
// One point with prescribed velocity gradient L: S by j2_update, ρ by dρ/dt = −ρ tr D (explicit
// Euler), p by the linear EOS, σ = −pI + S.
struct MaterialPoint {
  Mat3 S = Mat3::Zero();
  double eps_p = 0.0;
  double rho = kRho0;
};

// Test (c) bookkeeping: after every plastic step |σ̄ − σ_f(ε̄p)| < 1e-9 σ_y; ε̄p never decreases.
struct Consistency {
  double max_err = 0.0;  // max |σ̄_{n+1} − σ_f(ε̄p_{n+1})| / σ_y over the plastic steps
  long plastic_steps = 0;
  bool monotone = true;
};

ReturnResult advance(MaterialPoint& p, const Mat3& L, double dt, const J2Material& m,
                     Consistency& c) {
  const ReturnResult r = j2_update(p.S, p.eps_p, L, dt, m);
  const double eps_p_old = p.eps_p;
  p.S = r.S;
  p.eps_p += r.d_eps_p;
  p.rho -= dt * p.rho * L.trace();
  if (p.eps_p < eps_p_old || r.d_eps_p < 0) c.monotone = false;
  if (r.yielded) {
    ++c.plastic_steps;
    c.max_err =
        std::max(c.max_err, std::abs(equivalent(p.S) - flow_stress(m, p.eps_p)) / m.sigma_y);
  }
  return r;
}

Mat3 cauchy(const MaterialPoint& p, const J2Material& m) {
  return -pressure_linear(p.rho, kRho0, m.K()) * Mat3::Identity() + p.S;
}

void check_consistency(const Consistency& c, bool expect_yield) {
  CHECK(c.max_err < 1e-9);
  CHECK(c.monotone);
  if (expect_yield)
    CHECK(c.plastic_steps > 0);
  else
    CHECK(c.plastic_steps == 0);
}

// ---- analytic answers --------------------------------------------------------------------------
// Uniaxial strain, deviatoric part: S_yy for the (log) strain ε = ∫D_yy dt. Elastic (4G/3)ε up to
// 2G|ε| = σ_y, then ±(2/3)σ_f(ε̄p) with ε̄p = (2/3)|ε| − σ_f(ε̄p)/(3G).
double uniaxial_strain_Syy(const J2Material& m, double eps, double* eps_p_out = nullptr) {
  const double G = m.G(), a = std::abs(eps);
  double ep = 0.0, s = (4.0 * G / 3.0) * a;
  if (m.hardening != Hardening::None && 2.0 * G * a > flow_stress(m, 0.0)) {
    ep = bisect([&](double x) { return x + flow_stress(m, x) / (3.0 * G) - 2.0 * a / 3.0; }, 0.0,
                2.0 * a / 3.0);
    s = (2.0 / 3.0) * flow_stress(m, ep);
  }
  if (eps_p_out) *eps_p_out = ep;
  return std::copysign(s, eps);
}

// Uniaxial stress, small strain: σ(ε) from σ = σ_f(ε̄p), |ε| = σ/E + ε̄p (elastic σ = Eε).
double uniaxial_stress_sigma(const J2Material& m, double eps) {
  const double a = std::abs(eps);
  if (m.hardening == Hardening::None || m.E * a <= flow_stress(m, 0.0)) return m.E * eps;
  const double ep = bisect([&](double x) { return x + flow_stress(m, x) / m.E - a; }, 0.0, a);
  return std::copysign(flow_stress(m, ep), eps);
}

}  // namespace

TEST_CASE(
    "constitutive: paper constants, moduli and hardening curves (docs/physics.md §5.2, §5.6)") {
  const J2Material m = saitoh2010();
  CHECK(m.hardening == Hardening::Swift);
  check_digits(m.E, 1.94173, 1e-5, "E [eV/A^3]");
  check_digits(m.G(), 0.713348, 1e-6, "G [eV/A^3]");
  check_digits(m.K(), 2.32822, 1e-5, "K [eV/A^3]");
  CHECK(m.lambda() == test::rel(m.K() - 2.0 * m.G() / 3.0, 1e-14));
  check_digits(m.sigma_y, 0.0437030, 1e-7, "sigma_y [eV/A^3]");
  check_digits(m.F, 0.352458, 1e-6, "F [eV/A^3]");
  CHECK(m.n == 0.3605);
  check_digits(m.eps0(), 3.056e-3, 1e-6, "eps0");
  check_digits(hardening_modulus(m, 0.0) * kToGPa, 826.0, 1.0, "H'(0) Swift [GPa]");
  CHECK(flow_stress(m, 0.0) == test::rel(m.sigma_y, 1e-13));  // Swift continuous
  // §2.6 / §5 (a): uniaxial-strain elastic limit.
  const double eps_hel = m.sigma_y / (2.0 * m.G());
  check_digits(eps_hel, 0.03063, 1e-5, "eps_HEL");
  check_digits((m.K() + 4.0 * m.G() / 3.0) * eps_hel * kToGPa, 16.09, 0.01, "sigma_yy,HEL [GPa]");
  MESSAGE("saitoh2010: E " << m.E << " G " << m.G() << " K " << m.K() << " lambda " << m.lambda()
                           << " sigma_y " << m.sigma_y << " F " << m.F << " eV/A^3, eps0 "
                           << m.eps0() << ", H'(0) " << hardening_modulus(m, 0.0) * kToGPa
                           << " GPa, eps_HEL " << eps_hel);

  const double eps_p[] = {0.001, 0.01, 0.05, 0.1, 0.2};
  const double swift[] = {7.75, 11.8, 19.6, 24.9, 31.8};
  const double ludwik[] = {11.7, 17.7, 26.2, 31.6, 38.6};
  J2Material lw = m;
  lw.hardening = Hardening::Ludwik;
  const double swift_digit[] = {0.01, 0.1, 0.1, 0.1, 0.1}, ludwik_digit = 0.1;
  std::ostringstream table;
  table << "flow stress [GPa] swift/ludwik:";
  for (int k = 0; k < 5; ++k) {
    const double s = flow_stress(m, eps_p[k]) * kToGPa, l = flow_stress(lw, eps_p[k]) * kToGPa;
    check_digits(s, swift[k], swift_digit[k], "Swift sigma_f [GPa]");
    check_digits(l, ludwik[k], ludwik_digit, "Ludwik sigma_f [GPa]");
    table << " " << eps_p[k] << ": " << s << "/" << l;
  }
  MESSAGE(table.str());

  const J2Material lj = lj_consistent();
  check_digits(lj.E, 1.2502, 1e-4, "lj_consistent E [eV/A^3]");
  CHECK(lj.nu == 0.363);
  CHECK(lj.sigma_y == m.sigma_y);
  CHECK(lj.F == m.F);
  CHECK(lj.n == m.n);
  CHECK(lj.hardening == Hardening::Swift);
}

TEST_CASE("constitutive: hardening laws, moduli, cap and EOS") {
  J2Material m = saitoh2010();
  // H' is dσ_f/dε̄p (central differences) for every law.
  for (Hardening h : {Hardening::Swift, Hardening::Ludwik, Hardening::Linear}) {
    m = paper_law(h);
    INFO(name(h));
    CHECK(flow_stress(m, 0.0) == test::rel(m.sigma_y, 1e-13));
    for (double e : {2e-6, 1e-4, 1e-2, 0.3}) {
      const double de = 1e-4 * e;
      const double fd = (flow_stress(m, e + de) - flow_stress(m, e - de)) / (2 * de);
      CHECK(hardening_modulus(m, e) == test::rel(fd, 1e-6));
    }
  }
  m = paper_law(Hardening::Linear);
  CHECK(hardening_modulus(m, 0.3) == m.H);
  CHECK(flow_stress(m, 0.1) == test::rel(m.sigma_y + 0.1 * m.H, 1e-14));
  // Ludwik: the modulus is floored at ε̄p = 1e-6, the flow stress is not.
  m = paper_law(Hardening::Ludwik);
  CHECK(std::isfinite(hardening_modulus(m, 0.0)));
  CHECK(hardening_modulus(m, 0.0) == hardening_modulus(m, 1e-6));
  CHECK(hardening_modulus(m, 1e-9) == hardening_modulus(m, 1e-6));
  CHECK(flow_stress(m, 1e-9) - m.sigma_y == test::rel(m.F * std::pow(1e-9, m.n), 1e-5));
  m = paper_law(Hardening::None);
  CHECK(hardening_modulus(m, 0.1) == 0.0);
  // Cap: σ_f ≤ σ_max, H' = 0 above it.
  for (Hardening h : {Hardening::Swift, Hardening::Ludwik, Hardening::Linear}) {
    m = paper_law(h);
    m.sigma_max = 30.0 * kGPa;
    INFO(name(h));
    CHECK(flow_stress(m, 5.0) == m.sigma_max);
    CHECK(hardening_modulus(m, 5.0) == 0.0);
    CHECK(flow_stress(m, 1e-3) < m.sigma_max);
    CHECK(hardening_modulus(m, 1e-3) > 0.0);
  }
  // EOS: compression positive, slope K at ρ0; Tait → linear for nT = 1.
  const double K = saitoh2010().K();
  CHECK(pressure_linear(kRho0, kRho0, K) == 0.0);
  CHECK(pressure_linear(1.01 * kRho0, kRho0, K) == test::rel(0.01 * K, 1e-12));
  CHECK(pressure_linear(0.99 * kRho0, kRho0, K) < 0.0);
  CHECK(pressure_tait(kRho0, kRho0, K, 7.0) == 0.0);
  CHECK(pressure_tait(1.02 * kRho0, kRho0, K, 1.0) ==
        test::rel(pressure_linear(1.02 * kRho0, kRho0, K), 1e-12));
  CHECK(pressure_tait(1.02 * kRho0, kRho0, K, 7.0) ==
        test::rel(K / 7.0 * (std::pow(1.02, 7.0) - 1.0), 1e-14));
  const double dr = 1e-6 * kRho0;
  CHECK((pressure_tait(kRho0 + dr, kRho0, K, 7.0) - pressure_tait(kRho0 - dr, kRho0, K, 7.0)) /
            (2 * dr / kRho0) ==
        test::rel(K, 1e-6));
  CHECK(pressure_tait(1.02 * kRho0, kRho0, K, 0.0) == test::rel(K * std::log(1.02), 1e-5));
}

TEST_CASE("constitutive: hardening names round trip, bad names rejected") {
  for (Hardening h : kAllLaws) {
    Hardening out = h == Hardening::Swift ? Hardening::None : Hardening::Swift;
    CHECK(hardening_from_name(hardening_name(h), out));
    CHECK(out == h);
  }
  CHECK(std::string(hardening_name(Hardening::Swift)) == "swift");
  CHECK(std::string(hardening_name(Hardening::Ludwik)) == "ludwik");
  CHECK(std::string(hardening_name(Hardening::Linear)) == "linear");
  CHECK(std::string(hardening_name(Hardening::None)) == "none");
  for (const char* bad : {"", "Swift", "SWIFT", "swift ", "hollomon", "elastic", "lin", "?"}) {
    Hardening out = Hardening::Ludwik;
    INFO("name '" << bad << "'");
    CHECK_FALSE(hardening_from_name(bad, out));
    CHECK(out == Hardening::Ludwik);  // untouched
  }
}

// docs/physics.md §5 test (a), with (c) monitored on every step.
//
// Small-strain comparison, made consistent. With L = diag(0, ε̇, 0) held constant, the driver's
// deviator integrates D exactly (Ω = 0), so S follows the logarithmic strain ε = ε̇t = ln(stretch);
// but the density follows ρ/ρ0 = exp(−ε), so the linear EOS gives −p = K(1 − e^{−ε}) = K(ε − ε²/2
// + …), not Kε. The second-order term is not small against the 0.5% tolerance: at ε_HEL it is 1.1%
// of σ_yy (tension 15.92, compression 16.27 GPa vs the quoted 16.09), at 5% about 2%. So the
// reference below keeps the quoted deviatoric answer, in ε = ln(stretch), and takes the volumetric
// part as K(1 − ρ/ρ0) at the exact ρ/ρ0 = e^{−ε} (not the driver's ρ, so that the explicit density
// update is tested too). The literal Kε form is asserted only at |ε| ≤ 1e-3 (docs/physics.md §2
// test b), where its second-order error is < 0.05%.
TEST_CASE("constitutive: (a) uniaxial strain, every hardening law, tension and compression") {
  const double rate = 1e-2, dt = 1e-3;  // ε̇Δt = 1e-5
  const long steps = 5000;              // |ε| ≤ 5%
  for (Hardening h : kAllLaws) {
    const J2Material m = paper_law(h);
    INFO(name(h));
    const double eps_hel = m.sigma_y / (2.0 * m.G());
    double max_err = 0, max_err_literal = 0, max_err_literal_1e3 = 0, max_eps_p_err = 0;
    double max_asym = 0, syy_yield[2] = {0, 0};
    for (double sign : {1.0, -1.0}) {
      INFO("sign " << sign);
      MaterialPoint p;
      Consistency c;
      Mat3 L = Mat3::Zero();
      L(1, 1) = sign * rate;
      double first_yield = -1;
      for (long k = 1; k <= steps; ++k) {
        const ReturnResult r = advance(p, L, dt, m, c);
        const double eps = sign * rate * dt * double(k);
        const Mat3 sig = cauchy(p, m);
        const double syy = sig(1, 1);
        if (r.yielded && first_yield < 0) {
          first_yield = std::abs(eps);
          syy_yield[sign > 0 ? 0 : 1] = syy * kToGPa;
        }
        double ep_ref = 0;
        const double s_dev = uniaxial_strain_Syy(m, eps, &ep_ref);
        const double ref = m.K() * (1.0 - std::exp(-eps)) + s_dev;
        const double literal = m.K() * eps + s_dev;
        max_err = std::max(max_err, std::abs(syy - ref) / std::abs(ref));
        max_err_literal = std::max(max_err_literal, std::abs(syy - literal) / std::abs(literal));
        if (std::abs(eps) <= 1e-3 + 1e-12)
          max_err_literal_1e3 =
              std::max(max_err_literal_1e3, std::abs(syy - literal) / std::abs(literal));
        max_eps_p_err = std::max(max_eps_p_err, std::abs(p.eps_p - ep_ref));
        // Lateral stresses σ_xx = σ_zz, no shear.
        max_asym = std::max(
            {max_asym, std::abs(sig(0, 0) - sig(2, 2)), std::abs(sig(0, 1)), std::abs(sig(1, 2))});
      }
      check_consistency(c, h != Hardening::None);
      if (h != Hardening::None) {
        // First yield within one step after ε_HEL = σ_y/(2G).
        CHECK(first_yield > eps_hel);
        CHECK(first_yield <= eps_hel + rate * dt + 1e-12);
      }
    }
    CHECK(max_err < 5e-3);
    CHECK(max_err_literal_1e3 < 5e-3);
    CHECK(max_asym < 1e-15);
    std::ostringstream yield;
    if (h != Hardening::None)
      yield << ", sigma_yy at first yield " << syy_yield[0] << " / " << syy_yield[1] << " GPa";
    MESSAGE("(a) " << name(h) << ": max rel err sigma_yy " << max_err << " (vs literal K eps: "
                   << max_err_literal << " over 5%, " << max_err_literal_1e3
                   << " for |eps| <= 1e-3), max |eps_p - ref| " << max_eps_p_err << yield.str());
  }
}

// docs/physics.md §5 test (b), with (c) monitored on every step. Lateral D_xx = D_zz = a is solved
// each step (secant on a) so that σ_xx = σ_zz = 0 after the step. Here the small-strain answer ε =
// σ/E + ε̄p is compared directly: the finite-strain form of the driver's answer is ε = σ/(3G) − ln(1
// − σ/(3K))/3 ± ε̄p (ε = ∫D_yy dt), whose difference from it, (σ/3K)²/6, is below 1e-4 in strain up
// to 5%; it is checked too (residual in strain), as is the exact elastic slope.
TEST_CASE("constitutive: (b) uniaxial stress, every hardening law, tension and compression") {
  const double rate = 1e-2, dt = 1e-3;  // ε̇Δt = 1e-5
  const long steps = 5000;              // |ε| ≤ 5%
  for (Hardening h : kAllLaws) {
    const J2Material m = paper_law(h);
    INFO(name(h));
    double max_err = 0, max_slope_err = 0, max_lateral = 0, max_finite_residual = 0;
    double yield_stress_err = -1, max_uniaxial_flow = 0;
    for (double sign : {1.0, -1.0}) {
      INFO("sign " << sign);
      MaterialPoint p;
      Consistency c;
      double a = -m.nu * sign * rate;  // elastic guess
      double sigma_prev = 0;
      bool yielded_before = false;
      for (long k = 1; k <= steps; ++k) {
        auto sxx_after = [&](double ax) {
          Mat3 L = Mat3::Zero();
          L(0, 0) = L(2, 2) = ax;
          L(1, 1) = sign * rate;
          const ReturnResult r = j2_update(p.S, p.eps_p, L, dt, m);
          const double rho = p.rho - dt * p.rho * L.trace();
          return -pressure_linear(rho, kRho0, m.K()) + r.S(0, 0);
        };
        double a0 = a, f0 = sxx_after(a0);
        double a1 = a + 1e-3 * rate, f1 = sxx_after(a1);
        for (int it = 0; it < 30 && std::abs(f1) > 1e-13 * m.sigma_y && f1 != f0; ++it) {
          const double a2 = a1 - f1 * (a1 - a0) / (f1 - f0);
          a0 = a1;
          f0 = f1;
          a1 = a2;
          f1 = sxx_after(a1);
        }
        a = a1;
        Mat3 L = Mat3::Zero();
        L(0, 0) = L(2, 2) = a;
        L(1, 1) = sign * rate;
        const ReturnResult r = advance(p, L, dt, m, c);
        const Mat3 sig = cauchy(p, m);
        const double eps = sign * rate * dt * double(k);
        const double sigma = sig(1, 1);
        max_lateral = std::max({max_lateral, std::abs(sig(0, 0)), std::abs(sig(2, 2))});
        const double ref = uniaxial_stress_sigma(m, eps);
        max_err = std::max(max_err, std::abs(sigma - ref) / std::abs(ref));
        const double finite_eps =
            sigma / (3 * m.G()) - std::log(1 - sigma / (3 * m.K())) / 3 + sign * p.eps_p;
        max_finite_residual = std::max(max_finite_residual, std::abs(finite_eps - eps));
        if (!r.yielded && !yielded_before) {
          max_slope_err = std::max(max_slope_err, std::abs(sigma / eps / m.E - 1));
        }
        if (r.yielded && !yielded_before) {
          // Yield exactly at σ_y: the last elastic stress is below it, the first plastic one on
          // the yield surface within one elastic increment E ε̇Δt; its strain σ_y/E within
          // a step (plus the (σ/3K)²/6 small-strain difference).
          CHECK(std::abs(sigma_prev) <= m.sigma_y);
          CHECK(std::abs(sigma) >= m.sigma_y * (1 - 1e-12));
          CHECK(std::abs(sigma) - m.sigma_y <= m.E * rate * dt);
          CHECK(std::abs(std::abs(eps) - m.sigma_y / m.E) <= 2 * rate * dt);
          yield_stress_err = std::max(yield_stress_err, (std::abs(sigma) - m.sigma_y) / m.sigma_y);
        }
        if (r.yielded) {
          yielded_before = true;
          max_uniaxial_flow =
              std::max(max_uniaxial_flow, std::abs(std::abs(sigma) - flow_stress(m, p.eps_p)));
        }
        sigma_prev = sigma;
      }
      check_consistency(c, h != Hardening::None);
    }
    CHECK(max_err < 5e-3);
    CHECK(max_slope_err < 1e-3);
    CHECK(max_lateral < 1e-12 * m.sigma_y);
    CHECK(max_finite_residual < 1e-6);
    CHECK(max_uniaxial_flow < 1e-9 * m.sigma_y);  // σ = σ_f(ε̄p) on the plastic branch
    std::ostringstream yield;
    if (h != Hardening::None)
      yield << ", first-yield (sigma - sigma_y)/sigma_y " << yield_stress_err
            << ", max |sigma - sigma_f|/sigma_y " << max_uniaxial_flow / m.sigma_y;
    MESSAGE("(b) " << name(h) << ": max rel err sigma " << max_err << ", elastic slope/E - 1 "
                   << max_slope_err << yield.str() << ", max |sigma_xx| " << max_lateral
                   << ", finite-strain residual " << max_finite_residual);
  }
}

// docs/physics.md §5 test (c) on a non-proportional path with spin, unloading and reloading, larger
// steps, with and without the flow-stress cap; also the Newton residual |g| < 1e-10 σ_y of every
// return.
TEST_CASE("constitutive: (c) consistency on a non-proportional path, Newton residual") {
  const double dt = 1e-3;
  for (Hardening h : kAllLaws) {
    for (double cap : {0.0, 30.0 * kGPa}) {
      if (h == Hardening::None && cap > 0) continue;
      J2Material m = paper_law(h);
      m.sigma_max = cap;
      INFO(name(h) << " cap " << cap);
      MaterialPoint p;
      Consistency c;
      double max_g = 0, max_seq = 0;
      for (long k = 0; k < 4000; ++k) {
        const double t = k * dt, w = 2.0 * std::numbers::pi / 2.0;  // one cycle per 2 ps
        Mat3 L;
        L << 0.3 * std::sin(w * t), 1.0, 0.2, -0.5, -0.6 + std::cos(0.5 * w * t), 0.1, 0.4, 0.0,
            0.3;
        L *= 0.12;  // |L| dt ~ 1e-4
        const Mat3 trial = jaumann_trial(p.S, L, m.G(), dt);
        const double eps_p_n = p.eps_p;
        const ReturnResult r = advance(p, L, dt, m, c);
        max_seq = std::max(max_seq, equivalent(p.S));
        if (r.yielded) {
          const double g =
              equivalent(trial) - 3 * m.G() * r.d_eps_p - flow_stress(m, eps_p_n + r.d_eps_p);
          max_g = std::max(max_g, std::abs(g) / m.sigma_y);
          CHECK((r.S - (equivalent(r.S) / equivalent(trial)) * trial).norm() <
                1e-14 * equivalent(trial));  // radial
        } else {
          CHECK(r.S == trial);
        }
      }
      check_consistency(c, h != Hardening::None);
      CHECK(max_g < 1e-10);
      if (cap > 0) CHECK(max_seq <= cap * (1 + 1e-12));
      if (cap > 0 && (h == Hardening::Swift || h == Hardening::Ludwik))
        CHECK(max_seq == test::rel(cap, 1e-12));  // the path reaches the cap
      MESSAGE("(c) " << name(h) << std::string(cap > 0 ? " capped" : "") << ": " << c.plastic_steps
                     << " plastic steps, max |sigma_eq - sigma_f|/sigma_y " << c.max_err
                     << ", max |g|/sigma_y " << max_g << ", final eps_p " << p.eps_p
                     << ", max sigma_eq [GPa] " << max_seq * kToGPa);
    }
  }
}

TEST_CASE("constitutive: return map converges over decades of eps_p and overstress") {
  Mat3 dir;
  dir << 0.5, 0.3, -0.1, 0.3, -0.2, 0.2, -0.1, 0.2, -0.3;
  dir = deviator(dir);
  dir /= equivalent(dir);
  for (Hardening h : {Hardening::Swift, Hardening::Ludwik, Hardening::Linear}) {
    for (double cap : {0.0, 30.0 * kGPa}) {
      J2Material m = paper_law(h);
      m.sigma_max = cap;
      INFO(name(h) << " cap " << cap);
      double max_g = 0;
      long n = 0;
      std::vector<double> eps_list = {0.0};
      for (int e = -30; e <= 0; ++e) eps_list.push_back(std::pow(10.0, 0.5 * e));
      for (double e : eps_list) {
        // Relative overstress 10^-11.9 … 10^1.1; below ≈ 1e-10 the trial state is accepted at
        // Δε̄p = 0 already (|g(0)| < 1e-10 σ_y).
        for (int o = -24; o <= 2; ++o) {
          const double over = std::pow(10.0, 0.5 * o + 0.1);
          const Mat3 trial = (flow_stress(m, e) * (1 + over)) * dir;
          const ReturnResult r = j2_return_map(trial, e, m);
          REQUIRE(r.yielded);
          CHECK(r.d_eps_p >= 0);
          const double g =
              equivalent(trial) - 3 * m.G() * r.d_eps_p - flow_stress(m, e + r.d_eps_p);
          max_g = std::max(max_g, std::abs(g) / m.sigma_y);
          ++n;
        }
      }
      CHECK(max_g < 1e-10);
      MESSAGE("return map " << name(h) << std::string(cap > 0 ? " capped" : "") << ": " << n
                            << " cases, max |g|/sigma_y " << max_g);
    }
  }
  // Elastic states and Hardening::None are returned unchanged.
  const J2Material sw = saitoh2010();
  const ReturnResult el = j2_return_map(0.999 * sw.sigma_y * dir, 0.0, sw);
  CHECK_FALSE(el.yielded);
  CHECK(el.d_eps_p == 0.0);
  CHECK(el.S == 0.999 * sw.sigma_y * dir);
  const J2Material none = paper_law(Hardening::None);
  const ReturnResult big = j2_return_map(100.0 * none.sigma_y * dir, 0.0, none);
  CHECK_FALSE(big.yielded);
  CHECK(big.S == 100.0 * none.sigma_y * dir);
  // Linear closed form Δε̄p = (σ̄* − σ_f)/(3G + H).
  const J2Material lin = paper_law(Hardening::Linear);
  const ReturnResult rl = j2_return_map(2.0 * lin.sigma_y * dir, 0.01, lin);
  CHECK(rl.d_eps_p ==
        test::rel((2.0 * lin.sigma_y - flow_stress(lin, 0.01)) / (3 * lin.G() + lin.H), 1e-5)
            .epsilon(1e-13));
  // j2_update is jaumann_trial followed by j2_return_map.
  Mat3 L;
  L << 0.1, 0.3, -0.2, 0.0, -0.4, 0.2, 0.5, 0.1, 0.2;
  const Mat3 S0 = 0.9 * sw.sigma_y * dir;
  const ReturnResult u = j2_update(S0, 0.02, L, 0.05, sw);
  const ReturnResult v = j2_return_map(jaumann_trial(S0, L, sw.G(), 0.05), 0.02, sw);
  CHECK(u.S == v.S);
  CHECK(u.d_eps_p == v.d_eps_p);
  CHECK(u.yielded == v.yielded);
}

TEST_CASE(
    "constitutive: Jaumann rate, deviatoric trace and rigid rotation (docs/physics.md §2 test c)") {
  const J2Material m = saitoh2010();
  Mat3 S0;
  S0 << 0.20, 0.15, -0.05, 0.15, -0.35, 0.10, -0.05, 0.10, 0.15;  // traceless, symmetric
  S0 *= 0.5 * m.sigma_y / equivalent(S0);                         // elastic: σ̄ = σ_y/2

  // Pure strain rate: the 3D trace is removed (not PySPH's 2D one) and S stays symmetric.
  Mat3 Ls;
  Ls << 0.3, 0.1, 0.0, 0.2, -0.1, 0.05, 0.0, 0.15, 0.4;
  const Mat3 dS = jaumann_trial(Mat3::Zero(), Ls, m.G(), 1.0);
  CHECK(std::abs(dS.trace()) < 1e-15);
  CHECK((dS - dS.transpose()).norm() < 1e-15);
  CHECK((dS - 2 * m.G() * deviator(0.5 * (Ls + Ls.transpose()))).norm() < 1e-15);

  // Rigid rotation about z: L = [[0,−ω,0],[ω,0,0],[0,0,0]].
  const double omega = 1.0;
  Mat3 L = Mat3::Zero();
  L(0, 1) = -omega;
  L(1, 0) = omega;
  // Von Mises unchanged to first order in ω dt: the change is exactly (3/4)|ΩS − SΩ|² dt²/σ̄ + ….
  const Mat3 C = L * S0 - S0 * L;
  const double s0 = equivalent(S0);
  double change[2];
  int i = 0;
  for (double theta : {1e-3, 5e-4}) {
    const Mat3 St = jaumann_trial(S0, L, m.G(), theta / omega);
    change[i] = equivalent(St) - s0;
    CHECK(std::abs(change[i]) <= 2 * theta * theta * s0);
    CHECK(change[i] == test::rel(0.75 * C.squaredNorm() * theta * theta / s0, 1e-3));
    CHECK(std::abs(St.trace()) < 1e-15);
    ++i;
  }
  CHECK(change[0] / change[1] == test::rel(4.0, 1e-3));  // quadratic in dt

  // 90° in explicit steps: S(t) = Q S(0) Qᵀ. Forward Euler grows the 2ω mode by ≈ exp(π ω dt)
  // over the quarter turn, so ω dt = 7.9e-5 leaves ≈ 2.5e-4 relative.
  const long steps = 20000;
  const double dt = 0.5 * std::numbers::pi / omega / double(steps);
  MaterialPoint p;
  p.S = S0;
  Consistency c;
  for (long k = 0; k < steps; ++k) advance(p, L, dt, m, c);
  Mat3 Q;
  Q << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Mat3 expected = Q * S0 * Q.transpose();
  const double err = (p.S - expected).norm() / S0.norm();
  CHECK(err < 1e-3);
  CHECK(c.plastic_steps == 0);
  CHECK(p.rho == kRho0);  // tr D = 0
  CHECK(std::abs(equivalent(p.S) / s0 - 1) < 1e-3);
  MESSAGE("Jaumann 90 deg rotation (" << steps << " steps, omega dt " << omega * dt << "): rel err "
                                      << err << "; vM change at omega dt 1e-3: " << change[0] / s0
                                      << " relative");
}
