// The scene-building functions of the Lua binding: box, simulation, fcc, sph, block,
// set_velocity, select, velocities, read_xyz, read_lammps_data, shuffle. Each checks its table and
// calls engine/build.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "engine/build/builders.hpp"
#include "engine/build/lammps_data.hpp"
#include "engine/build/setup_checks.hpp"
#include "lua/binding.hpp"

namespace mdsph::lua {

namespace {

// The argument table of a scene function, checked against the function's schema by
// validate_params (the machinery of the engines' parameters): unknown keys, types, ranges and
// choices, defaults. Lists of 3 numbers are checked here; Lua values (functions, tables of a
// documented form) are read by the function itself. Every accessor names a key of the schema.
class Args {
 public:
  Args(const SceneFunction& fn, LValue table) : fn_(fn), t_(std::move(table)) {
    if (t_.type != LValue::Table)
      throw ConfigError(fn_.name + " expects a table argument: " + fn_.name +
                        "{ key = value, ... }");
    if (!t_.array.empty())
      throw ConfigError(fn_.name + " takes named keys only (key = value), not a list");
    std::map<std::string, ParamValue> given;
    for (const auto& [k, v] : t_.fields) {
      const ParamSpec* s = find(k);
      if (s && s->type == ParamType::Vec3) {
        vec3_of(v, k);  // checks the form
        given[k] = std::string("{...}");
      } else if (s && s->type == ParamType::Lua) {
        given[k] = std::string("(Lua value)");
      } else {
        given[k] = to_param_value(v, fn_.name, k);
      }
    }
    values_ = validate_params(fn_.schema, given, fn_.name);
  }
  bool has(const std::string& k) const {
    spec(k);
    return t_.fields.count(k) > 0;
  }
  double real(const std::string& k) const { return values_.get_real(present(k)); }
  std::int64_t integer(const std::string& k) const { return values_.get_int(present(k)); }
  bool boolean(const std::string& k) const { return values_.get_bool(present(k)); }
  const std::string& string(const std::string& k) const { return values_.get_string(present(k)); }
  const std::vector<std::string>& strings(const std::string& k) const {
    return values_.get_list(present(k));
  }
  Vec3 vec3(const std::string& k) const {
    const ParamSpec& s = spec(k);
    if (auto it = t_.fields.find(k); it != t_.fields.end()) return vec3_of(it->second, k);
    if (!s.fallback) throw std::logic_error(fn_.name + ": '" + k + "' has no default");
    return vec3_text(std::get<std::string>(*s.fallback));
  }
  // A Lua value the function reads itself; nullptr when absent.
  const LValue* lua(const std::string& k) const {
    spec(k);
    auto it = t_.fields.find(k);
    return it == t_.fields.end() ? nullptr : &it->second;
  }
  std::vector<double> numbers_of(const LValue& v, const std::string& k, std::size_t n,
                                 const std::string& unit) const {
    if (v.type != LValue::Table || v.array.size() != n || !v.fields.empty())
      throw ConfigError(fn_.name + ": " + k + " must be a list of " + std::to_string(n) +
                        " numbers" + (unit.empty() ? "" : " (" + unit + ")") + ", got " +
                        v.type_name());
    std::vector<double> out;
    for (const auto& e : v.array) {
      if (!e.is_number() || !std::isfinite(e.number()))
        throw ConfigError(fn_.name + ": " + k + " must contain numbers only");
      out.push_back(e.number());
    }
    return out;
  }

 private:
  const ParamSpec* find(const std::string& k) const {
    for (const auto& s : fn_.schema)
      if (s.name == k) return &s;
    return nullptr;
  }
  const ParamSpec& spec(const std::string& k) const {
    const ParamSpec* s = find(k);
    if (!s) throw std::logic_error(fn_.name + ": '" + k + "' is not in its schema");
    return *s;
  }
  const std::string& present(const std::string& k) const {
    const ParamSpec& s = spec(k);
    if (s.optional && !t_.fields.count(k))
      throw std::logic_error(fn_.name + ": optional '" + k + "' read without has()");
    return s.name;
  }
  Vec3 vec3_of(const LValue& v, const std::string& k) const {
    auto x = numbers_of(v, k, 3, spec(k).unit);
    return Vec3(x[0], x[1], x[2]);
  }
  // A default written as "{a, b, c}" in the schema.
  static Vec3 vec3_text(const std::string& text) {
    Vec3 out = Vec3::Zero();
    std::istringstream in(text);
    char c = 0;
    in >> c >> out[0] >> c >> out[1] >> c >> out[2];
    return out;
  }

