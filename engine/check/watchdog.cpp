#include "engine/check/watchdog.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/core/registry.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/units.hpp"
#include "engine/io/output_folder.hpp"
#include "engine/io/vtk_writer.hpp"
#include "engine/neighbor/thread_range.hpp"

namespace mdsph {

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(Sym6) == 6 * sizeof(double) &&
                  sizeof(Mat3) == 9 * sizeof(double),
              "the checks read tensor fields as flat arrays of doubles");

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
// The length max_displacement multiplies when the neighbour-list skin is 0 (Å).
constexpr double kSkinZeroScale = 1.0;

// x - x is 0 for a finite x and NaN otherwise, and a sum with a NaN term is NaN: one pass with
// eight independent sums (vectorised), no branch per value.
bool finite_run(const double* p, std::size_t n) {
  double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (int k = 0; k < 8; ++k) acc[k] += p[i + k] - p[i + k];
  double s = 0;
  for (; i < n; ++i) s += p[i] - p[i];
  for (double a : acc) s += a;
  return s == 0.0;
}

// Threads for a loop over n particles: one below 20,000 (waking the others would cost more
// than the loop), else all.
int threads(std::size_t n) {
  return n < 20000 ? 1 : omp_get_max_threads();
}

// Every value finite; large arrays in chunks over the threads.
bool all_finite(const double* p, std::size_t n) {
  constexpr std::size_t kChunk = 1 << 14;
  if (n <= 4 * kChunk) return finite_run(p, n);
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  return parallel_reduce(
             chunks, omp_get_max_threads(), 1,
             [&](std::size_t c) {
               const std::size_t b = c * kChunk;
               return finite_run(p + b, std::min(n, b + kChunk) - b) ? 1 : 0;
             },
             [](int a, int b) { return a & b; }) == 1;
}

std::string label(const std::string& name, const std::string& origin) {
  return origin.empty() ? name : name + " (" + origin + ")";
}

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

std::string fmt(const double* v, int n) {
  std::string s = "(";
  for (int c = 0; c < n; ++c) s += (c ? ", " : "") + fmt(v[c]);
  return s + ")";
}

}  // namespace

ParamSchema Watchdog::schema() {
  return {
      p_bool("enabled", true, "false: no checks at all"),
      p_real("max_displacement", 1.0, 0.0, {}, "",
             "largest displacement of a particle in one step, as a fraction of the "
             "neighbour-list skin (CellBinner{skin}; 1 Å without a CellBinner or with skin = 0, "
             "whose list is rebuilt at every step in which anything moved; the minimum image "
             "along periodic axes); 0 = off"),
      p_bool("box", true, "stop when a particle leaves the box along a non-periodic axis"),
      p_real("box_margin", 0.0, 0.0, {}, "Å", "distance outside the box tolerated by `box`"),
      p_real("density_min", 0.5, 0.0, {}, "",
             "smallest SPH density ratio rho/rho0 (field density; SPH particles only); 0 = off"),
      p_real("density_max", 2.0, 1.0, {}, "",
             "largest SPH density ratio rho/rho0; a huge value switches it off"),
      p_real("energy_jump", 0.01, 0.0, {}, "",
             "largest rise of the total energy K + U between two steps on which the potential "
             "energy is computed (History/VTKWriter rows), as a fraction of K + abs(U) at the "
             "first; only in scenes where no engine does work and an engine provides "
             "potential_energy; 0 = off"),
      p_bool("vtu", true, "write the state at detection to watchdog_stepNNNNNN.vtu"),
  };
}

Watchdog::Watchdog(const ParamTable& p)
    : Engine(p),
      enabled_(p.get_bool("enabled")),
      box_(p.get_bool("box")),
      vtu_(p.get_bool("vtu")),
      max_displacement_(p.get_real("max_displacement")),
      box_margin_(p.get_real("box_margin")),
      density_min_(p.get_real("density_min")),
      density_max_(p.get_real("density_max")),
      energy_jump_(p.get_real("energy_jump")) {}

void Watchdog::declare(FieldAccess& access) const {
  // Reads only what the scene writes anyway: no optional read, so no provided field (atom
  // stress, potential energy) is computed for the watchdog's sake, and no read of `force`,
  // which a list without force engines never writes (the checks look at it, a core field,
  // whatever its writers).
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("group");
  if (enabled_ && vtu_) access.writes_file("watchdog_stepNNNNNN.vtu");
}

