// Typed engine parameters: a schema (name, type, unit, default, range, doc) and the table of
// values validated against it. Validation is strict: an unknown key, a wrong type, a value out of
// range or not among the allowed choices is a ConfigError that lists what is valid. Nothing falls
// back silently to a default: defaults apply only to keys the scene did not give.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mdsph {

// Vec3: a list of 3 numbers; Lua: a value the scene function reads itself (a function, a table of
// a documented form); both are used by the scene-building functions of lua/, not by engines.
enum class ParamType { Bool, Int, Real, String, Choice, StringList, Vec3, Lua };

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>>;

struct ParamSpec {
  std::string name;
  ParamType type;
  std::string unit;                    // "" when dimensionless
  std::optional<ParamValue> fallback;  // default; std::nullopt = required
  std::optional<double> min, max;      // for Int/Real (inclusive)
  std::vector<std::string> choices;    // for Choice
  std::string doc;
  bool optional = false;  // may be absent without a default (the function says what that means)
};

using ParamSchema = std::vector<ParamSpec>;

class ParamTable {
 public:
  bool get_bool(const std::string& k) const { return std::get<bool>(at(k)); }
  std::int64_t get_int(const std::string& k) const { return std::get<std::int64_t>(at(k)); }
  double get_real(const std::string& k) const;  // accepts Int values too
  const std::string& get_string(const std::string& k) const { return std::get<std::string>(at(k)); }
  const std::vector<std::string>& get_list(const std::string& k) const {
    return std::get<std::vector<std::string>>(at(k));
  }
  const ParamValue& at(const std::string& k) const;
  void set(const std::string& k, ParamValue v) { values_[k] = std::move(v); }
  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  std::map<std::string, ParamValue> values_;
};

// Check `given` against `schema`, fill in defaults. `owner` names the engine in messages.
// Throws ConfigError.
ParamTable validate_params(const ParamSchema& schema,
                           const std::map<std::string, ParamValue>& given,
                           const std::string& owner);

std::string to_string(const ParamValue& v);
std::string_view type_name(ParamType t);

// Schema helpers, to keep schema tables readable.
ParamSpec p_bool(std::string name, bool def, std::string doc);
ParamSpec p_int(std::string name, std::optional<std::int64_t> def, std::optional<double> min,
                std::optional<double> max, std::string unit, std::string doc);
ParamSpec p_real(std::string name, std::optional<double> def, std::optional<double> min,
                 std::optional<double> max, std::string unit, std::string doc);
ParamSpec p_choice(std::string name, std::string def, std::vector<std::string> choices,
                   std::string doc);
ParamSpec p_string(std::string name, std::optional<std::string> def, std::string doc);
ParamSpec p_list(std::string name, std::vector<std::string> def, std::string doc);
// A list of 3 numbers (Vec3) or a Lua value read by the scene function (Lua); `def` is the default
// as text for the reference ("{0, 0, 0}"), empty = required, or optional when `optional`.
ParamSpec p_vec3(std::string name, std::string def, std::string unit, std::string doc,
                 bool optional = false);
ParamSpec p_lua(std::string name, std::string def, std::string doc, bool optional = false);

}  // namespace mdsph
