#include "engine/core/params.hpp"

#include <cmath>
#include <sstream>

#include "engine/core/errors.hpp"

namespace mdsph {

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string format_real(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

std::string given_type(const ParamValue& v) {
  switch (v.index()) {
    case 0:
      return "a boolean";
    case 1:
      return "an integer";
    case 2:
      return "a number";
    case 3:
      return "a string";
    default:
      return "a list";
  }
}

}  // namespace

std::string_view type_name(ParamType t) {
  switch (t) {
    case ParamType::Bool:
      return "boolean";
    case ParamType::Int:
      return "integer";
    case ParamType::Real:
      return "number";
    case ParamType::String:
      return "string";
    case ParamType::Choice:
      return "choice";
    case ParamType::StringList:
      return "list of strings";
    case ParamType::Vec3:
      return "3 numbers";
    case ParamType::Lua:
      return "table or function";
  }
  return "?";
}

std::string to_string(const ParamValue& v) {
  switch (v.index()) {
    case 0:
      return std::get<bool>(v) ? "true" : "false";
    case 1:
      return std::to_string(std::get<std::int64_t>(v));
    case 2:
      return format_real(std::get<double>(v));
    case 3: {
      std::string out(1, '"');
      out.append(std::get<std::string>(v)).push_back('"');
      return out;
    }
    default: {
      std::string out(1, '{');
      out.append(join(std::get<std::vector<std::string>>(v))).push_back('}');
      return out;
    }
  }
}

const ParamValue& ParamTable::at(const std::string& k) const {
  auto it = values_.find(k);
  if (it == values_.end()) throw std::logic_error("parameter '" + k + "' not in table");
  return it->second;
}

double ParamTable::get_real(const std::string& k) const {
  const ParamValue& v = at(k);
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}

ParamTable validate_params(const ParamSchema& schema,
                           const std::map<std::string, ParamValue>& given,
                           const std::string& owner) {
  std::vector<std::string> valid;
  for (const auto& s : schema) valid.push_back(s.name);
  for (const auto& [key, value] : given) {
    bool known = false;
    for (const auto& s : schema) known = known || s.name == key;
    if (!known)
      throw ConfigError(owner + ": unknown parameter '" + key + "'; valid parameters: " +
                        (valid.empty() ? std::string("(none)") : join(valid)));
  }
  ParamTable table;
  for (const auto& s : schema) {
    auto it = given.find(s.name);
    if (it == given.end()) {
      if (s.optional) continue;
      if (!s.fallback)
        throw ConfigError(owner + ": parameter '" + s.name + "' (" +
                          std::string(type_name(s.type)) + ") is required: " + s.doc);
      table.set(s.name, *s.fallback);
      continue;
    }
    ParamValue v = it->second;
    const std::string label = owner + ": parameter '" + s.name + "'";
    auto wrong = [&](const std::string& expected) {
      return ConfigError(label + " must be " + expected + ", got " + given_type(v) + " (" +
                         to_string(v) + ")");
    };
    switch (s.type) {
      case ParamType::Bool:
        if (v.index() != 0) throw wrong("a boolean (true or false)");
        break;
      case ParamType::Int:
        if (auto* d = std::get_if<double>(&v)) {
          if (std::floor(*d) != *d || std::abs(*d) > 9.0e15) throw wrong("an integer");
          v = static_cast<std::int64_t>(*d);
        }
        if (v.index() != 1) throw wrong("an integer");
        break;
      case ParamType::Real:
        if (auto* i = std::get_if<std::int64_t>(&v)) v = static_cast<double>(*i);
        if (v.index() != 2) throw wrong("a number" + (s.unit.empty() ? "" : " in " + s.unit));
        if (!std::isfinite(std::get<double>(v))) {
          std::string range;
          if (s.min || s.max)
            range = " in [" + (s.min ? format_real(*s.min) : std::string("-inf")) + ", " +
                    (s.max ? format_real(*s.max) : std::string("inf")) + "]";
          const double x = std::get<double>(v);
          throw ConfigError(label + " is " + (std::isnan(x) ? "NaN" : x > 0 ? "inf" : "-inf") +
                            ": NaN and infinite values are not allowed; give a finite number" +
                            range + (s.unit.empty() ? "" : " " + s.unit));
        }
        break;
      case ParamType::String:
        if (v.index() != 3) throw wrong("a string");
        break;
      case ParamType::Choice: {
        if (v.index() != 3) throw wrong("one of the strings " + join(s.choices));
        bool ok = false;
        for (const auto& c : s.choices) ok = ok || c == std::get<std::string>(v);
        if (!ok)
          throw ConfigError(label + " is \"" + std::get<std::string>(v) +
                            "\"; valid values: " + join(s.choices));
        break;
      }
      case ParamType::StringList:
        if (auto* str = std::get_if<std::string>(&v)) v = std::vector<std::string>{*str};
        if (v.index() != 4) throw wrong("a list of strings");
        break;
      case ParamType::Vec3:
      case ParamType::Lua:
        break;  // the scene function checks the form (lua/builder_functions.cpp)
    }
    if (s.type == ParamType::Int || s.type == ParamType::Real) {
      const double x =
          s.type == ParamType::Int ? double(std::get<std::int64_t>(v)) : std::get<double>(v);
      const std::string u = s.unit.empty() ? "" : " " + s.unit;
      if (s.min && x < *s.min)
        throw ConfigError(label + " = " + format_real(x) + u + " is below its minimum " +
                          format_real(*s.min) + u);
      if (s.max && x > *s.max)
        throw ConfigError(label + " = " + format_real(x) + u + " is above its maximum " +
                          format_real(*s.max) + u);
    }
    table.set(s.name, std::move(v));
  }
  return table;
}

ParamSpec p_bool(std::string name, bool def, std::string doc) {
  return {std::move(name), ParamType::Bool, "", ParamValue(def), {}, {}, {}, std::move(doc)};
}
ParamSpec p_int(std::string name, std::optional<std::int64_t> def, std::optional<double> min,
                std::optional<double> max, std::string unit, std::string doc) {
  std::optional<ParamValue> d;
  if (def) d = ParamValue(*def);
  return {std::move(name), ParamType::Int, std::move(unit), d, min, max, {}, std::move(doc)};
}
ParamSpec p_real(std::string name, std::optional<double> def, std::optional<double> min,
                 std::optional<double> max, std::string unit, std::string doc) {
  std::optional<ParamValue> d;
  if (def) d = ParamValue(*def);
  return {std::move(name), ParamType::Real, std::move(unit), d, min, max, {}, std::move(doc)};
}
ParamSpec p_choice(std::string name, std::string def, std::vector<std::string> choices,
                   std::string doc) {
  return {std::move(name),    ParamType::Choice, "", ParamValue(std::move(def)), {}, {},
          std::move(choices), std::move(doc)};
}
ParamSpec p_string(std::string name, std::optional<std::string> def, std::string doc) {
  std::optional<ParamValue> d;
  if (def) d = ParamValue(*def);
  return {std::move(name), ParamType::String, "", d, {}, {}, {}, std::move(doc)};
}
ParamSpec p_list(std::string name, std::vector<std::string> def, std::string doc) {
  return {std::move(name), ParamType::StringList, "", ParamValue(std::move(def)), {}, {}, {},
          std::move(doc)};
}

ParamSpec p_vec3(std::string name, std::string def, std::string unit, std::string doc,
                 bool optional) {
  std::optional<ParamValue> d;
  if (!def.empty()) d = ParamValue(std::move(def));
  return {std::move(name), ParamType::Vec3, std::move(unit), d, {}, {}, {},
          std::move(doc),  optional};
}
ParamSpec p_lua(std::string name, std::string def, std::string doc, bool optional) {
  std::optional<ParamValue> d;
  if (!def.empty()) d = ParamValue(std::move(def));
  return {std::move(name), ParamType::Lua, "", d, {}, {}, {}, std::move(doc), optional};
}

}  // namespace mdsph
