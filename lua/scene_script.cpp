// The Lua binding. Conventions:
//  - every C function registered with Lua is wrapped in `guarded`, which turns C++ exceptions
//    into Lua errors *after* the catch block has ended and all C++ locals are destroyed, so no
//    exception and no destructor-owning frame is crossed by Lua's longjmp;
//  - inside guarded bodies only non-raising Lua API calls are used (lua_type, lua_to*x,
//    lua_rawget*, lua_next on plain tables), and errors are thrown as C++ exceptions;
//  - error locations come from the innermost stack frame that belongs to the scene file.
#include "lua/scene_script.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

extern "C" {
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>
}

#include "engine/build/builders.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/registry.hpp"

namespace mdsph::lua {
extern const char* const kPreludeSource;
}

namespace mdsph {

namespace {

constexpr const char* kEngineMeta = "mdsph.engine";

// A Lua value converted to C++ (tables recursively: array part and string keys).
struct LValue {
  enum Type { Nil, Bool, Int, Real, String, Table, Other } type = Nil;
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
      default:
        return "an unsupported value";
    }
  }
  bool is_number() const { return type == Int || type == Real; }
  double number() const { return type == Int ? double(i) : d; }
};

LValue to_value(lua_State* L, int idx, int depth = 0) {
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
    default:
      v.type = LValue::Other;
      break;
  }
  return v;
}

// Typed access to the argument table of a builder call; unknown keys are errors.
class Args {
 public:
  Args(std::string fn, LValue table) : fn_(std::move(fn)), t_(std::move(table)) {
    if (t_.type != LValue::Table)
      throw ConfigError(fn_ + " expects a table argument: " + fn_ + "{ key = value, ... }");
    if (!t_.array.empty())
      throw ConfigError(fn_ + " takes named keys only (key = value), not a list");
  }
  bool has(const std::string& k) const { return t_.fields.count(k) > 0; }
  const LValue* get(const std::string& k) {
    used_.push_back(k);
    auto it = t_.fields.find(k);
    return it == t_.fields.end() ? nullptr : &it->second;
  }
  double real(const std::string& k, std::optional<double> def = {}, const std::string& unit = "") {
    const LValue* v = get(k);
    if (!v) {
      if (def) return *def;
      throw ConfigError(fn_ + ": key '" + k + "' is required (a number" +
                        (unit.empty() ? "" : " in " + unit) + ")");
    }
    if (!v->is_number() || !std::isfinite(v->number()))
      throw ConfigError(fn_ + ": key '" + k + "' must be a number" +
                        (unit.empty() ? "" : " in " + unit) + ", got " + v->type_name());
    return v->number();
  }
  std::int64_t integer(const std::string& k, std::optional<std::int64_t> def = {}) {
    const LValue* v = get(k);
    if (!v) {
      if (def) return *def;
      throw ConfigError(fn_ + ": key '" + k + "' is required (an integer)");
    }
    if (v->type == LValue::Real && std::floor(v->d) == v->d) return std::int64_t(v->d);
    if (v->type != LValue::Int)
      throw ConfigError(fn_ + ": key '" + k + "' must be an integer, got " + v->type_name());
    return v->i;
  }
  bool boolean(const std::string& k, bool def) {
    const LValue* v = get(k);
    if (!v) return def;
    if (v->type != LValue::Bool)
      throw ConfigError(fn_ + ": key '" + k + "' must be true or false, got " + v->type_name());
    return v->b;
  }
  std::string string(const std::string& k, std::optional<std::string> def = {}) {
    const LValue* v = get(k);
    if (!v) {
      if (def) return *def;
      throw ConfigError(fn_ + ": key '" + k + "' is required (a string)");
    }
    if (v->type != LValue::String)
      throw ConfigError(fn_ + ": key '" + k + "' must be a string, got " + v->type_name());
    return v->s;
  }
  std::string choice(const std::string& k, const std::string& def,
                     const std::vector<std::string>& valid) {
    const std::string s = string(k, def);
    if (std::find(valid.begin(), valid.end(), s) == valid.end()) {
      std::string list;
      for (const auto& c : valid) list += (list.empty() ? "" : ", ") + c;
      throw ConfigError(fn_ + ": " + k + " = \"" + s + "\" is not valid; valid values: " + list);
    }
    return s;
  }
  std::vector<double> numbers(const std::string& k, std::size_t n, const std::string& unit) {
    const LValue* v = get(k);
    if (!v) throw ConfigError(fn_ + ": key '" + k + "' is required");
    return numbers_of(*v, k, n, unit);
  }
  std::vector<double> numbers_of(const LValue& v, const std::string& k, std::size_t n,
                                 const std::string& unit) const {
    if (v.type != LValue::Table || v.array.size() != n || !v.fields.empty())
      throw ConfigError(fn_ + ": " + k + " must be a list of " + std::to_string(n) + " numbers" +
                        (unit.empty() ? "" : " (" + unit + ")") + ", got " + v.type_name());
    std::vector<double> out;
    for (const auto& e : v.array) {
      if (!e.is_number() || !std::isfinite(e.number()))
        throw ConfigError(fn_ + ": " + k + " must contain numbers only");
      out.push_back(e.number());
    }
    return out;
  }
  Vec3 vec3(const std::string& k, std::optional<Vec3> def, const std::string& unit) {
    if (!has(k) && def) return get(k), *def;
    auto v = numbers(k, 3, unit);
    return Vec3(v[0], v[1], v[2]);
  }
  std::vector<std::string> strings(const std::string& k) {
    const LValue* v = get(k);
    if (!v) return {};
    if (v->type == LValue::String) return {v->s};
    if (v->type != LValue::Table || !v->fields.empty())
      throw ConfigError(fn_ + ": " + k + " must be a string or a list of strings");
    std::vector<std::string> out;
    for (const auto& e : v->array) {
      if (e.type != LValue::String)
        throw ConfigError(fn_ + ": " + k + " must be a string or a list of strings");
      out.push_back(e.s);
    }
    return out;
  }
  // Call after reading every key: anything left over is a typo or an unsupported option.
  void finish() const {
    std::vector<std::string> known(used_);
    std::sort(known.begin(), known.end());
    known.erase(std::unique(known.begin(), known.end()), known.end());
    for (const auto& [k, v] : t_.fields)
      if (!std::binary_search(known.begin(), known.end(), k)) {
        std::string list;
        for (const auto& u : known) list += (list.empty() ? "" : ", ") + u;
        throw ConfigError(fn_ + ": unknown key '" + k + "'; valid keys: " + list);
      }
  }
  const std::string& fn() const { return fn_; }

