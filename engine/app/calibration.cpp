#include "engine/app/calibration.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/core/input_file.hpp"
#include "engine/material/presets.hpp"

namespace mdsph::calibration {

namespace {

std::string strip_unit(const std::string& name) {
  const auto b = name.find('[');
  return b == std::string::npos ? name : name.substr(0, b);
}

// Minimise f over (a, b) by Nelder-Mead from `start` with initial steps `step`.
template <class Fn>
std::array<double, 2> nelder_mead(Fn f, std::array<double, 2> start, std::array<double, 2> step) {
  std::array<std::array<double, 2>, 3> p = {start, start, start};
  p[1][0] += step[0];
  p[2][1] += step[1];
  std::array<double, 3> v = {f(p[0]), f(p[1]), f(p[2])};
  for (int it = 0; it < 2000; ++it) {
    std::array<int, 3> o = {0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int x, int y) { return v[x] < v[y]; });
    const auto best = p[o[0]], mid = p[o[1]], worst = p[o[2]];
    if (std::abs(v[o[2]] - v[o[0]]) <= 1e-14 * (std::abs(v[o[0]]) + 1e-30) &&
        std::abs(worst[0] - best[0]) + std::abs(worst[1] - best[1]) < 1e-12)
      break;
    const std::array<double, 2> c = {0.5 * (best[0] + mid[0]), 0.5 * (best[1] + mid[1])};
    auto along = [&](double t) {
      return std::array<double, 2>{c[0] + t * (worst[0] - c[0]), c[1] + t * (worst[1] - c[1])};
    };
    const auto r = along(-1.0);
    const double fr = f(r);
    if (fr < v[o[0]]) {
      const auto e = along(-2.0);
      const double fe = f(e);
      if (fe < fr)
        p[o[2]] = e, v[o[2]] = fe;
      else
        p[o[2]] = r, v[o[2]] = fr;
    } else if (fr < v[o[1]]) {
      p[o[2]] = r, v[o[2]] = fr;
    } else {
      const auto k = along(fr < v[o[2]] ? -0.5 : 0.5);
      const double fk = f(k);
      if (fk < std::min(fr, v[o[2]])) {
        p[o[2]] = k, v[o[2]] = fk;
      } else {  // shrink towards the best point
        for (int q : {o[1], o[2]}) {
          p[q] = {0.5 * (p[q][0] + best[0]), 0.5 * (p[q][1] + best[1])};
          v[q] = f(p[q]);
        }
      }
    }
  }
  const int b = int(std::min_element(v.begin(), v.end()) - v.begin());
  return p[b];
}

}  // namespace

Curve read_history(const std::string& path, const std::string& prefix) {
  if (input_file_kind(path) != "missing") require_regular_file(path, "calibrate: the history");
  std::ifstream in(path);
  if (!in) throw ConfigError("calibrate: cannot open '" + path + "'");
  return read_history(in, path, prefix);
}

