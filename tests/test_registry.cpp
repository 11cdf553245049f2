// The registry: every engine constructs from its defaults, every engine source is registered,
// and docs/engines.md is what the schemas generate.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/app/cli.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/registry.hpp"
#include "test_util.hpp"

using namespace mdsph;

TEST_CASE("every registered engine constructs from its default parameters") {
  for (const auto& info : Registry::instance().engines()) {
    const std::string& name = info.name;
    INFO("engine " << name);
    std::map<std::string, ParamValue> required;  // sample values for parameters without default
    for (const auto& p : info.schema)
      if (!p.fallback) {
        if (p.type == ParamType::String)
          required[p.name] = std::string("sample");
        else if (p.type == ParamType::Int)
          required[p.name] = std::int64_t(1);
        else
          required[p.name] = p.min ? *p.min : 1.0;
      }
    if (name == "SPHStress" || name == "TLSPH") {  // a material: the saitoh2010 preset
      required = {
          {"E", 1.94173}, {"nu", 0.361}, {"sigma_y", 0.043703}, {"F", 0.352458}, {"n", 0.3605}};
    }
    auto e = Registry::instance().create(name, required);
    REQUIRE(e != nullptr);
    CHECK(e->name() == name);
    FieldAccess access = FieldAccess::for_documentation();
    e->declare(access);  // must not throw
  }
}

TEST_CASE("every Engine subclass under engine/ is registered under its class name") {
  const auto names = Registry::instance().names();
  const std::regex engine_class(R"(class\s+(\w+)\s*(?:final\s*)?:\s*public\s+Engine\b)");
  std::size_t found = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(test::source_path("engine"))) {
    if (entry.path().extension() != ".hpp") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    for (std::sregex_iterator it(text.begin(), text.end(), engine_class), end; it != end; ++it) {
      const std::string cls = (*it)[1];
      INFO("class " << cls << " in " << entry.path().filename().string());
      CHECK(std::find(names.begin(), names.end(), cls) != names.end());
      ++found;
    }
  }
  CHECK(found == names.size());
}

TEST_CASE("docs/engines.md is generated from the schemas and up to date") {
  std::ostringstream out, err;
  REQUIRE(run_cli({"engines", "--markdown"}, out, err) == 0);
  std::ifstream in(test::source_path("docs/engines.md"));
  std::stringstream doc;
  doc << in.rdbuf();
  CHECK_MESSAGE(
      doc.str() == out.str(),
      "docs/engines.md is stale: regenerate with build/mdsph engines --markdown > docs/engines.md");
}

TEST_CASE("unknown engine names list the valid ones") {
  try {
    Registry::instance().create("LJForc", {});
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("valid engines: ForceReset, CellBinner, LJForce") !=
          std::string::npos);
  }
}