 private:
  std::string fn_;
  LValue t_;
  std::vector<std::string> used_;
};

// State of one scene load, reachable from every C function through the Lua registry.
struct Loader {
  std::string path;
  const SceneOptions* options = nullptr;
  LoadedScene* out = nullptr;
  std::vector<std::unique_ptr<Engine>> created;  // by userdata index
  std::vector<std::string> created_at;
  std::map<std::string, bool> sets_used;
  bool box_set = false, simulation_set = false, engines_set = false;
  Vec3 layer_spacing = Vec3::Zero();  // from the last lattice built
};

Loader& loader(lua_State* L) {
  lua_rawgetp(L, LUA_REGISTRYINDEX, &kEngineMeta);
  auto* ld = static_cast<Loader*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return *ld;
}

// file:line of the innermost stack frame that runs scene code (skips C and prelude frames).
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

template <class Body>
int guarded(lua_State* L, Body&& body) {
  {
    std::string message;
    try {
      return body();
    } catch (const ConfigError& e) {
      message = e.message();
    } catch (const std::exception& e) {
      message = e.what();
    }
    message = scene_location(L) + ": " + message;
    lua_pushlstring(L, message.data(), message.size());
  }  // every C++ local is gone before Lua unwinds
  return lua_error(L);
}

LValue table_arg(lua_State* L, const char* fn) {
  if (lua_gettop(L) != 1 || lua_type(L, 1) != LUA_TTABLE)
    throw ConfigError(std::string(fn) + " expects one table argument: " + fn +
                      "{ key = value, ... }");
  return to_value(L, 1);
}

int axis_of(const std::string& s) {
  return s == "x" ? 0 : s == "y" ? 1 : 2;
}

Kind kind_of(const std::string& s) {
  return s == "sph" ? Kind::SPH : Kind::MD;
}

