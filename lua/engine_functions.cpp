// engines{...} and the engine constructors Name{...} (one per registered engine): parameters are
// validated against the engine's schema by the Registry; the engine remembers its file:line.
#include "engine/core/registry.hpp"
#include "lua/binding.hpp"

namespace mdsph::lua {

namespace {

int l_engines(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    if (ld.engines_set) throw ConfigError("engines{...} may be called only once");
    if (lua_gettop(L) != 1 || lua_type(L, 1) != LUA_TTABLE)
      throw ConfigError("engines expects a list: engines{ ForceReset{}, CellBinner{...}, ... }");
    // Entries are engines or plain lists of engines (a scene may build part of its list in a
    // variable and splice it in), nested to any depth.
    auto add_list = [&](auto& self, int t, const std::string& prefix) -> void {
      const lua_Integer n = lua_Integer(lua_rawlen(L, t));
      for (lua_Integer k = 1; k <= n; ++k) {
        lua_rawgeti(L, t, k);
        const std::string here = prefix + std::to_string(k);
        if (lua_type(L, -1) == LUA_TTABLE && !lua_getmetatable(L, -1)) {
          self(self, lua_gettop(L), here + ".");
          lua_pop(L, 1);
          continue;
        }
        if (lua_type(L, -1) == LUA_TTABLE) lua_pop(L, 1);  // the metatable pushed by the test
        auto* idx = static_cast<int*>(luaL_testudata(L, -1, kEngineMeta));
        lua_pop(L, 1);
        if (!idx)
          throw ConfigError("engines: entry " + here +
                            " is not an engine (write Name{...}, e.g. LJForce{})");
        if (!ld.created[*idx])
          throw ConfigError("engines: entry " + here + " (" + ld.created_at[*idx] +
                            ") is listed twice; create one engine per entry");
        ld.out->engines.push_back(std::move(ld.created[*idx]));
      }
    };
    add_list(add_list, 1, "");
    lua_pushnil(L);
    if (lua_next(L, 1) != 0 && !(lua_type(L, -2) == LUA_TNUMBER)) {
      lua_pop(L, 2);
      throw ConfigError("engines takes a list, not named keys");
    }
    lua_settop(L, 1);
    ld.engines_set = true;
    return 0;
  });
}

// Constructor for the engine named by upvalue 1: Name{ params } -> engine userdata.
int l_make_engine(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    const std::string name = lua_tostring(L, lua_upvalueindex(1));
    if (lua_gettop(L) > 1 || (lua_gettop(L) == 1 && lua_type(L, 1) != LUA_TTABLE))
      throw ConfigError(name + " expects a table of parameters: " + name + "{ key = value }");
    std::map<std::string, ParamValue> given;
    if (lua_gettop(L) == 1) {
      LValue t = to_value(L, 1);
      if (!t.array.empty())
        throw ConfigError(name + ": parameters are named (key = value), not a list");
      const EngineInfo* info = Registry::instance().find(name);
      for (auto& [k, v] : t.fields)
        given[k] = info ? to_param_value(v, name, k, info->schema) : to_param_value(v, name, k);
    }
    auto engine = Registry::instance().create(name, given);
    const std::string where = scene_location(L);
    engine->set_origin(where);
    ld.created.push_back(std::move(engine));
    ld.created_at.push_back(where);
    auto* idx = static_cast<int*>(lua_newuserdatauv(L, sizeof(int), 0));
    *idx = int(ld.created.size() - 1);
    luaL_setmetatable(L, kEngineMeta);
    return 1;
  });
}

}  // namespace

void register_engines(lua_State* L) {
  lua_pushcfunction(L, l_engines);
  lua_setglobal(L, "engines");
  for (const auto& name : Registry::instance().names()) {
    lua_pushstring(L, name.c_str());
    lua_pushcclosure(L, l_make_engine, 1);
    lua_setglobal(L, name.c_str());
  }
}

}  // namespace mdsph::lua
