// Internal header of the Lua binding (lua/*.cpp): the state of one scene load, the guard every C
// function runs in, and the Lua value type. Not for engines: only lua/ includes it.
//
// Conventions of the binding:
//  - every C function registered with Lua is wrapped in `guarded`, which turns C++ exceptions
//    into Lua errors *after* the catch block has ended and all C++ locals are destroyed, so no
//    exception and no destructor-owning frame is crossed by Lua's longjmp;
//  - inside guarded bodies only non-raising Lua API calls are used (lua_type, lua_to*x,
//    lua_rawget*, lua_next on plain tables), and errors are thrown as C++ exceptions;
//  - error locations come from the innermost stack frame that belongs to the scene file.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>
}

#include "engine/core/engine.hpp"
#include "engine/core/errors.hpp"
#include "lua/scene_script.hpp"

namespace mdsph::lua {

inline constexpr const char* kEngineMeta = "mdsph.engine";
// Metatable of the `unset` marker (params{}: a parameter without a default).
inline constexpr const char* kUnsetMeta = "mdsph.unset";

// A Lua value converted to C++ (tables recursively: array part and string keys).
struct LValue {
  enum Type { Nil, Bool, Int, Real, String, Table, Unset, Other } type = Nil;
  bool b = false;
  std::int64_t i = 0;
  double d = 0;
  std::string s;
  std::vector<LValue> array;
  std::map<std::string, LValue> fields;
  const char* type_name() const {
    switch (type) {
      case Nil:
        return "nil";
      case Bool:
        return "a boolean";
      case Int:
        return "an integer";
      case Real:
        return "a number";
      case String:
        return "a string";
      case Table:
        return "a table";
      case Unset:
        return "unset";
      default:
        return "an unsupported value";
    }
  }
  bool is_number() const { return type == Int || type == Real; }
  double number() const { return type == Int ? double(i) : d; }
};

// Convert the Lua value at stack index idx (tables recursively, to depth 8).
LValue to_value(lua_State* L, int idx, int depth = 0);

// A parameter value of `owner`'s key `key`: boolean, integer, number, string or list of strings.
ParamValue to_param_value(const LValue& v, const std::string& owner, const std::string& key);
// As to_param_value, with the parameter's schema: a table of rows of numbers given for a String
// parameter of `schema` (a matrix such as the cubic orientation {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}})
// becomes the text "r11 r12 r13, r21 r22 r23, ..." of its numbers (%.17g: exact), which the
// engine parses.
ParamValue to_param_value(const LValue& v, const std::string& owner, const std::string& key,
                          const ParamSchema& schema);

const std::vector<SceneFunction>& all_scene_functions();

// State of one scene load, reachable from every C function through the Lua registry.
struct Loader {
  std::string path;
  const SceneOptions* options = nullptr;
  LoadedScene* out = nullptr;
  std::vector<std::unique_ptr<Engine>> created;  // by userdata index
  std::vector<std::string> created_at;
  std::map<std::string, bool> sets_used;
  bool box_set = false, simulation_set = false, engines_set = false;
  std::string box_at, simulation_at;  // file:line of the call that set them
  // The particles each builder call created (ids first..end-1), for setup messages.
  struct Built {
    std::int64_t first = 0, end = 0;
    std::string what;  // "fcc{} at scene.lua:12"
  };
  std::vector<Built> built;
  Vec3 layer_spacing = Vec3::Zero();  // from the last lattice built
  std::vector<int> params_tables;     // registry references of the tables params{} returned
  std::vector<LuaRoot> lua_roots;     // where dofile/loadfile may read (lua_roots())
  bool trust_scene = false;           // --trust-scene: anywhere
};

// The Loader of the scene being loaded (kept in the Lua registry).
Loader& loader(lua_State* L);

// file:line of the innermost stack frame that runs scene code (skips C and prelude frames).
std::string scene_location(lua_State* L);
// file:line of the innermost Lua frame outside the prelude (the scene, or a file it loaded with
// dofile): where an error of a prelude helper belongs, however deeply helpers call each other.
std::string caller_location(lua_State* L);

// The sandboxed dofile/loadfile/load and the prelude's hidden helpers (lua/sandbox.cpp).
void register_sandbox(lua_State* L);

// The body's ConfigError (or other exception) as a Lua error placed at `where(L)`.
template <class Body, class Where>
int guarded_with(lua_State* L, Body&& body, Where&& where) {
  {
    std::string message;
    try {
      return body();
    } catch (const ConfigError& e) {
      message = e.message();
    } catch (const std::exception& e) {
      message = e.what();
    }
    message = where(L) + ": " + message;
    lua_pushlstring(L, message.data(), message.size());
  }  // every C++ local is gone before Lua unwinds
  return lua_error(L);
}

template <class Body>
int guarded(lua_State* L, Body&& body) {
  return guarded_with(L, std::forward<Body>(body), scene_location);
}

// As guarded, with the error placed at caller_location (the first Lua frame outside the
// prelude: a file the scene loaded with dofile names its own line).
template <class Body>
int guarded_at_caller(lua_State* L, Body&& body) {
  return guarded_with(L, std::forward<Body>(body), caller_location);
}

// The single table argument of a scene function `fn{ ... }`.
LValue table_arg(lua_State* L, const char* fn);

// Registration of the scene functions, one group per file.
void register_params(lua_State* L);    // params{}            (lua/scene_params.cpp)
void register_builders(lua_State* L);  // box{}, fcc{}, ...   (lua/builder_functions.cpp)
void register_engines(lua_State* L);   // engines{}, Name{}   (lua/engine_functions.cpp)
// After the scene has run: copy the final values of the params{} tables into LoadedScene::params.
void read_back_params(lua_State* L);

}  // namespace mdsph::lua