std::uint32_t group_bits(Scene& scene, const std::vector<std::string>& names) {
  std::uint32_t bits = 0;
  for (const auto& g : names) bits |= scene.group_bit(g);
  return bits;
}

// ---- scene functions ------------------------------------------------------------------------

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

int l_box(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a("box", table_arg(L, "box"));
    Box& b = ld.out->scene->box;
    b.lo = a.vec3("lo", Vec3::Zero(), "Å");
    if (a.has("size") == a.has("hi")) throw ConfigError("box: give exactly one of hi or size (Å)");
    b.hi = a.has("size") ? Vec3(b.lo + a.vec3("size", {}, "Å")) : a.vec3("hi", {}, "Å");
    if (a.has("periodic")) {
      const LValue* p = a.get("periodic");
      if (p->type != LValue::Table || p->array.size() != 3)
        throw ConfigError("box: periodic must be a list of 3 booleans, e.g. {true, true, false}");
      for (int k = 0; k < 3; ++k) {
        if (p->array[k].type != LValue::Bool)
          throw ConfigError("box: periodic must be a list of 3 booleans");
        b.periodic[k] = p->array[k].b;
      }
    } else {
      a.get("periodic");
    }
    a.finish();
    for (int k = 0; k < 3; ++k)
      if (!(b.hi[k] > b.lo[k])) throw ConfigError("box: hi must exceed lo along every axis");
    ld.box_set = true;
    return 0;
  });
}

int l_simulation(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a("simulation", table_arg(L, "simulation"));
    const double dt = a.real("dt", {}, "ps");
    const std::int64_t steps = a.integer("steps");
    a.finish();
    if (!(dt > 0) || dt > 1.0) throw ConfigError("simulation: dt must be in (0, 1] ps");
    if (steps < 0) throw ConfigError("simulation: steps must be >= 0");
    ld.out->scene->dt = dt;
    ld.out->steps = steps;
    ld.simulation_set = true;
    return 0;
  });
}

int l_fcc(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a("fcc", table_arg(L, "fcc"));
    FccSpec s;
    s.a = a.real("a", {}, "Å");
    const LValue* c = a.get("cells");
    if (!c) throw ConfigError("fcc: cells is required: a number or {nx, ny, nz}");
    if (c->type == LValue::Int)
      s.cells = {int(c->i), int(c->i), int(c->i)};
    else {
      auto v = a.numbers_of(*c, "cells", 3, "");
      for (int k = 0; k < 3; ++k) {
        if (std::floor(v[k]) != v[k]) throw ConfigError("fcc: cells must be integers");
        s.cells[k] = int(v[k]);
      }
    }
    s.origin = a.vec3("origin", Vec3::Zero(), "Å");
    s.mass = a.real("mass", {}, "amu");
    s.kind = kind_of(a.choice("kind", "md", {"md", "sph"}));
    a.choice("orient", "x[100] y[010] z[001]", {"x[100] y[010] z[001]"});
    s.groups = group_bits(*ld.out->scene, a.strings("group"));
    a.finish();
    const std::size_t n = build_fcc(*ld.out->scene, s);
    ld.layer_spacing = Vec3::Constant(0.5 * s.a);
    lua_pushinteger(L, lua_Integer(n));
    return 1;
  });
}

int l_sph(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    SPHSettings& sph = ld.out->scene->sph;
    if (sph.defined) throw ConfigError("sph{...} may be called only once");
    Args a("sph", table_arg(L, "sph"));
    sph.kernel = a.choice("kernel", "cubic_spline", {"cubic_spline", "wendland_c2"});
    sph.spacing = a.real("spacing", {}, "Å");
    const double lo = sph.kernel == "cubic_spline" ? 1.2 : 1.3;
    const double hi = sph.kernel == "cubic_spline" ? 1.5 : 2.0;
    const double factor = a.real("h_factor", 1.3);
    sph.rho0 = a.real("rho0", {}, "amu/Å³");
    a.finish();
    if (!(sph.spacing > 0)) throw ConfigError("sph: spacing must be positive (Å)");
    if (!(sph.rho0 > 0)) throw ConfigError("sph: rho0 must be positive (amu/Å³)");
    if (factor < lo || factor > hi) {
      std::ostringstream os;
      os << "sph: h_factor = " << factor << " is outside the admissible range [" << lo << ", " << hi
         << "] of the " << sph.kernel << " kernel (docs/PHYSICS.md §1.3)";
      throw ConfigError(os.str());
    }
    sph.h = factor * sph.spacing;
    sph.defined = true;
    return 0;
  });
}

