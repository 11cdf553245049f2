// libFuzzer target: the calibration history reader and the fit (engine/app/calibration.cpp) on
// arbitrary text, in the modes and hardening laws of `mdsph calibrate`, and the table and
// material file of a successful fit. Bad input must end in ConfigError; anything else is a
// finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "engine/app/calibration.hpp"
#include "engine/core/errors.hpp"

using namespace mdsph;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the options, the rest is the file.
  const unsigned pick = data[0];
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const calibration::Curve c = calibration::read_history(in, "fuzz.csv");
    calibration::Options o;
    o.mode = pick & 1 ? "uniaxial_stress" : "uniaxial_strain";
    o.convention = pick & 2 ? "consistent" : "paper";
    o.hardening = (pick >> 2) % 3 == 0 ? "swift" : (pick >> 2) % 3 == 1 ? "ludwik" : "linear";
    o.max_strain = pick & 64 ? 0.1 : 0.2;
    const calibration::Fit f = calibration::fit(c, o);
    (void)calibration::table(f);
    (void)calibration::material_lua(f, "fuzz.csv");
  } catch (const ConfigError&) {
  }
  return 0;
}