  const SceneFunction& fn_;
  LValue t_;
  ParamTable values_;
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

// ---- the schemas: what `mdsph engines` documents under "Scene functions" ----------------------

SceneFunction fn_box() {
  return {"box",
          "The simulation box: orthorhombic, from lo to hi (or lo + size), periodic per axis.",
          {p_vec3("lo", "{0, 0, 0}", "Å", "lower corner"),
           p_vec3("hi", "", "Å", "upper corner (give hi or size)", true),
           p_vec3("size", "", "Å", "edge lengths (give hi or size)", true),
           p_lua("periodic", "{true, true, true}", "periodicity along x, y, z: 3 booleans"),
           p_lua("shrink_wrap", "{false, false, false}",
                 "along these non-periodic axes (3 booleans) the box grows during the run to hold "
                 "every particle, 5 % of its length beyond the outermost one, and never becomes "
                 "smaller than lo .. hi (LAMMPS boundary m); each growth is logged. Elsewhere a "
                 "particle that leaves the box stops the run (the watchdog, exit 3)")}};
}
SceneFunction fn_simulation() {
  return {"simulation",
          "The time step and the number of steps of the run (--steps overrides).",
          {p_real("dt", {}, 0.0, 1.0, "ps", "time step, in (0, 1]"),
           p_int("steps", {}, 0.0, {}, "", "number of steps")}};
}
SceneFunction fn_fcc() {
  return {"fcc",
          "A block of fcc lattice sites, 4 per conventional cell, x[100] y[010] z[001]; returns "
          "the number of particles added.",
          {p_real("a", {}, 1e-6, {}, "Å", "lattice constant"),
           p_lua("cells", "", "conventional cells: n (n x n x n) or {nx, ny, nz}"),
           p_vec3("origin", "{0, 0, 0}", "Å", "corner of the block"),
           p_real("mass", {}, 1e-12, {}, "amu", "mass of each particle"),
           p_choice("kind", "md", {"md", "sph"}, "MD atoms or SPH particles"),
           p_choice("orient", "x[100] y[010] z[001]", {"x[100] y[010] z[001]"},
                    "crystal orientation (only the cube orientation for now)"),
           p_list("group", {}, "groups the particles join"),
           p_real("h", 0.0, 0.0, {}, "Å",
                  "smoothing length of these SPH particles (graded resolution, TLSPH); 0 = the "
                  "sph{} h"),
           p_lua("exclude", "",
                 "{ lo = {x, y, z}, hi = {x, y, z} } in Å: the sites inside are left out", true)}};
}
SceneFunction fn_sph() {
  return {
      "sph",
      "The SPH discretisation shared by every SPH engine of the scene (call once): kernel, "
      "particle spacing, smoothing length h = h_factor spacing, reference density.",
      {p_choice("kernel", "cubic_spline", {"cubic_spline", "wendland_c2"}, "SPH kernel"),
       p_real("spacing", {}, 0.0, {}, "Å", "initial particle spacing (> 0)"),
       p_real("h_factor", 1.3, {}, {}, "",
              "h / spacing: 1.2-1.5 (cubic_spline) or 1.3-2.0 (wendland_c2), docs/physics.md §1"),
       p_real("rho0", {}, 0.0, {}, "amu/Å³", "reference density (> 0)")}};
}
SceneFunction fn_block() {
  return {"block",
          "A simple cubic block of particles from lo to hi, spacing dx, the first at lo + dx/2, "
          "mass = density dx³; with `where`, only the sites where it returns true. Returns the "
          "number added.",
          {p_vec3("lo", "", "Å", "lower corner"), p_vec3("hi", "", "Å", "upper corner"),
           p_real("spacing", {}, 0.0, {}, "Å", "lattice spacing (> 0)"),
           p_real("density", {}, 0.0, {}, "amu/Å³", "density, gives the particle mass (> 0)"),
           p_choice("kind", "sph", {"md", "sph"}, "MD atoms or SPH particles"),
           p_list("group", {}, "groups the particles join"),
           p_lua("where", "", "function(x, y, z) returning true for the sites to fill", true),
           p_real("h", 0.0, 0.0, {}, "Å",
                  "smoothing length of these SPH particles (graded resolution, TLSPH); 0 = the "
                  "sph{} h")}};
}
SceneFunction fn_set_velocity() {
  return {"set_velocity",
          "Set the velocity of a group: uniform (v) or a function of the position (fn). Returns "
          "the number of particles set.",
          {p_string("group", "all", "the group"),
           p_vec3("v", "", "Å/ps", "uniform velocity (give v or fn)", true),
           p_lua("fn", "", "function(x, y, z) returning vx, vy, vz in Å/ps (give v or fn)", true)}};
}
SceneFunction fn_select() {
  ParamSpec kind{"kind",
                 ParamType::Choice,
                 "",
                 std::nullopt,
                 {},
                 {},
                 {"md", "sph"},
                 "make the selected particles MD atoms or SPH particles",
                 true};
  ParamSpec spacing = p_real("spacing", {}, 0.0, {}, "Å",
                             "layer spacing (default: that of the last lattice built)");
  spacing.optional = true;
  return {"select",
          "Select particles by atomic layers, a region and/or a function, then change their kind "
          "and/or add them to groups. Returns the number selected.",
          {p_choice("axis", "y", {"x", "y", "z"}, "axis along which layers are counted"),
           p_lua("layers", "", "{from, to}: layer indices along axis, the lowest layer = 0", true),
           spacing, p_lua("region", "", "{ lo = {x, y, z}, hi = {x, y, z} } in Å", true),
           p_lua("where", "", "function(x, y, z) returning true for the particles to select", true),
           kind, p_list("group", {}, "groups the selected particles join")}};
}
SceneFunction fn_velocities() {
  return {"velocities",
          "Random velocities of a group at temperature T: Gaussian, zero total momentum, scaled "
          "to T exactly; reproducible with the seed.",
          {p_real("temperature", {}, 0.0, {}, "K", "temperature"),
           p_int("seed", {}, 0.0, {}, "", "random seed"), p_string("group", "all", "the group")}};
}
SceneFunction fn_shuffle() {
  return {"shuffle",
          "Put the particles in a random order, reproducible with the seed (ids and every field "
          "move with them; nothing physical changes). For benchmarks of memory locality: "
          "CellBinner's sort puts them back in spatial order unless sort_every = 0.",
          {p_int("seed", {}, 0.0, {}, "", "random seed")}};
}
SceneFunction fn_read_xyz() {
  return {"read_xyz",
          "Read particles from an extended-XYZ file (box and periodicity from its header: "
          "Lattice=, pbc=); returns the number read. Do not call box{} as well.",
          {p_string("file", {}, "the file (relative to the working directory)"),
           p_choice("kind", "md", {"md", "sph"}, "MD atoms or SPH particles"),
           p_lua("masses", "", "{ species = mass in amu, ... } for species without a built-in mass",
                 true)}};
}

SceneFunction fn_read_lammps_data() {
  return {"read_lammps_data",
          "Read atoms from a LAMMPS data file (atom_style atomic, orthorhombic box; Masses, "
          "Atoms with or without image flags, optional Velocities in Å/ps); the box from its "
          "header, periodic along the axes `boundary` marks p. Returns the number read. Do not "
          "call box{} as well.",
          {p_string("file", {}, "the file (relative to the working directory)"),
           p_choice("kind", "md", {"md", "sph"}, "MD atoms or SPH particles"),
           p_string("boundary", std::string("ppp"),
                    "LAMMPS boundary letters for x y z: p periodic; f fixed (atoms must lie in "
                    "the box); s, m non-periodic, the box grows to hold the atoms"),
           p_lua("masses", "",
                 "{m1, m2, ...}: one mass per atom type, in amu, replacing the file's Masses "
                 "section",
                 true)}};
}

// The spec table of each function, built once.
const SceneFunction& spec_of(SceneFunction (*make)()) {
  static std::map<SceneFunction (*)(), SceneFunction> cache;
  auto it = cache.find(make);
  if (it == cache.end()) it = cache.emplace(make, make()).first;
  return it->second;
}

Args args_of(lua_State* L, SceneFunction (*make)()) {
  const SceneFunction& fn = spec_of(make);
  return Args(fn, table_arg(L, fn.name.c_str()));
}

// ---- the functions -----------------------------------------------------------------------------

// Remember which call created the particles from index `first` on (ids are given in order).
void record_built(lua_State* L, std::size_t first, const char* fn) {
  Loader& ld = loader(L);
  const auto& id = ld.out->scene->particles.id();
  if (first >= id.size()) return;
  const auto [lo, hi] = std::minmax_element(id.begin() + long(first), id.end());
  ld.built.push_back({*lo, *hi + 1, std::string(fn) + " at " + scene_location(L)});
}

int l_box(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    if (ld.box_set)
      throw ConfigError("box{} is called a second time; the box was already set at " + ld.box_at +
                        " (call box{} or read_xyz{} once)");
    Args a = args_of(L, fn_box);
    Box& b = ld.out->scene->box;
    b.lo = a.vec3("lo");
    if (a.has("size") == a.has("hi")) throw ConfigError("box: give exactly one of hi or size (Å)");
    b.hi = a.has("size") ? Vec3(b.lo + a.vec3("size")) : a.vec3("hi");
    if (const LValue* p = a.lua("periodic")) {
      if (p->type != LValue::Table || p->array.size() != 3)
        throw ConfigError("box: periodic must be a list of 3 booleans, e.g. {true, true, false}");
      for (int k = 0; k < 3; ++k) {
        if (p->array[k].type != LValue::Bool)
          throw ConfigError("box: periodic must be a list of 3 booleans");
        b.periodic[k] = p->array[k].b;
      }
    }
    if (const LValue* p = a.lua("shrink_wrap")) {
      if (p->type != LValue::Table || p->array.size() != 3)
        throw ConfigError(
            "box: shrink_wrap must be a list of 3 booleans, e.g. {false, true, false}");
      for (int k = 0; k < 3; ++k) {
        if (p->array[k].type != LValue::Bool)
          throw ConfigError("box: shrink_wrap must be a list of 3 booleans");
        b.grows[k] = p->array[k].b;
        if (b.grows[k] && b.periodic[k])
          throw ConfigError(std::string("box: shrink_wrap along ") + "xyz"[k] +
                            ", but the box is periodic along " + "xyz"[k] +
                            "; shrink-wrap only non-periodic axes (periodic = false there)");
      }
    }
    for (int k = 0; k < 3; ++k)
      if (!(b.hi[k] > b.lo[k])) throw ConfigError("box: hi must exceed lo along every axis");
    ld.box_set = true;
    ld.box_at = scene_location(L);
    return 0;
  });
}

int l_simulation(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    if (ld.simulation_set)
      throw ConfigError("simulation{} is called a second time; it was already called at " +
                        ld.simulation_at + " (give dt and steps once)");
    Args a = args_of(L, fn_simulation);
    const double dt = a.real("dt");
    if (!(dt > 0)) throw ConfigError("simulation: dt must be in (0, 1] ps");
    ld.out->scene->dt = dt;
    ld.out->steps = a.integer("steps");
    ld.simulation_set = true;
    ld.simulation_at = scene_location(L);
    return 0;
  });
}

