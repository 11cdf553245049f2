#include "engine/io/probe.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/tensor.hpp"
#include "engine/core/units.hpp"

namespace mdsph {

namespace {

const std::vector<std::string> kFields = {"position",       "velocity",         "force",
                                          "stress",         "density",          "pressure",
                                          "plastic_strain", "potential_energy", "von_mises"};

}  // namespace

ParamSchema Probe::schema() {
  return {
      p_string("name", std::nullopt, "column prefix in history.csv"),
      p_choice("field", "position", kFields, "the particle field to reduce"),
      p_string("group", std::string("all"), "the particles to reduce over"),
      p_choice("reduce", "mean", {"mean", "sum", "max"},
               "mean, sum or maximum (per component) over the group"),
      p_int("every", 1, 1, {}, "steps", "report every N steps (match History's every)"),
      p_int("window", 1, 1, {}, "steps",
            "average over the last `window` steps up to each report (<= every; 1 = "
            "instantaneous). MD stresses in Fig. 6 use 1000 steps = 1 ps"),
  };
}

Probe::Probe(const ParamTable& p)
    : Engine(p),
      name_(p.get_string("name")),
      field_(p.get_string("field")),
      group_(p.get_string("group")),
      reduce_(p.get_string("reduce")) {
  trigger_.every = p.get_int("every");
  trigger_.window = p.get_int("window");
  if (trigger_.window > trigger_.every)
    throw ConfigError("Probe: window (" + std::to_string(trigger_.window) +
                      " steps) must not exceed every (" + std::to_string(trigger_.every) + ")");
  if (name_.empty() || name_.find_first_of(",\n\"") != std::string::npos)
    throw ConfigError("Probe: name must be non-empty and contain no comma or quote");
}

void Probe::declare(FieldAccess& access) const {
  access.reads("group");
  access.samples(field_ == "von_mises" ? std::string("stress") : field_);
}

void Probe::setup(Scene& scene) {
  mask_ = scene.find_group(group_);
  slots_.clear();
  auto add = [&](const std::string& comp, const std::string& unit) {
    slots_.push_back(
        scene.register_observable(name_ + (comp.empty() ? "" : "_" + comp) + "[" + unit + "]"));
  };
  if (field_ == "position" || field_ == "velocity" || field_ == "force") {
    const std::string unit = field_ == "position" ? "A" : field_ == "velocity" ? "A/ps" : "eV/A";
    for (const char* c : {"x", "y", "z"}) add(c, unit);
  } else if (field_ == "stress") {
    for (const char* c : {"xx", "yy", "zz", "xy", "yz", "xz"}) add(c, "GPa");
  } else if (field_ == "von_mises") {
    add("", "GPa");
  } else {
    const std::string unit = field_ == "density"            ? "amu/A^3"
                             : field_ == "pressure"         ? "GPa"
                             : field_ == "potential_energy" ? "eV"
                                                            : "1";
    add("", unit);
  }
}

void Probe::step(Scene& scene) {
  const auto& ps = scene.particles;
  const auto& g = ps.group();
  const std::size_t n = ps.size();
  const bool max = reduce_ == "max";
  std::vector<double> acc(slots_.size(), max ? -HUGE_VAL : 0.0);
  std::size_t count = 0;
  auto add = [&](std::size_t c, double value) {
    acc[c] = max ? std::max(acc[c], value) : acc[c] + value;
  };
  auto selected = [&](std::size_t i) { return mask_ == 0 || (g[i] & mask_); };
  // The field is resolved once per call, not per particle.
  if (field_ == "position" || field_ == "velocity" || field_ == "force") {
    const auto& v = ps.get<Vec3>(field_);
    for (std::size_t i = 0; i < n; ++i)
      if (selected(i)) {
        ++count;
        for (int c = 0; c < 3; ++c) add(std::size_t(c), v[i][c]);
      }
  } else if (field_ == "stress") {
    const auto& s = ps.get<Sym6>("stress");
    for (std::size_t i = 0; i < n; ++i)
      if (selected(i)) {
        ++count;
        for (int c = 0; c < 6; ++c) add(std::size_t(c), s[i][c] * units::kEvPerA3ToGPa);
      }
  } else if (field_ == "von_mises") {
    const auto& s = ps.get<Sym6>("stress");
    for (std::size_t i = 0; i < n; ++i)
      if (selected(i)) {
        ++count;
        add(0, von_mises(s[i]) * units::kEvPerA3ToGPa);
      }
  } else {
    const auto& v = ps.get<double>(field_);
    const double scale = field_ == "pressure" ? units::kEvPerA3ToGPa : 1.0;
    for (std::size_t i = 0; i < n; ++i)
      if (selected(i)) {
        ++count;
        add(0, scale * v[i]);
      }
  }
  if (count == 0) std::fill(acc.begin(), acc.end(), 0.0);  // an empty group reports 0
  const double norm = reduce_ != "mean" || count == 0 ? 1.0 : 1.0 / double(count);
  if (running_.size() != slots_.size()) running_.assign(slots_.size(), 0.0);
  for (std::size_t k = 0; k < slots_.size(); ++k) running_[k] += acc[k] * norm;
  ++samples_;
  if (!trigger_.reports(scene.step)) return;
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    scene.observables[slots_[k]].value = running_[k] / double(samples_);
    running_[k] = 0.0;
  }
  samples_ = 0;
}

}  // namespace mdsph
