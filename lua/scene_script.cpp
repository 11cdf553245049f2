// load_scene: run a scene script in a fresh, sandboxed Lua state (the prelude first, then the
// scene with strict globals), then the whole-scene checks. The scene functions live in
// lua/scene_params.cpp, lua/builder_functions.cpp and lua/engine_functions.cpp.
#include "lua/scene_script.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include "engine/build/setup_checks.hpp"
#include "engine/core/input_file.hpp"
#include "engine/core/registry.hpp"
#include "engine/core/units.hpp"
#include "engine/material/presets.hpp"
#include "lua/binding.hpp"

namespace mdsph::lua {
extern const char* const kPreludeSource;
}

namespace mdsph {

using namespace lua;

namespace {

// __index of the global table: reading an undefined global is an error, not nil.
int l_strict_index(lua_State* L) {
  return guarded_at_caller(L, [&]() -> int {
    const std::string key = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "?";
    std::string engines;
    for (const auto& n : Registry::instance().names()) engines += (engines.empty() ? "" : ", ") + n;
    if (!key.empty() && std::isupper(static_cast<unsigned char>(key[0])))
      throw ConfigError("unknown engine '" + key + "'; valid engines: " + engines);
    throw ConfigError(
        "unknown name '" + key +
        "' (not a local variable, an mdsph function or an engine; engines: " + engines + ")");
  });
}

// error(x) with x not a string (a table, nil, a number...): name the scene line and the type
// instead of printing a table address. Strings already carry their file:line. The message is
// built in C++ and copied out before the one Lua call that may raise (the binding's rule).
int message_handler(lua_State* L) {
  const int t = lua_type(L, 1);
  if (t == LUA_TSTRING) {
    // A Lua error inside a prelude helper ("prelude:123: attempt to ...") belongs to the line of
    // the scene that called the helper: the first Lua frame outside the prelude, with the name
    // of the helper it called.
    std::size_t len = 0;
    const char* m = lua_tolstring(L, 1, &len);
    const std::string_view msg(m, len);
    constexpr std::string_view kPrelude = "prelude:";
    if (msg.substr(0, kPrelude.size()) != kPrelude) return 1;
    const std::size_t colon = msg.find(": ", kPrelude.size());
    if (colon == std::string_view::npos) return 1;
    char text[4096];
    {
      std::string helper;
      lua_Debug ar;
      for (int level = 0; lua_getstack(L, level, &ar); ++level) {
        if (!lua_getinfo(L, "Sn", &ar)) continue;
        if (ar.source && ar.source[0] == '@') break;
        if (ar.source && std::string_view(ar.source) == "=prelude" && ar.name) helper = ar.name;
      }
      std::string rest(msg.substr(colon + 2));
      if (!helper.empty() && rest.rfind(helper + ":", 0) != 0) rest = helper + ": " + rest;
      std::snprintf(text, sizeof text, "%s: %s", caller_location(L).c_str(), rest.c_str());
    }
    lua_pushstring(L, text);
    return 1;
  }
  char text[4096];
  {
    std::ostringstream os;
    os << scene_location(L) << ": the scene raised an error with "
       << (t == LUA_TNIL ? std::string("nil") : std::string("a ") + lua_typename(L, t))
       << " instead of a message; write error(\"what went wrong\")";
    if (t == LUA_TNUMBER) os << " (the value was " << lua_tonumber(L, 1) << ")";
    if (t == LUA_TBOOLEAN)
      os << " (the value was " << (lua_toboolean(L, 1) ? "true" : "false") << ")";
    std::snprintf(text, sizeof text, "%s", os.str().c_str());
  }
  lua_pushstring(L, text);
  return 1;
}

struct LuaState {
  lua_State* L = luaL_newstate();
  ~LuaState() {
    if (L) lua_close(L);
  }
};

void set_number(lua_State* L, const char* key, double value) {
  lua_pushnumber(L, value);
  lua_setfield(L, -2, key);
}

// The global `mdsph_constants` = { units, lj_aluminium, materials }, from the C++ constants; the
// prelude copies them into its tables. Stresses of a preset are multiplied by units.GPa exactly
// as a scene would write them (311.1 * units.GPa).
void push_constants(lua_State* L) {
  lua_createtable(L, 0, 3);
  lua_createtable(L, 0, int(units::kUnitTable.size()));
  for (const auto& u : units::kUnitTable) set_number(L, u.name, u.value);
  lua_setfield(L, -2, "units");
  using material::LJAluminium;
  lua_createtable(L, 0, 8);
  set_number(L, "epsilon", LJAluminium::epsilon);
  set_number(L, "sigma", LJAluminium::sigma);
  set_number(L, "cutoff", LJAluminium::cutoff);
  set_number(L, "mass", LJAluminium::mass);
  set_number(L, "a0", LJAluminium::a0);
  set_number(L, "atomic_volume", LJAluminium::atomic_volume);
  set_number(L, "rho0", LJAluminium::rho0());
  set_number(L, "spacing", LJAluminium::spacing());
  lua_setfield(L, -2, "lj_aluminium");
  lua_createtable(L, 0, int(material::material_presets().size()));
  for (const auto& preset : material::material_presets()) {
    const auto fields = material::preset_fields(preset);
    lua_createtable(L, 0, int(fields.size()));
    for (const auto& f : fields) {
      if (const auto* s = std::get_if<std::string>(&f.value)) {
        lua_pushlstring(L, s->data(), s->size());
        lua_setfield(L, -2, f.key.c_str());
      } else {
        const double v = std::get<double>(f.value);
        set_number(L, f.key.c_str(), f.unit == "GPa" ? v * units::kGPa : v);
      }
    }
    lua_setfield(L, -2, preset.name);
  }
  lua_setfield(L, -2, "materials");
  lua_setglobal(L, "mdsph_constants");
}

}  // namespace

LoadedScene load_scene(const std::string& path, const SceneOptions& options) {
  LoadedScene out;
  Loader ld;
  ld.path = path;
  ld.options = &options;
  ld.out = &out;
  out.scene->scene_file = path;

  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError("the scene file '" + path +
                      "' is a directory; give the path of a scene script (.lua)");
  require_regular_file(path, "the scene file");
  ld.lua_roots = lua_roots(path, options);
  ld.trust_scene = options.trust_scene;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot open scene file '" + path + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string source = buf.str();

  LuaState state;
  lua_State* L = state.L;
  if (!L) throw std::runtime_error("cannot create a Lua state");
  // Safe standard libraries only: no io/os access from scenes beyond what mdsph offers.
  luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
  luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
  luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
  lua_settop(L, 0);
  // dofile, loadfile and load are replaced by the sandbox's (lua/sandbox.cpp, the prelude).
  lua_pushlightuserdata(L, &ld);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &kEngineMeta);
  luaL_newmetatable(L, kEngineMeta);
  lua_pop(L, 1);

