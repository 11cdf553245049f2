// What a scene can reach: dofile and loadfile read regular .lua files only, and only under the
// scene's own folder, the shipped scenes' folders and the folders of --lua-path (anywhere with
// --trust-scene), compared as canonical paths so that `..` and symbolic links cannot lead out;
// every chunk is Lua source text (a precompiled binary chunk is refused: Lua does not verify
// them). The prelude wraps `load` the same way and builds dofile and load_material on the
// hidden functions registered here (mdsph_sandbox, removed from the globals by the prelude).
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/app/build_info.hpp"
#include "engine/core/input_file.hpp"
#include "engine/material/material_params.hpp"
#include "lua/binding.hpp"

namespace mdsph {

namespace fs = std::filesystem;

std::vector<LuaRoot> lua_roots(const std::string& scene_path, const SceneOptions& options) {
  std::vector<LuaRoot> roots;
  auto add = [&roots](const fs::path& dir, const std::string& why) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(fs::absolute(dir, ec), ec);
    if (ec) return;
    for (const auto& r : roots)
      if (r.dir == c) return;
    roots.push_back({c, why});
  };
  const fs::path scene(scene_path);
  add(scene.has_parent_path() ? scene.parent_path() : fs::path("."), "the scene's folder");
  for (const auto& d : shipped_scene_dirs()) add(d, "shipped scenes");
  for (const auto& d : options.lua_paths) {
    std::error_code ec;
    if (!fs::is_directory(d, ec))
      throw ConfigError("--lua-path '" + d + "' is " +
                        (fs::exists(d, ec) ? "not a folder" : std::string("missing")) +
                        ": give a folder whose .lua files a scene may read");
    add(d, "--lua-path");
  }
  return roots;
}

