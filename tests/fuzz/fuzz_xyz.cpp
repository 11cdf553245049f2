// libFuzzer target: the extended-XYZ reader (engine/build/builders.cpp) on arbitrary text. Bad
// input must end in ConfigError; anything else (a crash, an ASan/UBSan report, another
// exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>

#include "engine/build/builders.hpp"
#include "engine/core/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  mdsph::Scene scene;
  try {
    mdsph::read_extended_xyz(scene, in, "fuzz.xyz", mdsph::Kind::MD, {{"X", 10.0}});
  } catch (const mdsph::ConfigError&) {
  }
  return 0;
}