  // The `unset` marker of params{} (a parameter declared without a default).
  luaL_newmetatable(L, kUnsetMeta);
  lua_pushcfunction(L, [](lua_State* S) -> int {
    lua_pushliteral(S, "unset");
    return 1;
  });
  lua_setfield(L, -2, "__tostring");
  lua_pop(L, 1);
  lua_newuserdatauv(L, 0, 0);
  luaL_setmetatable(L, kUnsetMeta);
  lua_setglobal(L, "unset");
  push_constants(L);
  register_params(L);
  register_builders(L);
  register_engines(L);
  register_sandbox(L);
  if (luaL_loadbufferx(L, lua::kPreludeSource, std::strlen(lua::kPreludeSource), "=prelude", "t") ||
      lua_pcall(L, 0, 0, 0))
    throw std::logic_error(std::string("prelude failed: ") + lua_tostring(L, -1));
  // Strict globals from here on: the scene cannot read names that do not exist.
  lua_pushglobaltable(L);
  lua_createtable(L, 0, 1);
  lua_pushcfunction(L, l_strict_index);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
  lua_pop(L, 1);

  lua_pushcfunction(L, message_handler);
  const std::string chunk = "@" + path;
  if (luaL_loadbufferx(L, source.data(), source.size(), chunk.c_str(), "t") != LUA_OK)
    throw ConfigError(lua_tostring(L, -1));
  if (lua_pcall(L, 0, 0, 1) != LUA_OK) {
    const char* msg = lua_tostring(L, -1);
    throw ConfigError(msg ? msg : "error in scene");
  }
  read_back_params(L);

  // Whole-scene checks, reported at the scene file.
  for (const auto& [name, value] : options.sets)
    if (!ld.sets_used.count(name)) {
      std::string declared;
      for (const auto& p : out.params) declared += (declared.empty() ? "" : ", ") + p.name;
      throw ConfigError("--set " + name + ": the scene does not declare a parameter '" + name +
                            "'; declared parameters: " + (declared.empty() ? "(none)" : declared),
                        path);
    }
  if (!ld.simulation_set)
    throw ConfigError("the scene never calls simulation{ dt = ..., steps = ... }", path);
  if (!ld.engines_set) throw ConfigError("the scene never calls engines{ ... }", path);
  if (!ld.box_set)
    throw ConfigError(
        "the scene defines no box: call box{...}, read_xyz{...} or read_lammps_data{...}", path);
  for (std::size_t k = 0; k < ld.created.size(); ++k)
    if (ld.created[k])
      throw ConfigError(ld.created[k]->name() + " is created but not listed in engines{...}",
                        ld.created_at[k]);
  try {
    check_initial_positions(*out.scene, [&](std::int64_t id) {
      for (const auto& b : ld.built)
        if (id >= b.first && id < b.end) return b.what;
      return std::string();
    });
  } catch (const ConfigError& e) {
    throw ConfigError(e.what(), path);
  }
  if (options.steps) {
    if (*options.steps < 0) throw ConfigError("--steps must be >= 0");
    out.steps = *options.steps;
  }
  return out;
}

}  // namespace mdsph