Curve read_history(std::istream& in, const std::string& path, const std::string& prefix) {
  std::string line;
  if (!std::getline(in, line)) throw ConfigError("calibrate: '" + path + "' is empty");
  std::map<std::string, std::size_t> col;
  std::vector<std::string> names;  // header name of each column
  {
    std::stringstream ss(line);
    std::string name;
    for (std::size_t k = 0; std::getline(ss, name, ','); ++k)
      col[strip_unit(name)] = k, names.push_back(name);
  }
  const std::array<std::string, 5> need = {"strain_yy", "strain_xx", prefix + "_yy", prefix + "_xx",
                                           prefix + "_zz"};
  for (const auto& n : need)
    if (!col.count(n))
      throw ConfigError("calibrate: '" + path + "' has no column '" + n +
                        "' (expected the history of scenes/tension_md.lua: strain_yy, strain_xx, " +
                        prefix + "_yy, " + prefix + "_xx, " + prefix + "_zz)");
  Curve c;
  std::size_t row = 1;
  auto blank = [](const std::string& s) {
    return std::all_of(s.begin(), s.end(),
                       [](char ch) { return std::isspace(static_cast<unsigned char>(ch)); });
  };
  while (std::getline(in, line)) {
    ++row;
    if (blank(line)) continue;
    const std::string where = "calibrate: " + path + ":" + std::to_string(row) + ": ";
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      // A finite number, with nothing but blanks after it: NaN, inf and "1.5x" are refused (a
      // NaN row would go through the fit into the material file as nu = nan).
      char* end = nullptr;
      const double d = std::strtod(cell.c_str(), &end);
      const bool number = end != cell.c_str() && blank(std::string(end));
      if (!number || !std::isfinite(d)) {
        const std::size_t k = v.size();
        throw ConfigError(where + "column " + std::to_string(k + 1) +
                          (k < names.size() ? " (" + names[k] + ")" : std::string()) + ": '" +
                          cell + "' is not a finite number");
      }
      v.push_back(d);
    }
    if (v.size() > names.size())
      throw ConfigError(where + "long row: " + std::to_string(v.size()) +
                        " values, the header has " + std::to_string(names.size()) + " columns");
    auto at = [&](const std::string& n) {
      if (col.at(n) >= v.size())
        throw ConfigError(where + "short row: " + std::to_string(v.size()) +
                          " values, no column '" + n + "' (column " +
                          std::to_string(col.at(n) + 1) + ")");
      return v[col.at(n)];
    };
    c.eps.push_back(at("strain_yy"));
    c.eps_lat.push_back(at("strain_xx"));
    c.syy.push_back(at(prefix + "_yy"));
    c.sxx.push_back(at(prefix + "_xx"));
    c.szz.push_back(at(prefix + "_zz"));
  }
  return c;
}