// Graded SPH resolution: the particles from `first` on get smoothing length h (Å), when given.
void set_smoothing_length(Scene& scene, std::size_t first, double h, const char* fn, Kind kind) {
  if (h == 0.0) return;
  if (kind != Kind::SPH)
    throw ConfigError(std::string(fn) + ": h applies to SPH particles (kind = \"sph\")");
  auto& ps = scene.particles;
  ps.allocate("smoothing_length");
  auto& hs = ps.get<double>("smoothing_length");
  for (std::size_t i = first; i < ps.size(); ++i) hs[i] = h;
}

int l_fcc(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a = args_of(L, fn_fcc);
    FccSpec s;
    s.a = a.real("a");
    const LValue* c = a.lua("cells");
    // A count past the range of int would be undefined behaviour to convert (and 10^6 cells
    // along an edge is already far past memory); counts below 1 are refused below.
    auto checked = [](double v) {
      if (std::floor(v) != v) throw ConfigError("fcc: cells must be integers");
      if (v > 1e6) throw ConfigError("fcc: cells must be at most 1000000 along every axis");
      return v;
    };
    std::array<double, 3> n{};
    if (c->type == LValue::Int)
      n.fill(checked(double(c->i)));
    else {
      auto v = a.numbers_of(*c, "cells", 3, "");
      for (int k = 0; k < 3; ++k) n[k] = checked(v[k]);
    }
    {
      std::ostringstream what;
      for (int k = 0; k < 3; ++k)
        if (n[k] < 1) {
          what << "fcc: cells must be at least 1 along every axis, got " << n[k];
          throw ConfigError(what.str());
        }
      what << "fcc: cells = {" << n[0] << ", " << n[1] << ", " << n[2] << "}";
      check_particle_cap(*ld.out->scene, 4.0 * n[0] * n[1] * n[2], what.str());
    }
    for (int k = 0; k < 3; ++k) s.cells[k] = int(n[k]);
    s.origin = a.vec3("origin");
    s.mass = a.real("mass");
    s.kind = kind_of(a.string("kind"));
    s.groups = group_bits(*ld.out->scene, a.strings("group"));
    if (const LValue* r = a.lua("exclude")) {
      if (r->type != LValue::Table || !r->fields.count("lo") || !r->fields.count("hi"))
        throw ConfigError("fcc: exclude must be { lo = {x, y, z}, hi = {x, y, z} } (Å)");
      auto lo = a.numbers_of(r->fields.at("lo"), "exclude.lo", 3, "Å");
      auto hi = a.numbers_of(r->fields.at("hi"), "exclude.hi", 3, "Å");
      s.exclude = std::array<Vec3, 2>{Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])};
    }
    const std::size_t first = ld.out->scene->particles.size();
    const std::size_t count = build_fcc(*ld.out->scene, s);
    if (count == 0) throw ConfigError("fcc: exclude left out every site");
    set_smoothing_length(*ld.out->scene, first, a.real("h"), "fcc", s.kind);
    record_built(L, first, "fcc{}");
    ld.layer_spacing = Vec3::Constant(0.5 * s.a);
    lua_pushinteger(L, lua_Integer(count));
    return 1;
  });
}

