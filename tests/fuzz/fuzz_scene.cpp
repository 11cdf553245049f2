// libFuzzer target: the scene loader (lua/scene_script.cpp) on arbitrary scene text, then the
// pipeline's setup checks in a dry run, as `mdsph plan` does them: no step runs and no file is
// written. Bad input must end in ConfigError; anything else is a finding.
//
// Limits, so that one input cannot run for long or take all memory:
//  - Lua: this file defines luaL_newstate, so the loader's call to it (linked statically from
//    mdsph_core) gets a state whose allocator refuses to go past kLuaMemory and whose count hook
//    raises an error after kLuaInstructions VM instructions (and on every instruction after
//    that, so pcall in the scene cannot swallow it). The prelude runs under the same cap.
//  - C++: __asan_default_options makes allocations above 256 MB return null (std::bad_alloc,
//    caught below: a scene asking for a billion particles is not a finding here).
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/core/pipeline.hpp"
#include "lua/scene_script.hpp"

extern "C" {
#include <lauxlib.h>
#include <lua.h>
}

namespace {

constexpr std::size_t kLuaMemory = 64u << 20;
constexpr long kLuaInstructions = 2'000'000;
constexpr int kHookEvery = 1000;

struct Budget {
  std::size_t bytes = 0;
  long instructions = 0;
};

void* capped_alloc(void* ud, void* ptr, std::size_t old_size, std::size_t new_size) {
  auto* b = static_cast<Budget*>(ud);
  const std::size_t old_bytes = ptr ? old_size : 0;
  if (new_size == 0) {
    b->bytes -= old_bytes;
    std::free(ptr);
    return nullptr;
  }
  if (new_size > old_bytes && b->bytes - old_bytes + new_size > kLuaMemory) return nullptr;
  void* p = std::realloc(ptr, new_size);
  if (p) b->bytes = b->bytes - old_bytes + new_size;
  return p;
}

void count_hook(lua_State* L, lua_Debug*) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  auto* b = static_cast<Budget*>(ud);
  b->instructions += kHookEvery;
  if (b->instructions > kLuaInstructions) {
    lua_sethook(L, count_hook, LUA_MASKCOUNT, 1);  // from now on at every instruction
    luaL_error(L, "fuzz: instruction limit");
  }
}

int panic(lua_State* L) {
  std::fprintf(stderr, "Lua panic: %s\n", lua_tostring(L, -1));
  std::abort();
}

std::string scene_path() {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/mdsph_fuzz_scene_" +
         std::to_string(::getpid()) + ".lua";
}

}  // namespace

// Replaces liblua's luaL_newstate for the loader (see the top of this file). One state at a
// time; its Budget lives until the state is closed (the loader closes it before returning).
extern "C" lua_State* luaL_newstate() {
  static Budget budget;
  budget = Budget{};
  lua_State* L = lua_newstate(capped_alloc, &budget);
  if (L) {
    lua_atpanic(L, panic);
    lua_sethook(L, count_hook, LUA_MASKCOUNT, kHookEvery);
  }
  return L;
}

extern "C" const char* __asan_default_options() {
  return "max_allocation_size_mb=256:allocator_may_return_null=1";
}

namespace {

// The scene file of this process, removed at exit.
struct SceneFile {
  std::string path = scene_path();
  ~SceneFile() { std::remove(path.c_str()); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const SceneFile file;
  const std::string& path = file.path;
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    mdsph::LoadedScene loaded = mdsph::load_scene(path, {});
    mdsph::Scene& scene = *loaded.scene;
    mdsph::Pipeline pipeline(std::move(loaded.engines));
    scene.dry_run = true;
    pipeline.setup(scene);
  } catch (const mdsph::ConfigError&) {
  } catch (const std::bad_alloc&) {
  }
  return 0;
}
