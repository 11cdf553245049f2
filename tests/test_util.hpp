// Helpers shared by the tests: build engines and scenes in C++ without a Lua file.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/pipeline.hpp"
#include "engine/core/registry.hpp"
#include "engine/core/scene.hpp"

namespace mdsph::test {

inline std::unique_ptr<Engine> make(const std::string& name,
                                    std::map<std::string, ParamValue> params = {}) {
  return Registry::instance().create(name, params);
}

// ForceReset, CellBinner and LJForce with the given LJ parameters: forces of the current state.
inline std::vector<std::unique_ptr<Engine>> lj_engines(bool shift, double atomic_volume = 16.7304,
                                                       double skin = 1.0) {
  std::vector<std::unique_ptr<Engine>> e;
  e.push_back(make("ForceReset"));
  e.push_back(make("CellBinner", {{"skin", skin}}));
  e.push_back(make("LJForce", {{"shift", shift}, {"atomic_volume", atomic_volume}}));
  return e;
}

// Set up the pipeline, demand the optional LJ outputs and run the step-0 pass.
inline void compute_forces(Pipeline& p, Scene& s) {
  s.dry_run = true;
  p.setup(s);
  s.particles.allocate("potential_energy");
  s.particles.allocate("stress");
  s.demand["potential_energy"] = true;
  s.demand["stress"] = true;
  for (auto& e : p.engines()) e->setup(s);  // re-resolve the now allocated fields
  for (auto& e : p.engines()) e->step(s);
}

inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("mdsph_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string source_path(const std::string& rel) {
  return std::string(MDSPH_SOURCE_DIR) + "/" + rel;
}

// Columns of a CSV file with a header line, by header name.
inline std::map<std::string, std::vector<double>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) names.push_back(item);
  }
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string item;
    for (std::size_t k = 0; std::getline(ss, item, ','); ++k)
      cols[names.at(k)].push_back(std::stod(item));
  }
  return cols;
}

// A 3x3 matrix as a Lua table of rows, {{a, b, c}, {...}, {...}}, each number to the bit (%.17g).
inline std::string lua_matrix(const Mat3& Q) {
  std::string s = "{";
  char buf[40];
  for (int a = 0; a < 3; ++a) {
    s += a ? ", {" : "{";
    for (int b = 0; b < 3; ++b) {
      std::snprintf(buf, sizeof buf, "%s%.17g", b ? ", " : "", Q(a, b));
      s += buf;
    }
    s += "}";
  }
  return s + "}";
}

}  // namespace mdsph::test