int l_sph(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    SPHSettings& sph = ld.out->scene->sph;
    if (sph.defined) throw ConfigError("sph{...} may be called only once");
    Args a = args_of(L, fn_sph);
    sph.kernel = a.string("kernel");
    sph.spacing = a.real("spacing");
    const double lo = sph.kernel == "cubic_spline" ? 1.2 : 1.3;
    const double hi = sph.kernel == "cubic_spline" ? 1.5 : 2.0;
    const double factor = a.real("h_factor");
    sph.rho0 = a.real("rho0");
    if (!(sph.spacing > 0)) throw ConfigError("sph: spacing must be positive (Å)");
    if (!(sph.rho0 > 0)) throw ConfigError("sph: rho0 must be positive (amu/Å³)");
    if (factor < lo || factor > hi) {
      std::ostringstream os;
      os << "sph: h_factor = " << factor << " is outside the admissible range [" << lo << ", " << hi
         << "] of the " << sph.kernel << " kernel (docs/physics.md §1)";
      throw ConfigError(os.str());
    }
    sph.h = factor * sph.spacing;
    sph.defined = true;
    return 0;
  });
}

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
    Args a = args_of(L, fn_block);
    const Vec3 lo = a.vec3("lo");
    const Vec3 hi = a.vec3("hi");
    const double dx = a.real("spacing");
    const double density = a.real("density");
    const Kind kind = kind_of(a.string("kind"));
    const std::uint32_t groups = group_bits(scene, a.strings("group"));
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
    {
      std::ostringstream what;
      what << "block: " << n[0] << " x " << n[1] << " x " << n[2] << " sites";
      check_particle_cap(scene, double(n[0]) * double(n[1]) * double(n[2]), what.str());
    }
    const double mass = density * dx * dx * dx;
    const std::size_t first = scene.particles.size();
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
    set_smoothing_length(scene, first, a.real("h"), "block", kind);
    record_built(L, first, "block{}");
    ld.layer_spacing = Vec3::Constant(dx);
    lua_pushinteger(L, added);
    return 1;
  });
}