void Watchdog::setup(Scene& scene) {
  auto& ps = scene.particles;
  checked_.clear();
  movers_.clear();
  previous_ = ps.x();
  previous_step_ = scene.step;
  have_energy_ = false;
  energy_on_ = false;
  if (!enabled_) return;

  auto add = [&](const std::string& name) {
    ps.visit(name, [&](const auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Vec3> ||
                    std::is_same_v<T, Sym6> || std::is_same_v<T, Mat3>) {
        constexpr int k = int(sizeof(T) / sizeof(double));
        const auto* field = &v;
        checked_.push_back({name,
                            [field] {
                              return std::pair<const double*, std::size_t>(
                                  reinterpret_cast<const double*>(field->data()),
                                  field->size() * std::size_t(k));
                            },
                            k});
      }
    });
  };
  // The order of one step: positions (drift), then densities and stresses, forces, velocities.
  add("position");
  for (const auto& f : field_catalogue())
    if ((f.name == "density" || f.unit == "eV/Å³") && ps.has(f.name)) add(f.name);
  add("force");
  add("velocity");

  // The engines that move particles: integrators, placers of groups, and drivers that write
  // positions (BoxDeform's remap); not CellBinner, whose writes only wrap them into the box.
  for (const auto& e : engines_) {
    const FieldAccess& a = e.access;
    if (std::find(a.writes().begin(), a.writes().end(), "position") == a.writes().end()) continue;
    if (!a.integrates() && a.placed_groups().empty() && !a.works()) continue;
    Mover m{{e.name, e.origin}};
    for (const auto& g : a.placed_groups()) m.placed |= scene.find_group(g);
    m.integrates = a.integrates();
    if (m.integrates)
      for (const auto& g : a.held_groups()) m.held |= scene.find_group(g);
    movers_.push_back(std::move(m));
  }

  bool works = false;
  for (const auto& e : engines_) works = works || e.access.works();
  energy_on_ = energy_jump_ > 0 && !works && ps.has("potential_energy");
  pe_due_ = energy_on_ ? scene.demand_flag("potential_energy") : nullptr;
}

void Watchdog::reordered(Scene&, const std::vector<std::int32_t>& new_index_of_old) {
  if (previous_.size() != new_index_of_old.size()) return;
  moved_.resize(previous_.size());
  for (std::size_t i = 0; i < previous_.size(); ++i)
    moved_[std::size_t(new_index_of_old[i])] = previous_[i];
  previous_.swap(moved_);
}

std::string Watchdog::group_names(const Scene& scene, std::size_t i) const {
  const std::uint32_t g = scene.particles.group()[i];
  std::string s;
  for (std::size_t k = 0; k < scene.group_names.size() && k < 32; ++k)
    if (g & (1u << k)) s += (s.empty() ? "" : ", ") + scene.group_names[k];
  return s.empty() ? "none" : s;
}

// The engines that moved particle i this step: the integrators that do not hold its groups,
// the engines that place one of its groups, and any other engine that writes positions
// (BoxDeform's remap).
Watchdog::Culprits Watchdog::movers(const Scene& scene, std::size_t i) const {
  Culprits who;
  if (scene.initial_pass) return who;
  const std::uint32_t g = scene.particles.group()[i];
  for (const auto& m : movers_) {
    const bool moves = m.placed ? (g & m.placed) != 0 : m.integrates ? (g & m.held) == 0 : true;
    if (moves) who.push_back(m.engine);
  }
  return who;
}

Watchdog::Culprits Watchdog::writers(const std::string& field) const {
  Culprits who;
  for (const auto& e : engines_) {
    const auto& w = e.access.writes();
    const auto& p = e.access.provides();
    if (std::find(w.begin(), w.end(), field) != w.end() ||
        std::find(p.begin(), p.end(), field) != p.end())
      who.emplace_back(e.name, e.origin);
  }
  return who;
}

void Watchdog::trip(Scene& scene, std::size_t i, const Culprits& culprits,
                    const std::string& what) {
  const auto& ps = scene.particles;
  std::string slot, from;  // the engines' names for the error's engine slot, and with lines
  for (const auto& [engine, origin] : culprits) {
    slot += (slot.empty() ? "" : "/") + engine;
    from += (from.empty() ? "" : ", ") + label(engine, origin);
  }
  if (culprits.empty()) slot = "scene", from = "the scene (its initial state)";
  std::ostringstream msg;
  msg << "watchdog: " << what << "; " << (ps.kind()[i] == int(Kind::SPH) ? "SPH" : "MD")
      << " particle id " << ps.id()[i] << " (groups: " << group_names(scene, i) << ") at step "
      << scene.step << ", t = " << fmt(scene.time) << " ps; from " << from;
  if (vtu_ && !scene.dry_run) {
    char name[64];
    std::snprintf(name, sizeof name, "watchdog_step%06ld.vtu", scene.step);
    try {
      const auto path = output_path(scene, name);
      write_particles_vtu(scene, allocated_output_fields(scene), path);
      msg << "; state at detection (the previous step passed every check) written to "
          << path.string();
    } catch (const std::exception& e) {
      msg << "; the state at detection could not be written: " << e.what();
    }
  }
  throw NumericalError(slot, scene.step, ps.id()[i], msg.str());
}

