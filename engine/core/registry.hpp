// The engine registry: name -> schema + factory, one line per engine in registry.cpp.
// (Kept by hand on purpose: static self-registration gets dropped by linkers and hides the list.)
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/params.hpp"

namespace mdsph {

struct EngineInfo {
  std::string name;
  std::string doc;  // one paragraph
  ParamSchema schema;
  std::function<std::unique_ptr<Engine>(const ParamTable&)> make;
};

class Registry {
 public:
  static const Registry& instance();

  const EngineInfo* find(std::string_view name) const;
  std::vector<std::string> names() const;
  const std::vector<EngineInfo>& engines() const { return engines_; }
  // Validate `given` against the schema (ConfigError) and construct the engine.
  std::unique_ptr<Engine> create(const std::string& name,
                                 const std::map<std::string, ParamValue>& given) const;

  template <class T>
  void add(std::string name) {
    engines_.push_back({std::move(name), T::kDoc, T::schema(),
                        [](const ParamTable& p) { return std::make_unique<T>(p); }});
  }

 private:
  std::vector<EngineInfo> engines_;
};

}  // namespace mdsph
