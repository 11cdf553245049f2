// params{...}: the scene's declared parameters, their presets and their --set overrides.
//
//   local p = params {
//     name = default,                                     -- type from the default
//     name = { default, unit = "Å", doc = "...", choices = { "a", "b" } },
//     name = { unset, type = "number", unit = "Å", doc = "..." },   -- no default (nil also works)
//     presets = { selector = { choice = { name = value, ... }, ... }, ... },
//     renamed = { old_name = "what to write instead" },
//   }
//
// Precedence: --set NAME=VALUE, then the preset chosen by a selector parameter (a parameter with
// choices whose final value names a preset), then the default. An unset parameter that nothing
// fills is nil in the scene. The table params{} returns is read back after the scene has run, so
// `mdsph plan` prints the values the run uses, including ones the scene derives (source "scene").
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "lua/binding.hpp"

namespace mdsph::lua {

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The declared type of a parameter, as the LValue type its values must have.
LValue::Type type_from_name(const std::string& owner, const std::string& t) {
  if (t == "boolean") return LValue::Bool;
  if (t == "integer") return LValue::Int;
  if (t == "number") return LValue::Real;
  if (t == "string") return LValue::String;
  throw ConfigError(owner + ": type = \"" + t +
                    "\" is not valid; valid types: boolean, integer, number, string");
}

const char* type_word(LValue::Type t) {
  switch (t) {
    case LValue::Bool:
      return "a boolean";
    case LValue::Int:
      return "an integer";
    case LValue::Real:
      return "a number";
    default:
      return "a string";
  }
}

// A Lua value of the parameter's type as a ParamValue; integers are accepted for numbers.
ParamValue to_param(const std::string& owner, LValue::Type type, const LValue& v) {
  if (type == LValue::Real && v.is_number()) {
    if (!std::isfinite(v.number()))
      throw ConfigError(owner + " is " + (std::isnan(v.number()) ? "NaN" : "infinite") +
                        ": NaN and infinite values are not allowed; give a finite number");
    return v.number();
  }
  if (type == LValue::Int && v.type == LValue::Real && std::floor(v.d) == v.d)
    return std::int64_t(v.d);
  if (v.type != type)
    throw ConfigError(owner + " must be " + type_word(type) + ", got " + v.type_name());
  switch (type) {
    case LValue::Bool:
      return v.b;
    case LValue::Int:
      return v.i;
    default:
      return v.s;
  }
}

ParamValue parse_set(const DeclaredParam& p, LValue::Type type, const std::string& s) {
  const std::string bad = "--set " + p.name + "=" + s + ": ";
  char* end = nullptr;
  switch (type) {
    case LValue::Bool:
      if (s == "true") return true;
      if (s == "false") return false;
      throw ConfigError(bad + "expected true or false");
    case LValue::Int: {
      const long long v = std::strtoll(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0') throw ConfigError(bad + "expected an integer");
      return std::int64_t(v);
    }
    case LValue::Real: {
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0')
        throw ConfigError(bad + "expected a number" + (p.unit.empty() ? "" : " in " + p.unit));
      if (!std::isfinite(v))
        throw ConfigError(bad + "NaN and infinite values are not allowed; give a finite number" +
                          (p.unit.empty() ? "" : " in " + p.unit));
      return v;
    }
    default:
      return s;
  }
}

// The value as written in a scene or on the command line (strings without quotes).
std::string plain(const ParamValue& v) {
  return v.index() == 3 ? std::get<std::string>(v) : to_string(v);
}

void check_choice(const DeclaredParam& p, const ParamValue& v, const std::string& what) {
  if (p.choices.empty()) return;
  const std::string s = plain(v);
  if (std::find(p.choices.begin(), p.choices.end(), s) == p.choices.end())
    throw ConfigError(what + ": " + p.name + " = " + s +
                      " is not valid; valid values: " + join(p.choices));
}

void push_value(lua_State* L, const ParamValue& v) {
  switch (v.index()) {
    case 0:
      lua_pushboolean(L, std::get<bool>(v));
      break;
    case 1:
      lua_pushinteger(L, std::get<std::int64_t>(v));
      break;
    case 2:
      lua_pushnumber(L, std::get<double>(v));
      break;
    default: {
      const auto& s = std::get<std::string>(v);
      lua_pushlstring(L, s.data(), s.size());
    }
  }
}

struct Declared {
  DeclaredParam p;
  LValue::Type type = LValue::Nil;
};

// One parameter entry: a plain default, or { default | unset | nothing, unit, doc, choices, type }.
Declared parse_spec(const std::string& name, const LValue& spec) {
  Declared d;
  d.p.name = name;
  const std::string owner = "params: '" + name + "'";
  std::optional<LValue> def;
  std::optional<LValue::Type> declared_type;
  if (spec.type == LValue::Table) {
    if (spec.array.size() > 1)
      throw ConfigError(owner + " = { default, unit = ..., doc = ... } takes one default");
    if (spec.array.size() == 1 && spec.array[0].type != LValue::Unset) def = spec.array[0];
    for (const auto& [k, v] : spec.fields) {
      if (k == "unit" || k == "doc") {
        if (v.type != LValue::String) throw ConfigError(owner + ": " + k + " must be a string");
        (k == "unit" ? d.p.unit : d.p.doc) = v.s;
      } else if (k == "type") {
        if (v.type != LValue::String) throw ConfigError(owner + ": type must be a string");
        declared_type = type_from_name(owner, v.s);
      } else if (k == "replaced") {  // old values of a choice: old = "what to write instead"
        if (v.type != LValue::Table || !v.array.empty())
          throw ConfigError(owner + ": replaced must be a table old_value = \"what to use\"");
        for (const auto& [old, instead] : v.fields) {
          if (instead.type != LValue::String)
            throw ConfigError(owner + ": replaced." + old + " must be a string");
          d.p.replaced[old] = instead.s;
        }
      } else if (k == "choices") {
        if (v.type != LValue::Table || v.array.empty() || !v.fields.empty())
          throw ConfigError(owner + ": choices must be a list of strings");
        for (const auto& c : v.array) {
          if (c.type != LValue::String)
            throw ConfigError(owner + ": choices must be a list of strings");
          d.p.choices.push_back(c.s);
        }
      } else {
        throw ConfigError(
            owner + ": unknown key '" + k +
            "'; valid keys: unit, doc, type, choices, replaced (and the default first)");
      }
    }
  } else if (spec.type != LValue::Unset) {
    def = spec;
  }
  if (def) {
    if (def->type != LValue::Bool && def->type != LValue::Int && def->type != LValue::Real &&
        def->type != LValue::String)
      throw ConfigError(owner + ": the default must be a boolean, number or string, or unset");
    d.type = def->type;
    if (declared_type && *declared_type != d.type &&
        !(*declared_type == LValue::Real && def->type == LValue::Int))
      throw ConfigError(owner + ": the default is " + def->type_name() +
                        " but type = " + type_word(*declared_type));
    if (declared_type) d.type = *declared_type;
    d.p.fallback = to_param(owner, d.type, *def);
    d.p.has_fallback = true;
  } else if (declared_type) {
    d.type = *declared_type;
  } else if (!d.p.choices.empty()) {
    d.type = LValue::String;
  } else {
    throw ConfigError(owner + " has no default: give its type, e.g. { unset, type = \"number\" }");
  }
  if (!d.p.choices.empty() && d.type != LValue::String)
    throw ConfigError(owner + ": choices need a string parameter");
  if (d.p.has_fallback) check_choice(d.p, d.p.fallback, "params");
  return d;
}

int l_params(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    LValue t = table_arg(L, "params");
    if (!t.array.empty()) throw ConfigError("params takes named entries: params{ name = default }");
    std::vector<Declared> decl;
    for (const auto& [name, spec] : t.fields) {
      if (name == "presets" || name == "renamed") continue;
      for (const auto& d : ld.out->params)
        if (d.name == name) throw ConfigError("params: '" + name + "' is declared twice");
      decl.push_back(parse_spec(name, spec));
    }
    auto find = [&](const std::string& name) -> Declared* {
      for (auto& d : decl)
        if (d.p.name == name) return &d;
      return nullptr;
    };

    // Old spellings: naming one with --set is an error that says what to write instead.
    if (auto it = t.fields.find("renamed"); it != t.fields.end()) {
      if (it->second.type != LValue::Table || !it->second.array.empty())
        throw ConfigError("params: renamed must be a table old_name = \"what to use instead\"");
      for (const auto& [old, instead] : it->second.fields) {
        if (instead.type != LValue::String)
          throw ConfigError("params: renamed." + old + " must be a string");
        if (find(old)) throw ConfigError("params: '" + old + "' is both declared and renamed");
        if (ld.options->sets.count(old)) {
          ld.sets_used[old] = true;
          throw ConfigError("--set " + old + ": this parameter has been renamed; use " + instead.s);
        }
      }
    }

    // Defaults, then the --set values of selector parameters (they choose the presets).
    for (auto& d : decl) {
      if (d.p.has_fallback) {
        d.p.value = d.p.fallback;
        d.p.has_value = true;
        d.p.source = "default";
      } else {
        d.p.source = "unset";
      }
      auto set = ld.options->sets.find(d.p.name);
      if (set != ld.options->sets.end()) {
        ld.sets_used[d.p.name] = true;
        if (auto r = d.p.replaced.find(set->second); r != d.p.replaced.end())
          throw ConfigError("--set " + d.p.name + "=" + set->second +
                            ": this value has been replaced; use " + r->second);
        d.p.value = parse_set(d.p, d.type, set->second);
        check_choice(d.p, d.p.value, "--set " + d.p.name + "=" + set->second);
        d.p.has_value = true;
        d.p.source = "--set";
      }
    }

    // Presets: presets.selector[value] fills the parameters the user did not --set.
    if (auto it = t.fields.find("presets"); it != t.fields.end()) {
      if (it->second.type != LValue::Table || !it->second.array.empty())
        throw ConfigError("params: presets must be { selector = { value = { name = v, ... } } }");
      std::map<std::string, std::string> filled_by;
      for (const auto& [selector, table] : it->second.fields) {
        Declared* s = find(selector);
        if (!s || s->p.choices.empty())
          throw ConfigError("params: presets." + selector +
                            ": the selector must be a declared parameter with choices");
        if (table.type != LValue::Table || !table.array.empty())
          throw ConfigError("params: presets." + selector + " must be { value = { ... } }");
        for (const auto& [value, entries] : table.fields) {
          if (std::find(s->p.choices.begin(), s->p.choices.end(), value) == s->p.choices.end())
            throw ConfigError("params: presets." + selector + "." + value + ": '" + value +
                              "' is not a choice of " + selector + " (" + join(s->p.choices) + ")");
          if (entries.type != LValue::Table || !entries.array.empty())
            throw ConfigError("params: presets." + selector + "." + value +
                              " must be a table name = value");
          const bool chosen = s->p.has_value && plain(s->p.value) == value;
          for (const auto& [name, v] : entries.fields) {
            const std::string where = "params: presets." + selector + "." + value + "." + name;
            Declared* d = find(name);
            if (!d) throw ConfigError(where + ": no parameter '" + name + "' is declared");
            if (it->second.fields.count(name))
              throw ConfigError(where + ": a preset cannot set a selector");
            const ParamValue pv = to_param(where, d->type, v);
            check_choice(d->p, pv, where);
            if (!chosen || d->p.source == "--set") continue;
            if (auto f = filled_by.find(name); f != filled_by.end())
              throw ConfigError(where + ": '" + name + "' is also set by the preset " + f->second +
                                "; a parameter may come from one preset only");
            filled_by[name] = selector + "=" + value;
            d->p.value = pv;
            d->p.has_value = true;
            d->p.source = "preset " + selector + "=" + value;
          }
        }
      }
    }

    lua_createtable(L, 0, int(decl.size()));
    for (auto& d : decl) {
      if (d.p.has_value) {
        lua_pushlstring(L, d.p.name.data(), d.p.name.size());
        push_value(L, d.p.value);
        lua_rawset(L, -3);
      }
      ld.out->params.push_back(std::move(d.p));
    }
    // Keep the table: load_scene reads the final values back after the scene has run.
    lua_pushvalue(L, -1);
    ld.params_tables.push_back(luaL_ref(L, LUA_REGISTRYINDEX));
    return 1;
  });
}

}  // namespace

