// The scene-building functions of the Lua binding: box, simulation, fcc, sph, block,
// set_velocity, select, velocities, read_xyz. Each checks its table and calls engine/build.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "engine/build/builders.hpp"
#include "lua/binding.hpp"

namespace mdsph::lua {

namespace {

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

}  // namespace

void register_builders(lua_State* L) {
  const std::pair<const char*, lua_CFunction> functions[] = {
      {"box", l_box},       {"simulation", l_simulation}, {"fcc", l_fcc},
      {"select", l_select}, {"velocities", l_velocities}, {"read_xyz", l_read_xyz},
      {"sph", l_sph},       {"block", l_block},           {"set_velocity", l_set_velocity},
  };
  for (const auto& [name, fn] : functions) {
    lua_pushcfunction(L, fn);
    lua_setglobal(L, name);
  }
}

}  // namespace mdsph::lua