namespace lua {

namespace {

// Whether the canonical path `p` lies in the canonical folder `root` (or is it).
bool inside(const fs::path& p, const fs::path& root) {
  auto q = p.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++q) {
    if (r->empty()) continue;  // a trailing separator
    if (q == p.end() || *q != *r) return false;
  }
  return true;
}

std::string roots_text(const Loader& ld) {
  std::string s;
  for (const auto& r : ld.lua_roots)
    s += (s.empty() ? "" : ", ") + r.dir.string() + " (" + r.why + ")";
  return s.empty() ? std::string("(none)") : s;
}

// The text of the Lua file `name` for the scene function `fn`, after the sandbox's checks:
// ConfigError when the file is not a .lua file, lies outside the allowed folders, is missing or
// not a regular file, or holds a precompiled chunk.
std::string read_lua_file(lua_State* L, const std::string& fn, const std::string& name) {
  const Loader& ld = loader(L);
  if (name.empty()) throw ConfigError(fn + ": give the name of a .lua file");
  std::error_code ec;
  const fs::path canon = fs::weakly_canonical(fs::absolute(fs::path(name), ec), ec);
  if (fs::path(name).extension() != ".lua")
    throw ConfigError(fn + ": '" + name +
                      "' is not a .lua file; a scene loads Lua source files (*.lua) only");
  if (canon.extension() != ".lua")
    throw ConfigError(fn + ": '" + name + "' leads to " + canon.string() +
                      ", not a .lua file; a scene loads Lua source files (*.lua) only");
  if (!ld.trust_scene) {
    bool ok = false;
    for (const auto& r : ld.lua_roots) ok = ok || inside(canon, r.dir);
    if (!ok)
      throw ConfigError(fn + ": '" + name + "' (" + canon.string() +
                        ") is outside the folders a scene may read: " + roots_text(ld) +
                        "; give --lua-path DIR to allow another folder (or --trust-scene to "
                        "allow any)");
  }
  // The file checked and read is the canonical path that was compared (not `name` again).
  const std::string file = canon.empty() ? name : canon.string();
  if (const std::string kind = input_file_kind(file); kind == "missing")
    throw ConfigError(fn + ": cannot open Lua file '" + name + "': no such file");
  else if (!kind.empty())
    throw ConfigError(fn + ": Lua file '" + name + "' is " + kind +
                      ": regular files only (give the path of a file)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(fn + ": cannot open Lua file '" + name + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  // As luaL_loadfile: a first line starting with # (#!/usr/bin/lua) is skipped (its newline
  // kept, so the line numbers stay).
  if (!text.empty() && text[0] == '#') text.erase(0, std::min(text.find('\n'), text.size()));
  if (!text.empty() && text[0] == LUA_SIGNATURE[0])
    throw ConfigError(fn + ": '" + name +
                      "' is a precompiled (binary) Lua chunk; a scene loads Lua source text only");
  return text;
}

// loadfile(name [, mode [, env]]) with upvalue 1 the name of the function the scene called
// ("loadfile", "dofile", "load_material"). A chunk, or nil and the message (with the scene's
// file:line) for a syntax error; a file the sandbox refuses raises.
int l_loadfile(lua_State* L) {
  return guarded_at_caller(L, [&]() -> int {
    const std::string fn = lua_tostring(L, lua_upvalueindex(1));
    if (lua_type(L, 1) != LUA_TSTRING)
      throw ConfigError(fn + ": give the file name as a string, got " +
                        lua_typename(L, lua_type(L, 1)));
    const std::string name = lua_tostring(L, 1);
    if (!lua_isnoneornil(L, 2)) {
      const char* mode = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "";
      if (std::string(mode) != "t" && std::string(mode) != "bt" && std::string(mode) != "tb")
        throw ConfigError(fn + ": mode '" + mode +
                          "' is not allowed; a scene loads Lua source text only (mode \"t\")");
    }
    const bool env = !lua_isnone(L, 3);
    const std::string text = read_lua_file(L, fn, name);
    const std::string chunk = "@" + name;
    if (luaL_loadbufferx(L, text.data(), text.size(), chunk.c_str(), "t") != LUA_OK) {
      const std::string msg = caller_location(L) + ": " + fn + ": " +
                              (lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot load");
      lua_pushnil(L);
      lua_pushlstring(L, msg.data(), msg.size());
      return 2;
    }
    if (env) {
      lua_pushvalue(L, 3);
      if (!lua_setupvalue(L, -2, 1)) lua_pop(L, 1);
    }
    return 1;
  });
}

// raise(message): the error of a prelude helper, at the first Lua frame outside the prelude.
int l_raise(lua_State* L) {
  {
    const char* m = lua_type(L, 1) == LUA_TSTRING ? lua_tostring(L, 1) : "error";
    const std::string message = caller_location(L) + ": " + m;
    lua_pushlstring(L, message.data(), message.size());
  }
  return lua_error(L);
}

// check_material(table, file): the material of a material file, checked whole against the
// material schema (material/material_params.hpp) as SPHStress and TLSPH check it.
int l_check_material(lua_State* L) {
  return guarded_at_caller(L, [&]() -> int {
    const std::string file = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "?";
    const std::string owner = "material file '" + file + "'";
    if (lua_type(L, 1) != LUA_TTABLE)
      throw ConfigError(owner + " must return a table of material parameters, got " +
                        std::string(lua_typename(L, lua_type(L, 1))) +
                        "; e.g. return { E = 70 * "
                        "units.GPa, nu = 0.3, hardening = \"none\" }");
    const LValue t = to_value(L, 1);
    if (!t.array.empty())
      throw ConfigError(owner + " must return named parameters (E = ..., nu = ...), not a list");
    std::map<std::string, ParamValue> given;
    const ParamSchema schema = material::j2_schema();
    for (const auto& [k, v] : t.fields) given[k] = to_param_value(v, owner, k, schema);
    const ParamTable p = validate_params(schema, given, owner);
    (void)material::j2_from_params(p, owner);
    return 0;
  });
}

}  // namespace

std::string caller_location(lua_State* L) {
  lua_Debug ar;
  for (int level = 0; lua_getstack(L, level, &ar); ++level) {
    if (!lua_getinfo(L, "Sl", &ar)) continue;
    if (ar.source && ar.source[0] == '@' && ar.currentline > 0)
      return std::string(ar.source + 1) + ":" + std::to_string(ar.currentline);
  }
  return scene_location(L);
}

void register_sandbox(lua_State* L) {
  lua_pushstring(L, "loadfile");
  lua_pushcclosure(L, l_loadfile, 1);
  lua_setglobal(L, "loadfile");
  lua_createtable(L, 0, 5);
  for (const char* fn : {"dofile", "load_material"}) {
    lua_pushstring(L, fn);
    lua_pushcclosure(L, l_loadfile, 1);
    lua_setfield(L, -2, (std::string("loadfile_") + fn).c_str());
  }
  lua_pushcfunction(L, l_raise);
  lua_setfield(L, -2, "raise");
  lua_pushcfunction(L, l_check_material);
  lua_setfield(L, -2, "check_material");
  lua_setglobal(L, "mdsph_sandbox");
}

}  // namespace lua
}  // namespace mdsph
