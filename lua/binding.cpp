// The Lua value conversion and the guard shared by every scene function.
#include "lua/binding.hpp"

#include <cstdio>

namespace mdsph::lua {

LValue to_value(lua_State* L, int idx, int depth) {
  idx = lua_absindex(L, idx);
  LValue v;
  switch (lua_type(L, idx)) {
    case LUA_TNIL:
      v.type = LValue::Nil;
      break;
    case LUA_TBOOLEAN:
      v.type = LValue::Bool, v.b = lua_toboolean(L, idx);
      break;
    case LUA_TNUMBER:
      if (lua_isinteger(L, idx))
        v.type = LValue::Int, v.i = lua_tointegerx(L, idx, nullptr);
      else
        v.type = LValue::Real, v.d = lua_tonumberx(L, idx, nullptr);
      break;
    case LUA_TSTRING: {
      std::size_t len = 0;
      const char* p = lua_tolstring(L, idx, &len);
      v.type = LValue::String, v.s.assign(p, len);
      break;
    }
    case LUA_TTABLE: {
      if (depth > 8) throw ConfigError("tables nested too deeply");
      v.type = LValue::Table;
      const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, idx));
      for (lua_Integer k = 1; k <= n; ++k) {
        lua_rawgeti(L, idx, k);
        v.array.push_back(to_value(L, -1, depth + 1));
        lua_pop(L, 1);
      }
      lua_pushnil(L);
      while (lua_next(L, idx) != 0) {
        if (lua_type(L, -2) == LUA_TSTRING) {
          v.fields[lua_tostring(L, -2)] = to_value(L, -1, depth + 1);
        } else if (lua_type(L, -2) == LUA_TNUMBER && lua_isinteger(L, -2)) {
          const lua_Integer k = lua_tointegerx(L, -2, nullptr);
          if (k < 1 || k > n) {
            lua_pop(L, 2);
            throw ConfigError("table has a numeric key " + std::to_string(k) +
                              " outside its list part");
          }
        } else {
          lua_pop(L, 2);
          throw ConfigError("table keys must be names or list positions");
        }
        lua_pop(L, 1);
      }
      break;
    }
    case LUA_TUSERDATA:
      v.type = luaL_testudata(L, idx, kUnsetMeta) ? LValue::Unset : LValue::Other;
      break;
    default:
      v.type = LValue::Other;
      break;
  }
  return v;
}

Loader& loader(lua_State* L) {
  lua_rawgetp(L, LUA_REGISTRYINDEX, &kEngineMeta);
  auto* ld = static_cast<Loader*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return *ld;
}

std::string scene_location(lua_State* L) {
  const std::string source = "@" + loader(L).path;
  lua_Debug ar;
  for (int level = 0; lua_getstack(L, level, &ar); ++level) {
    if (!lua_getinfo(L, "Sl", &ar)) continue;
    if (ar.source && source == ar.source && ar.currentline > 0)
      return loader(L).path + ":" + std::to_string(ar.currentline);
  }
  return loader(L).path;
}

LValue table_arg(lua_State* L, const char* fn) {
  if (lua_gettop(L) != 1 || lua_type(L, 1) != LUA_TTABLE)
    throw ConfigError(std::string(fn) + " expects one table argument: " + fn +
                      "{ key = value, ... }");
  return to_value(L, 1);
}

ParamValue to_param_value(const LValue& v, const std::string& owner, const std::string& key) {
  switch (v.type) {
    case LValue::Bool:
      return v.b;
    case LValue::Int:
      return v.i;
    case LValue::Real:
      return v.d;
    case LValue::String:
      return v.s;
    case LValue::Table: {
      std::vector<std::string> list;
      for (const auto& e : v.array) {
        if (e.type != LValue::String || !v.fields.empty())
          throw ConfigError(owner + ": parameter '" + key + "' must be a list of strings");
        list.push_back(e.s);
      }
      return list;
    }
    default:
      throw ConfigError(owner + ": parameter '" + key + "' has an unsupported type");
  }
}

ParamValue to_param_value(const LValue& v, const std::string& owner, const std::string& key,
                          const ParamSchema& schema) {
  const ParamSpec* spec = nullptr;
  for (const auto& s : schema)
    if (s.name == key) spec = &s;
  if (!spec || spec->type != ParamType::String || v.type != LValue::Table || !v.fields.empty() ||
      v.array.empty())
    return to_param_value(v, owner, key);
  std::string text;
  char buf[40];
  for (const auto& row : v.array) {
    if (row.type != LValue::Table || !row.fields.empty())
      throw ConfigError(owner + ": parameter '" + key +
                        "' must be a string or a table of rows of numbers, e.g. {{1, 0, 0}, "
                        "{0, 1, 0}, {0, 0, 1}}");
    if (!text.empty()) text += ", ";
    bool first = true;
    for (const auto& e : row.array) {
      if (e.type != LValue::Int && e.type != LValue::Real)
        throw ConfigError(owner + ": parameter '" + key + "': the rows must hold numbers, got " +
                          e.type_name());
      std::snprintf(buf, sizeof buf, "%.17g", e.type == LValue::Int ? double(e.i) : e.d);
      if (!first) text += ' ';
      text += buf;
      first = false;
    }
  }
  return text;
}

}  // namespace mdsph::lua