// The optional `where = function(x, y, z) return boolean end` of the table at stack index 1:
// true when absent. Used by block{} (which particles to create) and select{} (which to pick).
bool where_holds(lua_State* L, const char* owner, const Vec3& x) {
  lua_pushstring(L, "where");
  lua_rawget(L, 1);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    return true;
  }
  if (lua_type(L, -1) != LUA_TFUNCTION) {
    lua_pop(L, 1);
    throw ConfigError(std::string(owner) +
                      ": where must be a function(x, y, z) returning a boolean");
  }
  for (int k = 0; k < 3; ++k) lua_pushnumber(L, x[k]);
  if (lua_pcall(L, 3, 1, 0) != LUA_OK) {
    std::string msg = lua_tostring(L, -1) ? lua_tostring(L, -1) : "error";
    lua_pop(L, 1);
    throw ConfigError(std::string(owner) + ": where failed: " + msg);
  }
  if (!lua_isboolean(L, -1)) {
    lua_pop(L, 1);
    throw ConfigError(std::string(owner) + ": where must return true or false");
  }
  const bool keep = lua_toboolean(L, -1) != 0;
  lua_pop(L, 1);
  return keep;
}

// A simple cubic block of particles: spacing dx, first particle at lo + dx/2, mass = density dx³;
// with `where`, only the lattice sites where it returns true (a cylinder, a ring, ...).
int l_block(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Scene& scene = *ld.out->scene;
    Args a("block", table_arg(L, "block"));
    const Vec3 lo = a.vec3("lo", {}, "Å");
    const Vec3 hi = a.vec3("hi", {}, "Å");
    const double dx = a.real("spacing", {}, "Å");
    const double density = a.real("density", {}, "amu/Å³");
    const Kind kind = kind_of(a.choice("kind", "sph", {"md", "sph"}));
    const std::uint32_t groups = group_bits(scene, a.strings("group"));
    a.get("where");
    a.finish();
    if (!(dx > 0) || !(density > 0))
      throw ConfigError("block: spacing and density must be positive");
    std::array<long, 3> n{};
    for (int k = 0; k < 3; ++k) {
      n[k] = std::lround((hi[k] - lo[k]) / dx);
      if (n[k] < 1)
        throw ConfigError("block: hi - lo must hold at least one spacing along every axis");
      if (std::abs(n[k] * dx - (hi[k] - lo[k])) > 1e-6 * dx)
        throw ConfigError("block: hi - lo must be a whole number of spacings along every axis");
    }
    if (double(n[0]) * double(n[1]) * double(n[2]) > 5e7)
      throw ConfigError("block: more than 5e7 particles");
    const double mass = density * dx * dx * dx;
    lua_Integer added = 0;
    for (long i = 0; i < n[0]; ++i)
      for (long j = 0; j < n[1]; ++j)
        for (long k = 0; k < n[2]; ++k) {
          const Vec3 x = lo + dx * Vec3(i + 0.5, j + 0.5, k + 0.5);
          if (!where_holds(L, "block", x)) continue;
          scene.particles.add(kind, x, mass, groups);
          ++added;
        }
    if (added == 0) throw ConfigError("block: where excluded every lattice site");
    ld.layer_spacing = Vec3::Constant(dx);
    lua_pushinteger(L, added);
    return 1;
  });
}