int l_set_velocity(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Scene& scene = *ld.out->scene;
    Args a = args_of(L, fn_set_velocity);
    const std::uint32_t mask = scene.find_group(a.string("group"));
    const bool has_fn = a.has("fn");
    const bool has_v = a.has("v");
    if (has_fn == has_v)
      throw ConfigError("set_velocity: give exactly one of v = {vx, vy, vz} or fn");
    const Vec3 v = has_v ? a.vec3("v") : Vec3::Zero();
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
    Args a = args_of(L, fn_select);
    Selection sel;
    sel.axis = axis_of(a.string("axis"));
    if (const LValue* layers = a.lua("layers")) {
      auto v = a.numbers_of(*layers, "layers", 2, "layer indices, from the lowest layer = 0");
      for (double k : v)  // past the range of int the conversion would be undefined behaviour
        if (!(std::abs(k) <= 1e9))
          throw ConfigError("select: layers must be layer indices within +-10^9");
      sel.layers = std::array<int, 2>{int(v[0]), int(v[1])};
      sel.spacing = a.has("spacing") ? a.real("spacing") : ld.layer_spacing[sel.axis];
      if (!(sel.spacing > 0))
        throw ConfigError(
            "select: layers need a spacing (Å); build a lattice first or give spacing");
    }
    if (const LValue* r = a.lua("region")) {
      if (r->type != LValue::Table || !r->fields.count("lo") || !r->fields.count("hi") ||
          r->fields.size() != 2)
        throw ConfigError("select: region must be { lo = {x, y, z}, hi = {x, y, z} } (Å)");
      auto lo = a.numbers_of(r->fields.at("lo"), "region.lo", 3, "Å");
      auto hi = a.numbers_of(r->fields.at("hi"), "region.hi", 3, "Å");
      sel.region_lo = Vec3(lo[0], lo[1], lo[2]);
      sel.region_hi = Vec3(hi[0], hi[1], hi[2]);
    }
    const bool has_where = a.has("where");
    if (!sel.layers && !sel.region_lo && !has_where)
      throw ConfigError(
          "select: give layers = {from, to}, region = {lo=..., hi=...} and/or where = "
          "function(x, y, z)");
    std::optional<Kind> kind;
    if (a.has("kind")) kind = kind_of(a.string("kind"));
    const auto& groups = a.strings("group");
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
    Args a = args_of(L, fn_velocities);
    const double t = a.real("temperature");
    const std::int64_t seed = a.integer("seed");
    assign_velocities(*ld.out->scene, t, std::uint64_t(seed),
                      ld.out->scene->find_group(a.string("group")));
    return 0;
  });
}