Fit fit(const Curve& c, const Options& o) {
  if (o.mode != "uniaxial_strain" && o.mode != "uniaxial_stress")
    throw ConfigError("calibrate: mode must be uniaxial_strain or uniaxial_stress, got '" + o.mode +
                      "'");
  if (o.convention != "paper" && o.convention != "consistent")
    throw ConfigError("calibrate: convention must be paper or consistent, got '" + o.convention +
                      "'");
  if (o.hardening != "swift" && o.hardening != "ludwik" && o.hardening != "linear")
    throw ConfigError("calibrate: hardening must be swift, ludwik or linear, got '" + o.hardening +
                      "'");
  const std::size_t n = c.eps.size();
  std::size_t k1 = 0;  // first point under strain
  while (k1 < n && !(c.eps[k1] > 0)) ++k1;
  if (n < k1 + 10) throw ConfigError("calibrate: the curve needs at least 10 strained points");
  Fit f;
  f.mode = o.mode;
  f.hardening = o.hardening;
  f.convention = o.convention;
  // The 3D reading of a uniaxial-strain curve (Options::convention = consistent).
  const bool consistent = o.convention == "consistent" && o.mode == "uniaxial_strain";
  // Yield: the first drop of sigma_yy; otherwise the last point before the tangent falls 10 %
  // below the initial slope.
  std::size_t ky = 0;
  for (std::size_t k = k1; k + 1 < n && c.eps[k] <= o.max_strain; ++k)
    if (c.syy[k + 1] < c.syy[k] && c.syy[k] > 0) {
      ky = k, f.dropped = true;
      break;
    }
  if (!f.dropped) {
    const double s0 = (c.syy[k1 + 1] - c.syy[k1]) / (c.eps[k1 + 1] - c.eps[k1]);
    for (std::size_t k = k1 + 1; k + 1 < n; ++k) {
      const double s = (c.syy[k + 1] - c.syy[k]) / (c.eps[k + 1] - c.eps[k]);
      if (s < 0.9 * s0) {
        ky = k;
        break;
      }
    }
  }
  if (ky <= k1) throw ConfigError("calibrate: the curve does not yield before max_strain");
  if (!f.dropped) {
    // A curve that yields leaves its initial slope at a kink (J2: the tangent jumps from E to
    // the hardening tangent within a step or two). An elastic branch that only bends, like the
    // LJ curve before its drop, crosses 0.9 of the initial slope gradually: then the curve was
    // cut before it yields, and the kink found would put sigma_y at about half its true value.
    // Test: the secant over the last fifth of the elastic branch keeps 95 % of the initial slope.
    const double s0 = (c.syy[k1 + 1] - c.syy[k1]) / (c.eps[k1 + 1] - c.eps[k1]);
    const std::size_t k_lo = k1 + (ky - k1) * 4 / 5;
    if (k_lo < ky) {
      const double s_end = (c.syy[ky] - c.syy[k_lo]) / (c.eps[ky] - c.eps[k_lo]);
      if (!(s_end >= 0.95 * s0)) {
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "calibrate: sigma_yy neither drops nor leaves its initial slope at a kink: "
                      "the slope falls gradually, from %.4g GPa at the start to %.4g GPa before "
                      "strain %.5f (sigma_yy = %.4g GPa). The curve looks cut before yield (it "
                      "ends at strain %.5f, sigma_yy = %.4g GPa); run the tension test further "
                      "(scenes/tension_md.lua --set strain=...).",
                      s0, s_end, c.eps[ky], c.syy[ky], c.eps[n - 1], c.syy[n - 1]);
        throw ConfigError(buf);
      }
    }
  }
  f.yield_index = ky;
  f.eps_y = c.eps[ky];
  f.sigma_y = c.syy[ky];
  f.E = f.sigma_y / f.eps_y;
  // Poisson ratio over the first tenth of the elastic branch.
  const std::size_t k_nu = std::max(k1, k1 + (ky - k1) / 10);
  double nu = 0;
  for (std::size_t k = k1; k <= k_nu; ++k)
    nu += o.mode == "uniaxial_strain" ? c.sxx[k] / (c.sxx[k] + c.syy[k]) : -c.eps_lat[k] / c.eps[k];
  f.nu = nu / double(k_nu - k1 + 1);

  double G = 0;
  if (consistent) {
    const double M = c.syy[ky] / f.eps_y, lambda = 0.5 * (c.sxx[ky] + c.szz[ky]) / f.eps_y;
    G = 0.5 * (M - lambda);
    if (!(G > 0)) throw ConfigError("calibrate: sigma_yy <= sigma_xx at yield: no shear modulus");
    const double K = lambda + 2.0 * G / 3.0;
    f.E = 9.0 * K * G / (3.0 * K + G);
    f.nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
    f.sigma_y = c.syy[ky] - 0.5 * (c.sxx[ky] + c.szz[ky]);
  }

  // Hardening points: after yield, up to max_strain, with positive plastic strain.
  std::vector<double> ep, sg;
  for (std::size_t k = ky + 1; k < n && c.eps[k] <= o.max_strain; ++k) {
    const double q = consistent ? c.syy[k] - 0.5 * (c.sxx[k] + c.szz[k]) : c.syy[k];
    const double e = consistent ? 2.0 / 3.0 * c.eps[k] - q / (3.0 * G) : c.eps[k] - q / f.E;
    if (e > 0) ep.push_back(e), sg.push_back(q);
  }
  f.points = ep.size();
  if (ep.size() < 3)
    throw ConfigError("calibrate: fewer than 3 points after yield below max_strain = " +
                      std::to_string(o.max_strain));
  const double sy = f.sigma_y;
  auto misfit = [&](auto flow) {
    double s = 0;
    for (std::size_t k = 0; k < ep.size(); ++k) {
      const double d = flow(ep[k]) - sg[k];
      s += d * d;
    }
    return s;
  };
  if (o.hardening == "linear") {
    double num = 0, den = 0;
    for (std::size_t k = 0; k < ep.size(); ++k) num += ep[k] * (sg[k] - sy), den += ep[k] * ep[k];
    f.H = num / den;
    f.rms = std::sqrt(misfit([&](double e) { return sy + f.H * e; }) / double(ep.size()));
    return f;
  }
  if (o.hardening == "ludwik") {
    // For a given n the best F is linear least squares; golden-section search over n.
    auto best_F = [&](double nn) {
      double num = 0, den = 0;
      for (std::size_t k = 0; k < ep.size(); ++k) {
        const double p = std::pow(ep[k], nn);
        num += p * (sg[k] - sy), den += p * p;
      }
      return num / den;
    };
    auto cost = [&](double nn) {
      const double F = best_F(nn);
      return misfit([&](double e) { return sy + F * std::pow(e, nn); });
    };
    double a = 0.01, b = 1.0;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = cost(x1), f2 = cost(x2);
    for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
      if (f1 < f2)
        b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = cost(x1);
      else
        a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = cost(x2);
    }
    f.n = 0.5 * (a + b);
    f.F = best_F(f.n);
    f.rms = std::sqrt(cost(f.n) / double(ep.size()));
    return f;
  }
  // Swift, continuous at yield: sigma_f = F (eps0 + eps_p)^n with eps0 = (sigma_y / F)^(1/n).
  auto swift = [&](double nn, double F) {
    const double eps0 = std::pow(sy / F, 1.0 / nn);
    return misfit([&](double e) { return F * std::pow(eps0 + e, nn); });
  };
  auto cost = [&](const std::array<double, 2>& q) {    // q = (n, log(F / sigma_y - 1))
    if (!(q[0] > 0.005 && q[0] <= 1.0)) return 1e300;  // SPHStress takes n in (0, 1]
    return swift(q[0], sy * (1.0 + std::exp(q[1])));
  };
  std::array<double, 2> start = {0.3, 1.0};
  double best = 1e300;
  for (double nn = 0.05; nn < 1.001; nn += 0.05)
    for (double lf = -3.0; lf < 5.01; lf += 0.25)
      if (const double v = cost({nn, lf}); v < best) best = v, start = {nn, lf};
  const auto q = nelder_mead(cost, start, {0.02, 0.1});
  f.n = q[0];
  f.F = sy * (1.0 + std::exp(q[1]));
  f.rms = std::sqrt(cost(q) / double(ep.size()));
  return f;
}