// Set the velocity of a group (Å/ps): uniform (v = {vx, vy, vz}) or a Lua function of the
// position (fn = function(x, y, z) return vx, vy, vz end).
int l_set_velocity(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Scene& scene = *ld.out->scene;
    Args a("set_velocity", table_arg(L, "set_velocity"));
    const std::uint32_t mask = scene.find_group(a.string("group", "all"));
    const bool has_fn = a.get("fn") != nullptr;
    const bool has_v = a.has("v");
    if (has_fn == has_v)
      throw ConfigError("set_velocity: give exactly one of v = {vx, vy, vz} or fn");
    const Vec3 v = has_v ? a.vec3("v", {}, "Å/ps") : Vec3::Zero();
    a.finish();
    if (has_fn) {
      lua_pushstring(L, "fn");
      lua_rawget(L, 1);
      if (lua_type(L, -1) != LUA_TFUNCTION)
        throw ConfigError("set_velocity: fn must be a function(x, y, z) returning vx, vy, vz");
      lua_pop(L, 1);
    }
    std::size_t count = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
      if (mask != 0 && !(scene.particles.group()[i] & mask)) continue;
      ++count;
      if (!has_fn) {
        scene.particles.v()[i] = v;
        continue;
      }
      const Vec3& x = scene.particles.x()[i];
      lua_pushstring(L, "fn");
      lua_rawget(L, 1);
      for (int k = 0; k < 3; ++k) lua_pushnumber(L, x[k]);
      if (lua_pcall(L, 3, 3, 0) != LUA_OK) {
        std::string msg = lua_tostring(L, -1) ? lua_tostring(L, -1) : "error";
        lua_pop(L, 1);
        throw ConfigError("set_velocity: fn failed: " + msg);
      }
      Vec3 out;
      for (int k = 0; k < 3; ++k) {
        int isnum = 0;
        out[k] = lua_tonumberx(L, -3 + k, &isnum);
        if (!isnum || !std::isfinite(out[k])) {
          lua_pop(L, 3);
          throw ConfigError("set_velocity: fn must return three finite numbers (Å/ps)");
        }
      }
      lua_pop(L, 3);
      scene.particles.v()[i] = out;
    }
    lua_pushinteger(L, lua_Integer(count));
    return 1;
  });
}

int l_select(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Scene& scene = *ld.out->scene;
    Args a("select", table_arg(L, "select"));
    Selection sel;
    sel.axis = axis_of(a.choice("axis", "y", {"x", "y", "z"}));
    if (a.has("layers")) {
      auto v = a.numbers("layers", 2, "layer indices, from the lowest layer = 0");
      sel.layers = std::array<int, 2>{int(v[0]), int(v[1])};
      sel.spacing = a.real("spacing", ld.layer_spacing[sel.axis], "Å");
      if (!(sel.spacing > 0))
        throw ConfigError(
            "select: layers need a spacing (Å); build a lattice first or give spacing");
    } else {
      a.get("spacing");
    }
    if (a.has("region")) {
      const LValue* r = a.get("region");
      if (r->type != LValue::Table || !r->fields.count("lo") || !r->fields.count("hi") ||
          r->fields.size() != 2)
        throw ConfigError("select: region must be { lo = {x, y, z}, hi = {x, y, z} } (Å)");
      auto lo = a.numbers_of(r->fields.at("lo"), "region.lo", 3, "Å");
      auto hi = a.numbers_of(r->fields.at("hi"), "region.hi", 3, "Å");
      sel.region_lo = Vec3(lo[0], lo[1], lo[2]);
      sel.region_hi = Vec3(hi[0], hi[1], hi[2]);
    }
    const bool has_where = a.get("where") != nullptr;
    if (!sel.layers && !sel.region_lo && !has_where)
      throw ConfigError(
          "select: give layers = {from, to}, region = {lo=..., hi=...} and/or where = "
          "function(x, y, z)");
    std::optional<Kind> kind;
    if (a.has("kind")) kind = kind_of(a.choice("kind", "md", {"md", "sph"}));
    const auto groups = a.strings("group");
    a.finish();
    if (!kind && groups.empty())
      throw ConfigError("select: give kind = \"md\"|\"sph\" and/or group = \"name\"");
    const std::uint32_t bits = group_bits(scene, groups);
    auto idx = select_particles(scene, sel);
    if (has_where) {
      std::vector<std::size_t> kept;
      for (std::size_t i : idx)
        if (where_holds(L, "select", scene.particles.x()[i])) kept.push_back(i);
      idx.swap(kept);
    }
    for (std::size_t i : idx) {
      if (kind) scene.particles.kind()[i] = static_cast<int>(*kind);
      scene.particles.group()[i] |= bits;
    }
    lua_pushinteger(L, lua_Integer(idx.size()));
    return 1;
  });
}

