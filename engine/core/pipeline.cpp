#include "engine/core/pipeline.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "engine/check/watchdog.hpp"  // every run has a Watchdog (engine/check/watchdog.hpp)
#include "engine/core/box_growth.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/history.hpp"  // the fixed columns of History (check_history_columns)

namespace mdsph {

namespace {

std::string where(const Engine& e) {
  return e.origin().empty() ? e.name() : e.name() + " (" + e.origin() + ")";
}

// Run fn(); a ConfigError without a scene location gets the engine's name and file:line.
template <class Fn>
void located(const Engine& e, Fn&& fn) {
  try {
    fn();
  } catch (const ConfigError& err) {
    if (!err.where().empty()) throw;
    const std::string what = err.what();
    const bool named = what.rfind(e.name() + ":", 0) == 0 || what.rfind(e.name() + " ", 0) == 0;
    throw ConfigError(named ? what : e.name() + ": " + what, e.origin());
  }
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

Pipeline::Pipeline(std::vector<std::unique_ptr<Engine>> engines)
    : engines_(with_watchdog(std::move(engines))) {  // Watchdog hook 1: a default one, last
  access_.resize(engines_.size());
  resolved_optional_.resize(engines_.size());
  timing_.resize(engines_.size());
}

void Pipeline::declare(const Scene& scene) {
  for (std::size_t k = 0; k < engines_.size(); ++k) {
    const Engine& e = *engines_[k];
    access_[k] = FieldAccess(scene.sph);
    located(e, [&] { e.declare(access_[k]); });
    const FieldAccess& a = access_[k];
    moves_.resize(engines_.size());
    moves_[k] = contains(a.writes(), "position");
    for (const auto* names : {&a.reads(), &a.optional_reads(), &a.writes(), &a.provides()})
      for (const auto& f : *names)
        if (!find_field(f))
          throw std::logic_error(e.name() + " declared '" + f +
                                 "', which is not in field_catalogue()");
  }
}

// One owner per field, per output file and per pair interaction (FieldAccess::writes,
// writes_file, computes_pairs). Each message names both engines with their scene file:line.
// (ForceReset after a force engine is an order error: force engines read `force` too.)
void Pipeline::check_wiring() const {
  std::map<std::string, std::size_t> owner, file_writer, pair_engine;
  for (std::size_t k = 0; k < engines_.size(); ++k) {
    const Engine& e = *engines_[k];
    const FieldAccess& a = access_[k];
    for (const auto& f : a.writes()) {
      if (!a.owns(f)) continue;
      if (auto it = owner.find(f); it != owner.end() && it->second != k) {
        const Engine& first = *engines_[it->second];
        std::string why = "only one engine may set a field";
        if (access_[it->second].integrates() && a.integrates())
          why = "two time integrators would kick and drift the particles twice per step";
        throw ConfigError(e.name() + " writes '" + f + "', which " + where(first) +
                              " already writes: " + why + "; remove one of them",
                          e.origin());
      }
      owner.emplace(f, k);
    }
    for (const auto& file : a.files()) {
      const std::string hint =
          "give one of them another name (History{file = ...}, VTKWriter{prefix = ...})";
      for (const auto& [other, l] : file_writer)
        if (l != k && output_names_overlap(file, other))
          throw ConfigError(
              e.name() + " writes the output file '" + file + "', which " +
                  (other == file ? std::string() : "is also a name of '" + other + "', which ") +
                  where(*engines_[l]) + " also writes; " + hint,
              e.origin());
      for (const auto& [name, keeper] : reserved_files_)
        if (output_names_overlap(file, name))
          throw ConfigError(e.name() + " writes the output file '" + file + "', which is " +
                                (name == file ? std::string() : "also '" + name + "': ") + keeper +
                                "; give " + e.name() + " another file name",
                            e.origin());
      if (file.size() >= 4 && file.compare(file.size() - 4, 4, ".tmp") == 0)
        throw ConfigError(e.name() + " writes the output file '" + file +
                              "': names ending in .tmp are the temporary files of mdsph's "
                              "writes (NAME.tmp, renamed to NAME when complete); give " +
                              e.name() + " another file name",
                          e.origin());
      file_writer.emplace(file, k);
    }
    for (const auto& key : a.pair_sets()) {
      if (auto it = pair_engine.find(key); it != pair_engine.end() && it->second != k)
        throw ConfigError(e.name() + " computes the " + key + ", which " +
                              where(*engines_[it->second]) +
                              " already computes: those forces would count twice; remove one "
                              "of them",
                          e.origin());
      pair_engine.emplace(key, k);
    }
  }
}

namespace {

// `name` is an instance of `pattern` (a name with NNNNNN for six or more digits).
bool instance_of(const std::string& name, const std::string& pattern) {
  const std::size_t at = pattern.find("NNNNNN");
  if (at == std::string::npos) return name == pattern;
  const std::string head = pattern.substr(0, at), tail = pattern.substr(at + 6);
  if (name.size() < head.size() + 6 + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  for (std::size_t i = head.size(); i < name.size() - tail.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  return true;
}

}  // namespace

bool output_names_overlap(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const bool pa = a.find("NNNNNN") != std::string::npos, pb = b.find("NNNNNN") != std::string::npos;
  if (pa && pb) {
    // Two series: they share a name when one's prefix and suffix fit the other's digits.
    // Take the shortest instance of each and test it against the other.
    const auto sample = [](const std::string& p) {
      return p.substr(0, p.find("NNNNNN")) + "000000" + p.substr(p.find("NNNNNN") + 6);
    };
    return instance_of(sample(a), b) || instance_of(sample(b), a);
  }
  return pa ? instance_of(b, a) : pb ? instance_of(a, b) : false;
}

std::vector<std::string> Pipeline::output_files() const {
  std::vector<std::string> all;
  for (const auto& a : access_)
    for (const auto& f : a.files()) all.push_back(f);
  return all;
}

void Pipeline::setup(Scene& scene) {
  if (engines_.empty()) throw ConfigError("the scene lists no engines (call engines{...})");
  declare(scene);
  brief_watchdog(engines_, access_);  // Watchdog hook 2: it learns who writes what
  // A group placed by one engine (RigidDriver) must be held by every time integrator.
  for (std::size_t k = 0; k < engines_.size(); ++k)
    for (const auto& g : access_[k].placed_groups())
      for (std::size_t l = 0; l < engines_.size(); ++l)
        if (access_[l].integrates() && !contains(access_[l].held_groups(), g))
          throw ConfigError(engines_[k]->name() + " places group '" + g + "', which " +
                                where(*engines_[l]) + " also moves; list it in " +
                                engines_[l]->name() + "{ fixed = { \"" + g + "\" } }",
                            engines_[k]->origin());
  check_wiring();
  std::set<std::string> available;
  for (const auto& f : field_catalogue())
    if (f.initial()) available.insert(f.name);
  std::set<std::string> provided;  // optional outputs of earlier engines
  std::set<std::string> used;      // fields some engine reads or writes
  std::map<std::string, std::vector<std::size_t>> readers;

  // The first engine after k that writes or provides f, as "Name (file:line)"; empty if none.
  auto later_writer = [&](std::size_t k, const std::string& f) {
    for (std::size_t l = k + 1; l < engines_.size(); ++l)
      if (contains(access_[l].writes(), f) || contains(access_[l].provides(), f))
        return where(*engines_[l]);
    return std::string();
  };
  auto written_later = [&](const Engine& e, const std::string& f, const std::string& later) {
    return ConfigError(e.name() + " reads '" + f + "', which is written only by " + later +
                           ", listed after it; move " + e.name() + " after it",
                       e.origin());
  };

  for (std::size_t k = 0; k < engines_.size(); ++k) {
    const Engine& e = *engines_[k];
    FieldAccess& acc = access_[k];
    for (const auto& f : acc.reads()) {
      if (available.count(f) || provided.count(f)) continue;
      const std::string later = later_writer(k, f);
      if (!later.empty()) throw written_later(e, f, later);
      const FieldInfo* info = find_field(f);
      throw ConfigError(e.name() + " reads '" + f +
                            "', which neither the scene nor any engine in the list writes" +
                            (info->resource() ? " (" + info->doc + ")" : std::string()),
                        e.origin());
    }
    std::vector<std::string> reads = acc.reads();
    resolved_optional_[k].clear();
    for (const auto& f : acc.optional_reads()) {
      if (available.count(f) || provided.count(f)) {
        reads.push_back(f);
        resolved_optional_[k].push_back(f);
        continue;
      }
      if (contains(acc.shortcut_reads(), f)) continue;
      const std::string later = later_writer(k, f);
      if (!later.empty()) throw written_later(e, f, later);
    }
    // A provided field is demanded by readers that have no other source for it, and by
    // samplers and optional readers (outputs), which want every provider's part.
    for (const auto& f : reads) {
      used.insert(f);
      const bool output = contains(acc.sampled(), f) || contains(resolved_optional_[k], f);
      if (provided.count(f) && (!available.count(f) || output)) readers[f].push_back(k);
    }
    for (const auto& f : acc.writes()) available.insert(f), used.insert(f);
    for (const auto& f : acc.provides()) provided.insert(f);
    if (acc.neighbor_cutoff() > scene.neighbors.cutoff) {
      scene.neighbors.cutoff = acc.neighbor_cutoff();
      const std::string& param = acc.neighbor_cutoff_param();
      scene.neighbors.cutoff_source = param.find('{') != std::string::npos
                                          ? param + " (for " + e.name() + ")"
                                      : param.empty() ? e.name() + " (its neighbour cutoff)"
                                                      : e.name() + "{" + param + "}";
      scene.neighbors.cutoff_origin = e.origin();
    }
  }
  // Optional outputs are allocated and computed only when an engine reads them.
  for (const auto& f : used) {
    const FieldInfo* info = find_field(f);
    if (!info) throw std::logic_error("engine declared unknown field '" + f + "'");
    if (info->type != FieldType::Resource) scene.particles.allocate(f);
  }
  consumers_.clear();
  for (auto& [f, ks] : readers) {
    consumers_.emplace_back(f, ks);
    scene.demand_flag(f);
  }
  for (auto& e : engines_) {
    const long perms = scene.particles.permutations();
    scene.setting_up = where(*e);           // the source of the observables it registers
    located(*e, [&] { e->setup(scene); });  // CellBinner sorts the particles here
    if (scene.particles.permutations() != perms) reordered(scene);
  }
  scene.setting_up.clear();
  check_history_columns(scene);
}

// History writes fixed columns (step, time, energies, momenta) before the observables: an
// observable of the same name would make two columns of one name.
void Pipeline::check_history_columns(const Scene& scene) const {
  const Engine* history = nullptr;
  for (const auto& e : engines_)
    if (e->name() == "History") history = e.get();
  if (!history) return;
  std::set<std::string> fixed;
  std::stringstream header(History::header());
  for (std::string column; std::getline(header, column, ',');) fixed.insert(column);
  for (const auto& o : scene.observables)
    if (fixed.count(o.name))
      throw ConfigError("the history column '" + o.name + "' is reported by " + o.source +
                            " and is also one of the columns " + where(*history) +
                            " always writes (" + History::header() +
                            "); every history column needs a unique name",
                        history->origin());
}

void Pipeline::update_demand(Scene& scene) {
  for (const auto& [f, ks] : consumers_) {
    bool due = false;
    for (std::size_t k : ks) due = due || engines_[k]->trigger().fires(scene.step);
    scene.demand[f] = due;
  }
}

// The particles were permuted (CellBinner's sort): every engine remaps what it keeps by index.
void Pipeline::reordered(Scene& scene) {
  const auto& map = scene.particles.new_index_of_old();
  for (auto& e : engines_) located(*e, [&] { e->reordered(scene, map); });
}

// After an engine that moves particles: position-derived caches are stale, and a shrink-wrapped
// box follows the particles (the growth goes to the run's log).
void Pipeline::moved(Scene& scene) {
  ++scene.position_version;
  if (!scene.box.grows_any()) return;
  std::string grew = grow_box(scene);
  if (!grew.empty()) scene.log.push_back(std::move(grew));
}

void Pipeline::pass(Scene& scene, bool pre) {
  using clock = std::chrono::steady_clock;
  if (pre) {
    for (std::size_t k = 0; k < engines_.size(); ++k) {
      const auto t0 = clock::now();
      const long perms = scene.particles.permutations();
      located(*engines_[k], [&] { engines_[k]->pre_step(scene); });
      if (moves_[k]) moved(scene);
      if (scene.particles.permutations() != perms) reordered(scene);
      timing_[k].ns += std::chrono::duration<double, std::nano>(clock::now() - t0).count();
    }
  }
  update_demand(scene);
  for (std::size_t k = 0; k < engines_.size(); ++k) {
    if (!engines_[k]->trigger().fires(scene.step)) continue;
    const auto t0 = clock::now();
    const long perms = scene.particles.permutations();
    located(*engines_[k], [&] { engines_[k]->step(scene); });
    if (moves_[k]) moved(scene);
    if (scene.particles.permutations() != perms) reordered(scene);
    timing_[k].ns += std::chrono::duration<double, std::nano>(clock::now() - t0).count();
    ++timing_[k].calls;
  }
}

void Pipeline::initialize(Scene& scene) {
  if (initial_done_) return;
  scene.initial_pass = true;
  pass(scene, false);  // forces and outputs of the initial state
  scene.initial_pass = false;
  initial_done_ = true;
}

long Pipeline::run(Scene& scene, long steps, const std::function<bool(Scene&)>& after_step) {
  initialize(scene);
  scene.last_step = scene.step + steps;
  long done = 0;
  while (done < steps) {
    ++scene.step;
    scene.time += scene.dt;
    pass(scene, true);
    ++done;
    if (after_step && !after_step(scene)) break;
  }
  for (auto& e : engines_) located(*e, [&] { e->finish(scene); });
  return done;
}

// Saving and loading are the same pass: each engine's entries behind its name.
void Pipeline::persist_state(Scene& scene, StateIO& io) {
  for (std::size_t k = 0; k < engines_.size(); ++k) {
    Engine& e = *engines_[k];
    io.set_context("engine " + std::to_string(k + 1) + " (" + e.name() + ")");
    io.check("engine", e.name(), "the engine list");
    located(e, [&] { e.persist(scene, io); });
  }
}

void Pipeline::restore_state(Scene& scene, StateIO& io,
                             const std::vector<std::int32_t>& new_index_of_old) {
  for (auto& e : engines_) located(*e, [&] { e->reordered(scene, new_index_of_old); });
  persist_state(scene, io);  // io loads: the engines read their entries back
  initial_done_ = true;
}

void Pipeline::print_plan(std::ostream& os, const Scene& scene) const {
  os << "engines, in the order each step runs them:\n";
  for (std::size_t k = 0; k < engines_.size(); ++k) {
    const Engine& e = *engines_[k];
    const FieldAccess& a = access_[k];
    os << "  " << k + 1 << ". " << e.name();
    if (!e.origin().empty()) os << "   [" << e.origin() << "]";
    os << "\n     runs: " << e.trigger().describe() << "\n";
    for (const auto& [key, value] : e.params().values())
      os << "     " << key << " = " << to_string(value) << "\n";
    // Particle fields and scene resources, each on its own lines.
    auto list = [&](const char* label, const std::vector<std::string>& v, bool resources) {
      std::string names;
      for (const auto& f : v) {
        const FieldInfo* info = find_field(f);
        if (info && info->resource() == resources) names += " " + f;
      }
      if (!names.empty()) os << "     " << label << ":" << names << "\n";
    };
    for (bool res : {false, true}) {
      list(res ? "reads resources" : "reads", a.reads(), res);
      list(res ? "reads resources (optional, present in this scene)"
               : "reads (optional, present in this scene)",
           resolved_optional_[k], res);
      std::vector<std::string> owned;
      for (const auto& f : a.writes())
        if (a.owns(f)) owned.push_back(f);
      list(res ? "writes resources" : "writes", owned, res);
      list(res ? "adds to resources" : "adds to", a.accumulated(), res);
      list(res ? "writes part of resources" : "writes part of", a.partial(), res);
      list(res ? "provides resources on demand" : "provides on demand", a.provides(), res);
    }
    if (!a.files().empty()) {
      os << "     output files:";
      for (const auto& f : a.files()) os << " " << f;
      os << "\n";
    }
    if (a.neighbor_cutoff() > 0) os << "     neighbour cutoff: " << a.neighbor_cutoff() << " Å\n";
    for (const auto& line : engines_[k]->plan_notes(scene)) os << "     " << line << "\n";
  }
  if (scene.neighbors.cutoff > 0)
    os << "neighbour list: cutoff " << scene.neighbors.cutoff << " Å + skin "
       << scene.neighbors.skin << " Å\n";
  if (scene.sph.defined)
    os << "SPH: kernel " << scene.sph.kernel << ", spacing " << scene.sph.spacing << " Å, h "
       << scene.sph.h << " Å (support " << scene.sph.support() << " Å), rho0 " << scene.sph.rho0
       << " amu/Å³\n";
  if (!scene.observables.empty()) {
    os << "history observables:";
    for (const auto& o : scene.observables) os << " " << o.name;
    os << "\n";
  }
  os << "particle fields allocated:";
  for (const auto& f : scene.particles.allocated()) os << " " << f;
  os << "\n";
}

void Pipeline::print_timing(std::ostream& os) const {
  double total = 0;
  for (const auto& t : timing_) total += t.ns;
  os << "\nper-engine timing\n";
  os << std::left << std::setw(14) << "engine" << std::right << std::setw(10) << "calls"
     << std::setw(12) << "seconds" << std::setw(12) << "ms/call" << std::setw(9) << "share"
     << "\n";
  for (std::size_t k = 0; k < engines_.size(); ++k) {
    const auto& t = timing_[k];
    std::ostringstream share;
    share << std::fixed << std::setprecision(1) << (total > 0 ? 100.0 * t.ns / total : 0.0) << "%";
    os << std::left << std::setw(14) << engines_[k]->name() << std::right << std::setw(10)
       << t.calls << std::setw(12) << std::fixed << std::setprecision(3) << t.ns * 1e-9
       << std::setw(12) << std::setprecision(4) << (t.calls ? t.ns * 1e-6 / t.calls : 0.0)
       << std::setw(9) << share.str() << "\n";
  }
  os << std::left << std::setw(14) << "total" << std::right << std::setw(10) << "" << std::setw(12)
     << std::fixed << std::setprecision(3) << total * 1e-9 << "\n";
  os.unsetf(std::ios::floatfield);
}

}  // namespace mdsph
