// params{ name = default | {default, unit =, doc =} }: the scene's declared parameters, with
// --set overrides from the command line.
#include <cmath>
#include <cstdlib>

#include "lua/binding.hpp"

namespace mdsph::lua {

namespace {

int l_params(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    LValue t = table_arg(L, "params");
    if (!t.array.empty()) throw ConfigError("params takes named entries: params{ name = default }");
    lua_createtable(L, 0, int(t.fields.size()));
    for (auto& [name, spec] : t.fields) {
      DeclaredParam p;
      p.name = name;
      LValue def = spec;
      if (spec.type == LValue::Table) {  // { default, unit = "...", doc = "..." }
        if (spec.array.size() != 1)
          throw ConfigError("params: '" + name +
                            "' = { default, unit = ..., doc = ... } needs one default");
        def = spec.array[0];
        for (auto& [k, v] : spec.fields) {
          if (k != "unit" && k != "doc")
            throw ConfigError("params: '" + name + "': unknown key '" + k +
                              "'; valid keys: unit, doc");
          if (v.type != LValue::String)
            throw ConfigError("params: '" + name + "': " + k + " must be a string");
          (k == "unit" ? p.unit : p.doc) = v.s;
        }
      }
      for (const auto& d : ld.out->params)
        if (d.name == name) throw ConfigError("params: '" + name + "' is declared twice");
      switch (def.type) {
        case LValue::Bool:
          p.fallback = def.b;
          break;
        case LValue::Int:
          p.fallback = def.i;
          break;
        case LValue::Real:
          p.fallback = def.d;
          break;
        case LValue::String:
          p.fallback = def.s;
          break;
        default:
          throw ConfigError("params: default of '" + name +
                            "' must be a boolean, number or string");
      }
      p.value = p.fallback;
      auto set = ld.options->sets.find(name);
      if (set != ld.options->sets.end()) {
        ld.sets_used[name] = true;
        const std::string& s = set->second;
        const std::string bad = "--set " + name + "=" + s + ": ";
        char* end = nullptr;
        switch (def.type) {
          case LValue::Bool:
            if (s == "true")
              p.value = true;
            else if (s == "false")
              p.value = false;
            else
              throw ConfigError(bad + "expected true or false");
            break;
          case LValue::Int: {
            const long long v = std::strtoll(s.c_str(), &end, 10);
            if (s.empty() || *end != '\0') throw ConfigError(bad + "expected an integer");
            p.value = std::int64_t(v);
            break;
          }
          case LValue::Real: {
            const double v = std::strtod(s.c_str(), &end);
            if (s.empty() || *end != '\0' || !std::isfinite(v))
              throw ConfigError(bad + "expected a number" +
                                (p.unit.empty() ? "" : " in " + p.unit));
            p.value = v;
            break;
          }
          default:
            p.value = s;
            break;
        }
      }
      lua_pushlstring(L, name.data(), name.size());
      switch (p.value.index()) {
        case 0:
          lua_pushboolean(L, std::get<bool>(p.value));
          break;
        case 1:
          lua_pushinteger(L, std::get<std::int64_t>(p.value));
          break;
        case 2:
          lua_pushnumber(L, std::get<double>(p.value));
          break;
        default: {
          const auto& s = std::get<std::string>(p.value);
          lua_pushlstring(L, s.data(), s.size());
        }
      }
      lua_rawset(L, -3);
      ld.out->params.push_back(std::move(p));
    }
    return 1;
  });
}

}  // namespace

void register_params(lua_State* L) {
  lua_pushcfunction(L, l_params);
  lua_setglobal(L, "params");
}

}  // namespace mdsph::lua