int l_velocities(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a("velocities", table_arg(L, "velocities"));
    const double t = a.real("temperature", {}, "K");
    const std::int64_t seed = a.integer("seed");
    const std::string group = a.string("group", "all");
    a.finish();
    assign_velocities(*ld.out->scene, t, std::uint64_t(seed), ld.out->scene->find_group(group));
    return 0;
  });
}

int l_read_xyz(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a("read_xyz", table_arg(L, "read_xyz"));
    const std::string file = a.string("file");
    const Kind kind = kind_of(a.choice("kind", "md", {"md", "sph"}));
    std::map<std::string, double> masses;
    if (const LValue* m = a.get("masses")) {
      if (m->type != LValue::Table || !m->array.empty())
        throw ConfigError(
            "read_xyz: masses must be a table species = mass (amu), e.g. {Al = 26.9815}");
      for (const auto& [sp, v] : m->fields) {
        if (!v.is_number() || !(v.number() > 0))
          throw ConfigError("read_xyz: mass of '" + sp + "' must be a positive number (amu)");
        masses[sp] = v.number();
      }
    }
    a.finish();
    if (ld.box_set)
      throw ConfigError("read_xyz sets the box from the file; do not call box{} as well");
    const std::size_t n = read_extended_xyz(*ld.out->scene, file, kind, masses);
    ld.box_set = true;
    lua_pushinteger(L, lua_Integer(n));
    return 1;
  });
}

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
      for (auto& [k, v] : t.fields) {
        switch (v.type) {
          case LValue::Bool:
            given[k] = v.b;
            break;
          case LValue::Int:
            given[k] = v.i;
            break;
          case LValue::Real:
            given[k] = v.d;
            break;
          case LValue::String:
            given[k] = v.s;
            break;
          case LValue::Table: {
            std::vector<std::string> list;
            for (const auto& e : v.array) {
              if (e.type != LValue::String || !v.fields.empty())
                throw ConfigError(name + ": parameter '" + k + "' must be a list of strings");
              list.push_back(e.s);
            }
            given[k] = list;
            break;
          }
          default:
            throw ConfigError(name + ": parameter '" + k + "' has an unsupported type");
        }
      }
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

// __index of the global table: reading an undefined global is an error, not nil.
int l_strict_index(lua_State* L) {
  return guarded(L, [&]() -> int {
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

int message_handler(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) {
    luaL_tolstring(L, 1, nullptr);  // error objects that are not strings
  }
  return 1;
}

struct LuaState {
  lua_State* L = luaL_newstate();
  ~LuaState() {
    if (L) lua_close(L);
  }
};

}  // namespace

LoadedScene load_scene(const std::string& path, const SceneOptions& options) {
  LoadedScene out;
  Loader ld;
  ld.path = path;
  ld.options = &options;
  ld.out = &out;
  out.scene->scene_file = path;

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
  lua_pushlightuserdata(L, &ld);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &kEngineMeta);
  luaL_newmetatable(L, kEngineMeta);
  lua_pop(L, 1);

  const std::pair<const char*, lua_CFunction> functions[] = {
      {"params", l_params},         {"box", l_box},
      {"simulation", l_simulation}, {"fcc", l_fcc},
      {"select", l_select},         {"velocities", l_velocities},
      {"read_xyz", l_read_xyz},     {"sph", l_sph},
      {"block", l_block},           {"set_velocity", l_set_velocity},
      {"engines", l_engines},
  };
  for (const auto& [name, fn] : functions) {
    lua_pushcfunction(L, fn);
    lua_setglobal(L, name);
  }
  for (const auto& name : Registry::instance().names()) {
    lua_pushstring(L, name.c_str());
    lua_pushcclosure(L, l_make_engine, 1);
    lua_setglobal(L, name.c_str());
  }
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
    throw ConfigError("the scene defines no box: call box{...} or read_xyz{...}", path);
  for (std::size_t k = 0; k < ld.created.size(); ++k)
    if (ld.created[k])
      throw ConfigError(ld.created[k]->name() + " is created but not listed in engines{...}",
                        ld.created_at[k]);
  if (options.steps) {
    if (*options.steps < 0) throw ConfigError("--steps must be >= 0");
    out.steps = *options.steps;
  }
  return out;
}

}  // namespace mdsph
