#include "engine/sph/sph_setup.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/units.hpp"

namespace mdsph::sph {

namespace {

// The advice after a failed time-step check. `material` is the limit of the material alone,
// cfl h / c_L (the particle at rest, no force): when dt is within it, the velocity or the
// acceleration of the particle made the limit small, which means the state had already blown up,
// and a dt computed from that state is no cure.
std::string advice(double dt, double limit, double material) {
  std::ostringstream os;
  if (dt > material) {
    os << "; use dt <= " << material
       << " ps (cfl h/c_L of the material at rest; large velocities or forces lower it further)";
    return os.str();
  }
  os << "; dt is within the limit of the material at rest (cfl h/c_L = " << material
     << " ps), so this particle's velocity or acceleration had already grown out of bounds: the "
        "state blew up before this step, and a time step of "
     << limit
     << " ps, computed from it, would not cure it. Look for the cause in the steps before (the "
        "drive, the material, overlapping particles; the first output frames)";
  return os.str();
}

}  // namespace

void check_time_step(const Scene& scene, double h, double cfl, bool with_forces,
                     const std::string& engine) {
  const auto& ps = scene.particles;
  const double cL = scene.sph.cL;
  double limit = 1e300;
  std::size_t who = 0;
  std::string why;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind()[i] != 1) continue;
    const double v = ps.v()[i].norm();
    const double dt_c = cfl * h / (cL + v);
    if (dt_c < limit) {
      limit = dt_c, who = i;
      std::ostringstream os;
      os << "cfl h/(c_L + |v|) with h = " << h << " Å, c_L = " << cL << " Å/ps, |v| = " << v
         << " Å/ps";
      why = os.str();
    }
    if (with_forces) {
      const double a = units::kFtm2v * ps.f()[i].norm() / ps.m()[i];
      const double dt_a = a > 0 ? 0.25 * std::sqrt(h / a) : 1e300;
      if (dt_a < limit) {
        limit = dt_a, who = i;
        std::ostringstream os;
        os << "0.25 sqrt(h/|a|) with h = " << h << " Å, |a| = " << a << " Å/ps²";
        why = os.str();
      }
    }
  }
  if (scene.dt <= limit) return;
  std::ostringstream os;
  os << "time step " << scene.dt << " ps exceeds the SPH limit " << limit << " ps = " << why
     << advice(scene.dt, limit, cfl * h / cL);
  throw NumericalError(engine, scene.step, ps.id()[who], os.str());
}

void check_time_step(const Scene& scene, const std::vector<double>& h_of,
                     const std::vector<int>* stride, double cfl, bool with_forces,
                     const std::string& engine) {
  const auto& ps = scene.particles;
  const double cL = scene.sph.cL;
  double limit = 1e300;  // the largest dt (ps) every particle allows
  std::size_t who = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind()[i] != 1) continue;
    const double s = stride ? double((*stride)[i]) : 1.0;
    const double h = h_of[i];
    double dt_i = cfl * h / (cL + ps.v()[i].norm());
    if (with_forces) {
      const double a = units::kFtm2v * ps.f()[i].norm() / (ps.m()[i] * s);
      if (a > 0) dt_i = std::min(dt_i, 0.25 * std::sqrt(h / a));
    }
    if (dt_i / s < limit) limit = dt_i / s, who = i;
  }
  if (scene.dt <= limit) return;
  const std::size_t i = who;
  const double s = stride ? double((*stride)[i]) : 1.0;
  const double a = units::kFtm2v * ps.f()[i].norm() / (ps.m()[i] * s);
  std::ostringstream os;
  os << "time step " << scene.dt << " ps";
  if (stride) os << " x stride " << (*stride)[i] << " = " << scene.dt * s << " ps";
  os << " exceeds the SPH limit of this particle, min(cfl h/(c_L + |v|), 0.25 sqrt(h/|a|)) = "
     << limit * s << " ps with h = " << h_of[i] << " Å, c_L = " << cL
     << " Å/ps, |v| = " << ps.v()[i].norm() << " Å/ps";
  if (with_forces) os << ", |a| = " << a << " Å/ps²";
  const double material = cfl * h_of[i] / cL;
  if (stride && scene.dt * s > material)
    os << "; lower dt or TLSPH{mts_cfl}";
  else
    os << advice(scene.dt * s, limit * s, material);
  throw NumericalError(engine, scene.step, ps.id()[i], os.str());
}

void require_uniform_resolution(const Scene& scene, const std::string& engine) {
  const auto& ps = scene.particles;
  if (!ps.has("smoothing_length")) return;
  const auto& h = ps.get<double>("smoothing_length");
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind()[i] == 1 && h[i] != 0.0 && h[i] != scene.sph.h) {
      std::ostringstream os;
      os << engine << ": particle id " << ps.id()[i] << " has its own smoothing length " << h[i]
         << " Å (graded resolution) but the sph{} h is " << scene.sph.h
         << " Å; graded SPH levels work with TLSPH only (sph_solid{ formulation = \"total\" })";
      throw ConfigError(os.str());
    }
}

void require_sph_pairs(const Scene& scene, const std::string& engine) {
  if (!scene.neighbors.has_sph_pairs())
    throw ConfigError(engine +
                      " needs the SPH-SPH pairs of the neighbour list, which "
                      "CellBinner{sph_pairs = false} leaves out; remove that setting");
}

void TimeStepGuard::add_params(ParamSchema& schema) {
  schema.push_back(p_real("cfl", 0.3, 0.01, 1.0, "", "Courant factor of the time-step guard"));
  schema.push_back(
      p_int("check_every", 10, 0, {}, "steps", "time-step guard period (0 = only at setup)"));
}

TimeStepGuard::TimeStepGuard(const ParamTable& p)
    : cfl(p.get_real("cfl")), every(p.get_int("check_every")) {}

void TimeStepGuard::at_setup(const Scene& scene, double h, const std::string& engine) const {
  check_time_step(scene, h, cfl, false, engine);
}

void TimeStepGuard::after_forces(const Scene& scene, double h, const std::string& engine) const {
  if (every > 0 && !scene.initial_pass && scene.step % every == 0)
    check_time_step(scene, h, cfl, true, engine);
}

}  // namespace mdsph::sph
