#include "engine/io/probe.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/tensor.hpp"
#include "engine/io/output_fields.hpp"
#include "engine/neighbor/thread_range.hpp"

namespace mdsph {

ParamSchema Probe::schema() {
  return {
      p_string("name", std::nullopt, "column prefix in history.csv"),
      p_choice("field", "position", io::output_field_names(),
               "the particle field to reduce (any field of the catalogue, or von_mises)"),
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
  access.samples(io::output_field(field_, "Probe").source->name);
  access.accumulates("observables");  // NAME_<component>[unit]
}

void Probe::setup(Scene& scene) {
  mask_ = scene.find_nonempty_group(
      group_, "a Probe over it would report " + std::string(reduce_ == "max" ? "-inf" : "0") +
                  " instead of a " + reduce_ + "; select particles into it or probe another group");
  field_info_ = io::output_field(field_, "Probe");
  slots_.clear();
  std::string unit = "[";
  unit.append(io::ascii_unit(field_info_.unit)).append("]");
  auto add = [&](const std::string& comp) {
    std::string column = name_;
    if (!comp.empty()) column.append("_").append(comp);
    slots_.push_back(scene.register_observable(column.append(unit)));
  };
  const auto comps = io::component_names(field_info_, false);
  if (comps.empty()) add("");
  for (const auto& c : comps) add(c);
}

void Probe::step(Scene& scene) {
  const auto& ps = scene.particles;
  const auto& g = ps.group();
  const std::size_t n = ps.size();
  const bool max = reduce_ == "max";
  const std::size_t nc = slots_.size();
  const double start = max ? -HUGE_VAL : 0.0;
  auto selected = [&](std::size_t i) { return mask_ == 0 || (g[i] & mask_); };
  const io::OutputField& f = field_info_;
  const double scale = f.scale;
  // Per thread: the count and nc partial sums (or maxima), combined in thread order below (the
  // same result run to run).
  const int threads = omp_get_max_threads();
  const std::size_t stride = nc + 1;  // a thread that does not run leaves start and count 0
  partial_.assign(std::size_t(threads) * stride, start);
  for (int t = 0; t < threads; ++t) partial_[std::size_t(t) * stride + nc] = 0.0;  // counts
  // The field is resolved once per call, not per particle.
  ps.visit(f.source->name, [&](const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    parallel_ranges(n, threads, [&](int t, std::size_t i0, std::size_t i1) {
      double* acc = partial_.data() + std::size_t(t) * stride;
      double& count = acc[nc];
      auto add = [&](std::size_t c, double value) {
        acc[c] = max ? std::max(acc[c], value) : acc[c] + value;
      };
      for (std::size_t i = i0; i < i1; ++i) {
        if (!selected(i)) continue;
        ++count;
        if constexpr (std::is_same_v<T, Sym6>) {
          if (f.von_mises) {
            add(0, von_mises(v[i]) * scale);
            continue;
          }
        }
        for (std::size_t c = 0; c < nc; ++c) add(c, io::component(v[i], int(c)) * scale);
      }
    });
  });
  std::vector<double>& acc = sum_;
  acc.assign(nc, start);
  std::size_t count = 0;
  for (int t = 0; t < threads; ++t) {
    const double* part = partial_.data() + std::size_t(t) * stride;
    count += std::size_t(part[nc]);
    for (std::size_t c = 0; c < nc; ++c)
      acc[c] = max ? std::max(acc[c], part[c]) : acc[c] + part[c];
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

void Probe::persist(Scene&, StateIO& io) {
  io("running", running_);
  io("samples", samples_);
}

}  // namespace mdsph
