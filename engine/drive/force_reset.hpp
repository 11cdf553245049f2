// ForceReset: zero the force of every particle; goes first in every step.
#pragma once

#include "engine/core/engine.hpp"

namespace mdsph {

class ForceReset : public Engine {
 public:
  static constexpr const char* kDoc = "Sets every particle's force to zero. List it first.";
  static ParamSchema schema() { return {}; }
  explicit ForceReset(const ParamTable& p) : Engine(p) {}

  void declare(FieldAccess& access) const override { access.writes("force"); }
  void step(Scene& scene) override;
};

}  // namespace mdsph