void Watchdog::step(Scene& scene) {
  if (!enabled_) return;
  auto& ps = scene.particles;
  const std::size_t n = ps.size();
  if (previous_.size() != n) previous_ = ps.x();

  // 1. Non-finite values, the earliest field of the step first.
  for (const auto& c : checked_) {
    const auto [p, count] = c.data();
    if (all_finite(p, count)) continue;
    std::size_t i = 0;
    while (i < n && finite_run(p + i * std::size_t(c.per_particle), std::size_t(c.per_particle)))
      ++i;
    if (i == n) continue;  // cannot happen: some value was not finite
    const Culprits culprits =
        c.name == "position" || c.name == "velocity" ? movers(scene, i) : writers(c.name);
    trip(scene, i, culprits,
         "non-finite " + c.name + " " + fmt(p + i * std::size_t(c.per_particle), c.per_particle));
  }

  // 2. Displacement since the last check, and the box along its non-periodic axes.
  const Box& box = scene.box;
  const Vec3 L = box.length();
  const bool per[3] = {box.periodic[0], box.periodic[1], box.periodic[2]};
  const bool any_open = box_ && !(per[0] && per[1] && per[2]);
  const Vec3 lo = box.lo - Vec3::Constant(box_margin_), hi = box.hi + Vec3::Constant(box_margin_);
  // A list with skin 0 is rebuilt at every step in which anything moved (NeighborList::
  // needs_rebuild), so it is never stale: the check then measures in the 1 Å of a scene without
  // a CellBinner instead of tripping at the first move.
  const double skin = scene.neighbors.skin > 0 ? scene.neighbors.skin : kSkinZeroScale;
  const double limit = max_displacement_ * skin, limit2 = limit * limit;
  // Only between consecutive steps: a second look at the same step (the step-0 pass after
  // setup, a test that moves particles by hand and runs the engines again) compares nothing.
  const bool moves = max_displacement_ > 0 && scene.step == previous_step_ + 1;
  struct Found {  // the first particle that moved too far, and the first outside the box
    std::size_t moved = kNone, outside = kNone;
  };
  const auto& x = ps.x();
  // Minimum image along the periodic axes: positions are wrapped into the box at list rebuilds.
  auto displacement = [&](std::size_t i) {
    Vec3 d = x[i] - previous_[i];
    for (int a = 0; a < 3; ++a)
      if (per[a]) d[a] -= L[a] * std::round(d[a] / L[a]);
    return d;
  };
  const Found found =
      !(moves || any_open)
          ? Found{}
          : parallel_reduce(
                n, threads(n), Found{},
                [&](std::size_t i) {
                  Found f;
                  // The plain difference first: the image correction only for the rare large one.
                  if (moves && (x[i] - previous_[i]).squaredNorm() > limit2 &&
                      displacement(i).squaredNorm() > limit2)
                    f.moved = i;
                  if (any_open)
                    for (int a = 0; a < 3; ++a)
                      if (!per[a] && (x[i][a] < lo[a] || x[i][a] > hi[a])) f.outside = i;
                  return f;
                },
                [](const Found& a, const Found& b) {
                  return Found{std::min(a.moved, b.moved), std::min(a.outside, b.outside)};
                });
  if (found.moved != kNone) {
    const std::size_t i = found.moved;
    trip(scene, i, movers(scene, i),
         "moved " + fmt(displacement(i).norm()) + " Å in one step (dt = " + fmt(scene.dt) +
             " ps), more than max_displacement = " + fmt(max_displacement_) +
             (scene.neighbors.skin > 0 ? " x skin " + fmt(skin) + " Å"
                                       : std::string(" x 1 Å (the neighbour-list skin is 0)")) +
             " = " + fmt(limit) + " Å; position " + fmt(x[i].data(), 3) + " Å, velocity " +
             fmt(ps.v()[i].data(), 3) + " Å/ps");
  }
  if (found.outside != kNone) {
    const std::size_t i = found.outside;
    trip(scene, i, movers(scene, i),
         "left the box: position " + fmt(x[i].data(), 3) + " Å, box " + fmt(box.lo.data(), 3) +
             " to " + fmt(box.hi.data(), 3) + " Å, non-periodic along" + (per[0] ? "" : " x") +
             (per[1] ? "" : " y") + (per[2] ? "" : " z") +
             (box_margin_ > 0 ? ", margin " + fmt(box_margin_) + " Å" : std::string()) +
             "; velocity " + fmt(ps.v()[i].data(), 3) + " Å/ps");
  }
  if (max_displacement_ > 0) std::copy(x.begin(), x.end(), previous_.begin());
  previous_step_ = scene.step;

  // 3. SPH density ratio.
  const double rho0 = scene.sph.rho0;
  if (rho0 > 0 && ps.has("density")) {
    const auto& rho = ps.get<double>("density");
    const auto& kind = ps.kind();
    const double lo_r = density_min_ * rho0, hi_r = density_max_ * rho0;
    const std::size_t bad = parallel_reduce(
        n, threads(n), kNone,
        [&](std::size_t i) {
          return kind[i] == int(Kind::SPH) && !(rho[i] >= lo_r && rho[i] <= hi_r) ? i : kNone;
        },
        [](std::size_t a, std::size_t b) { return std::min(a, b); });
    if (bad != kNone)
      trip(scene, bad, writers("density"),
           "density ratio rho/rho0 = " + fmt(rho[bad] / rho0) + " outside [density_min, " +
               "density_max] = [" + fmt(density_min_) + ", " + fmt(density_max_) +
               "] (rho0 = " + fmt(rho0) + " amu/Å³)");
  }

  // 4. Total energy, on the steps an output had the potential energy computed.
  if (energy_on_ && *pe_due_) {
    const auto& pe = ps.get<double>("potential_energy");
    const auto& v = ps.v();
    const auto& m = ps.m();
    const Eigen::Vector2d ku = parallel_sum(
        n, threads(n), Eigen::Vector2d(Eigen::Vector2d::Zero()),
        [&](std::size_t i) { return Eigen::Vector2d(m[i] * v[i].squaredNorm(), pe[i]); });
    const double kinetic = 0.5 * units::kMvv2e * ku[0], potential = ku[1];
    const double e = kinetic + potential, scale = kinetic + std::abs(potential);
    if (have_energy_ && e - energy_ > energy_jump_ * energy_scale_) {
      std::size_t fastest = 0;
      for (std::size_t i = 1; i < n; ++i)
        if (m[i] * v[i].squaredNorm() > m[fastest] * v[fastest].squaredNorm()) fastest = i;
      Culprits integrators;
      for (const auto& mv : movers_)
        if (mv.integrates) integrators.push_back(mv.engine);
      trip(scene, fastest, integrators,
           "total energy K + U rose from " + fmt(energy_) + " eV at step " +
               std::to_string(energy_step_) + " to " + fmt(e) + " eV (K = " + fmt(kinetic) +
               " eV, U = " + fmt(potential) + " eV), by more than energy_jump = " +
               fmt(energy_jump_) + " x (K + |U|) = " + fmt(energy_jump_ * energy_scale_) +
               " eV, in a scene where no engine does work (is dt = " + fmt(scene.dt) +
               " ps too large?); the particle named has the largest kinetic energy");
    }
    have_energy_ = true;
    energy_ = e, energy_scale_ = scale, energy_step_ = scene.step;
  }
}