int l_shuffle(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a = args_of(L, fn_shuffle);
    shuffle_particles(*ld.out->scene, std::uint64_t(a.integer("seed")));
    return 0;
  });
}

// note("text"): a line for `mdsph plan` (what the scene derived from its parameters).
int l_note(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    if (lua_gettop(L) != 1 || lua_type(L, 1) != LUA_TSTRING)
      throw ConfigError("note expects one string: note(\"what the scene derived\")");
    ld.out->notes.emplace_back(lua_tostring(L, 1));
    return 0;
  });
}

int l_read_xyz(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a = args_of(L, fn_read_xyz);
    const std::string file = a.string("file");
    const Kind kind = kind_of(a.string("kind"));
    std::map<std::string, double> masses;
    if (const LValue* m = a.lua("masses")) {
      if (m->type != LValue::Table || !m->array.empty())
        throw ConfigError(
            "read_xyz: masses must be a table species = mass (amu), e.g. {Al = 26.9815}");
      for (const auto& [sp, v] : m->fields) {
        if (!v.is_number() || !(v.number() > 0))
          throw ConfigError("read_xyz: mass of '" + sp + "' must be a positive number (amu)");
        masses[sp] = v.number();
      }
    }
    if (ld.box_set)
      throw ConfigError("read_xyz sets the box from the file, but the box was already set at " +
                        ld.box_at + "; do not call box{} (or read_xyz{}) as well");
    const std::size_t first = ld.out->scene->particles.size();
    const std::size_t n = read_extended_xyz(*ld.out->scene, file, kind, masses);
    ld.box_set = true;
    ld.box_at = scene_location(L);
    record_built(L, first, "read_xyz{}");
    lua_pushinteger(L, lua_Integer(n));
    return 1;
  });
}