void register_params(lua_State* L) {
  lua_pushcfunction(L, l_params);
  lua_setglobal(L, "params");
}

void read_back_params(lua_State* L) {
  Loader& ld = loader(L);
  for (int ref : ld.params_tables) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
    for (auto& p : ld.out->params) {
      lua_pushlstring(L, p.name.data(), p.name.size());
      lua_rawget(L, -2);
      if (lua_isnil(L, -1)) {
        if (p.has_value) p.source = "scene (cleared)";
        p.has_value = false;
        lua_pop(L, 1);
        continue;
      }
      const LValue v = to_value(L, -1);
      lua_pop(L, 1);
      std::optional<ParamValue> now;
      if (v.type == LValue::Bool)
        now = v.b;
      else if (v.type == LValue::Int)
        now = p.has_value && p.value.index() == 2 ? ParamValue(double(v.i)) : ParamValue(v.i);
      else if (v.type == LValue::Real)
        now = v.d;
      else if (v.type == LValue::String)
        now = v.s;
      if (!now) continue;  // the scene put a table or a function there: not a parameter value
      if (!p.has_value || *now != p.value) {
        p.value = *now;
        p.has_value = true;
        p.source = "scene";
      }
    }
    lua_pop(L, 1);
  }
}

}  // namespace mdsph::lua