std::vector<std::unique_ptr<Engine>> with_watchdog(std::vector<std::unique_ptr<Engine>> engines) {
  if (engines.empty()) return engines;
  for (const auto& e : engines)
    if (dynamic_cast<const Watchdog*>(e.get())) return engines;
  engines.push_back(Registry::instance().create("Watchdog", {}));
  engines.back()->set_origin("added by default");
  return engines;
}

void brief_watchdog(const std::vector<std::unique_ptr<Engine>>& engines,
                    const std::vector<FieldAccess>& access) {
  for (std::size_t k = 0; k < engines.size(); ++k) {
    auto* w = dynamic_cast<Watchdog*>(engines[k].get());
    if (!w) continue;
    if (k + 1 != engines.size())
      throw ConfigError(
          "Watchdog must be the last engine (it checks the state after the step; "
          "the scene lists " +
              engines[k + 1]->name() + " after it)",
          w->origin());
    std::vector<Watchdog::EngineRecord> others;
    for (std::size_t l = 0; l + 1 < engines.size(); ++l) {
      if (dynamic_cast<const Watchdog*>(engines[l].get()))
        throw ConfigError("the scene lists two Watchdog engines", engines[l]->origin());
      others.push_back({engines[l]->name(), engines[l]->origin(), access[l]});
    }
    w->brief(std::move(others));
  }
}

// The last checked positions and energy, so that a restarted run checks its first step against
// the checkpoint's as the uninterrupted run does.
void Watchdog::persist(Scene&, StateIO& io) {
  io("previous", previous_);
  io("previous_step", previous_step_);
  io("have_energy", have_energy_);
  io("energy_step", energy_step_);
  io("energy", energy_);
  io("energy_scale", energy_scale_);
}

}  // namespace mdsph