int l_read_lammps_data(lua_State* L) {
  return guarded(L, [&] {
    Loader& ld = loader(L);
    Args a = args_of(L, fn_read_lammps_data);
    LammpsDataOptions opt;
    const std::string file = a.string("file");
    opt.kind = kind_of(a.string("kind"));
    opt.boundary = parse_lammps_boundary(a.string("boundary"), "read_lammps_data: boundary");
    if (const LValue* m = a.lua("masses")) {
      if (m->type != LValue::Table || !m->fields.empty() || m->array.empty())
        throw ConfigError(
            "read_lammps_data: masses must be a list of masses (amu), one per atom type, e.g. "
            "{26.9815}");
      for (std::size_t t = 0; t < m->array.size(); ++t) {
        const LValue& v = m->array[t];
        if (!v.is_number() || !(v.number() > 0) || !std::isfinite(v.number()))
          throw ConfigError("read_lammps_data: the mass of type " + std::to_string(t + 1) +
                            " must be a positive number (amu)");
        opt.masses.push_back(v.number());
      }
    }
    if (ld.box_set)
      throw ConfigError(
          "read_lammps_data sets the box from the file, but the box was already set at " +
          ld.box_at + "; do not call box{} (or read_xyz{}, read_lammps_data{}) as well");
    const std::size_t first = ld.out->scene->particles.size();
    const LammpsDataResult r = read_lammps_data(*ld.out->scene, file, opt);
    for (const auto& w : r.warnings) ld.out->warnings.push_back(w);
    ld.box_set = true;
    ld.box_at = scene_location(L);
    record_built(L, first, "read_lammps_data{}");
    lua_pushinteger(L, lua_Integer(r.atoms));
    return 1;
  });
}

}  // namespace

const std::vector<SceneFunction>& all_scene_functions() {
  static const std::vector<SceneFunction> all = {
      spec_of(fn_box),        spec_of(fn_simulation), spec_of(fn_fcc),
      spec_of(fn_block),      spec_of(fn_select),     spec_of(fn_set_velocity),
      spec_of(fn_velocities), spec_of(fn_read_xyz),   spec_of(fn_read_lammps_data),
      spec_of(fn_sph),        spec_of(fn_shuffle)};
  return all;
}

void register_builders(lua_State* L) {
  const std::pair<const char*, lua_CFunction> functions[] = {
      {"box", l_box},
      {"simulation", l_simulation},
      {"fcc", l_fcc},
      {"select", l_select},
      {"velocities", l_velocities},
      {"read_xyz", l_read_xyz},
      {"sph", l_sph},
      {"block", l_block},
      {"set_velocity", l_set_velocity},
      {"shuffle", l_shuffle},
      {"read_lammps_data", l_read_lammps_data},
      {"note", l_note},
  };
  for (const auto& [name, fn] : functions) {
    lua_pushcfunction(L, fn);
    lua_setglobal(L, name);
  }
}

}  // namespace mdsph::lua

namespace mdsph {
const std::vector<SceneFunction>& scene_functions() {
  return lua::all_scene_functions();
}
}  // namespace mdsph
