// History: one CSV row of global quantities every `every` steps (step 0 included).
// Columns (units in the header): step, time, kinetic, potential and total energy, temperature,
// linear momentum (3) and angular momentum about the centre of mass (3).
#pragma once

#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/particle_store.hpp"
#include "engine/io/output_files.hpp"

namespace mdsph {

struct Scene;

struct GlobalSums {
  double kinetic = 0, potential = 0, temperature = 0;
  Vec3 momentum = Vec3::Zero(), angular_momentum = Vec3::Zero();
};
// Kinetic energy (eV), temperature (K, 3N-3 degrees of freedom), momentum (amu·Å/ps) and
// angular momentum about the centre of mass (amu·Å²/ps) of all particles; potential from the
// per-atom field when `pe` is given.
GlobalSums global_sums(const Scene& scene, const std::vector<double>* pe);

class History : public Engine {
 public:
  static constexpr const char* kDoc =
      "Appends a row to FILE (CSV) every `every` steps: step, time [ps], kinetic, potential and "
      "total energy [eV], temperature [K], momentum [amu*A/ps] and angular momentum about the "
      "centre of mass [amu*A^2/ps], then one column per observable the scene's engines report "
      "(indenter force, probe averages...). Potential energy is 0 when no engine provides it.";
  static ParamSchema schema();
  explicit History(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  void finish(Scene& scene) override;
  void persist(Scene& scene, StateIO& io) override;

  static const char* header();

 private:
  std::string file_;
  AppendFile out_;
  bool has_pe_ = false;
  bool header_written_ = false;
};

}  // namespace mdsph