std::string table(const Fit& f) {
  const material::MaterialPreset& t1 = material::kSaitoh2010;  // the paper's column
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "Table 1: SPH material constants from the %s tension curve (%s hardening, %s "
                "convention)\n"
                "| quantity                      | symbol   | this fit   | paper (Table 1) |\n"
                "|-------------------------------|----------|------------|-----------------|\n"
                "| Young's modulus               | E (GPa)  | %10.2f | %-15g |\n"
                "| Poisson's ratio               | nu       | %10.4f | %-15g |\n"
                "| yield stress                  | s_y (GPa)| %10.3f | %-15g |\n",
                f.mode.c_str(), f.hardening.c_str(), f.convention.c_str(), f.E, t1.E_GPa, f.nu,
                t1.nu, f.sigma_y, t1.sigma_y_GPa);
  std::string out = buf;
  if (f.hardening == "linear") {
    std::snprintf(buf, sizeof buf,
                  "| hardening modulus             | H (GPa)  | %10.2f | -               |\n", f.H);
  } else {
    std::snprintf(buf, sizeof buf,
                  "| n-value (hardening exponent)  | n        | %10.4f | %-15g |\n"
                  "| F-value (plastic coefficient) | F (GPa)  | %10.2f | %-15g |\n",
                  f.n, t1.n, f.F, t1.F_GPa);
  }
  out += buf;
  std::snprintf(buf, sizeof buf,
                "yield at strain %.5f (%s); hardening fitted to %zu points, rms misfit %.3f GPa\n",
                f.eps_y, f.dropped ? "first drop of sigma_yy" : "end of the initial slope",
                f.points, f.rms);
  return out + buf;
}

std::string material_lua(const Fit& f, const std::string& source) {
  char buf[4096];
  std::string hard;
  if (f.hardening == "linear")
    std::snprintf(buf, sizeof buf, "hardening = \"linear\", H = %.6g * units.GPa", f.H);
  else
    std::snprintf(buf, sizeof buf, "hardening = \"%s\", n = %.6g, F = %.6g * units.GPa",
                  f.hardening.c_str(), f.n, f.F);
  hard = buf;
  std::snprintf(
      buf, sizeof buf,
      "-- SPH J2 material fitted by `mdsph calibrate` to %s\n"
      "-- (%s curve, %s convention; yield at strain %.5f; rms misfit of the hardening fit "
      "%.3f GPa).\n"
      "-- Load it in a scene with: local m = load_material(\"this file\"); SPHStress(m)\n"
      "-- (mdsph run ... --lua-path THIS_FOLDER unless it lies in the scene's folder)\n"
      "return { E = %.6g * units.GPa, nu = %.6g, sigma_y = %.6g * units.GPa,\n"
      "         %s }\n",
      source.c_str(), f.mode.c_str(), f.convention.c_str(), f.eps_y, f.rms, f.E, f.nu, f.sigma_y,
      hard.c_str());
  return buf;
}

}  // namespace mdsph::calibration
