// Probe: the mean (sum, maximum) of a particle field over a group, reported as history observables.
#pragma once

#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/io/output_fields.hpp"

namespace mdsph {

class Probe : public Engine {
 public:
  static constexpr const char* kDoc =
      "Averages (or sums, or takes the maximum of) a particle field over a group every `every` "
      "steps and reports it as history columns NAME_<component>[unit]: any particle field of "
      "the catalogue (vectors x y z, symmetric tensors xx yy zz xy yz xz, 3x3 tensors xx xy .. "
      "zz, scalars one column NAME[unit]) or von_mises; eV/Å³ fields (stress, pressure) in GPa. "
      "With window > 1 each report is the mean over the last `window` steps (control volumes).";
  static ParamSchema schema();
  explicit Probe(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

 private:
  std::string name_, field_, group_;
  std::string reduce_;  // mean | sum | max
  std::uint32_t mask_ = 0;
  io::OutputField field_info_;      // resolved at setup
  std::vector<std::size_t> slots_;  // observable indices
  std::vector<double> running_;     // sums over the current window
  long samples_ = 0;
  std::vector<double> partial_, sum_;  // per-step scratch: per-thread partials, their total
};

}  // namespace mdsph
