#include "engine/build/builders.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <unordered_map>

#include "engine/core/errors.hpp"
#include "engine/core/input_file.hpp"
#include "engine/core/units.hpp"

namespace mdsph {

std::size_t build_fcc(Scene& scene, const FccSpec& s) {
  static const double kBasis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int a = 0; a < 3; ++a)
    if (s.cells[a] < 1) throw ConfigError("fcc: cells must be at least 1 along every axis");
  if (!(s.a > 0)) throw ConfigError("fcc: lattice constant a must be positive (Å)");
  if (!(s.mass > 0)) throw ConfigError("fcc: mass must be positive (amu)");
  std::size_t count = 0;
  for (int i = 0; i < s.cells[0]; ++i)
    for (int j = 0; j < s.cells[1]; ++j)
      for (int k = 0; k < s.cells[2]; ++k)
        for (const auto& b : kBasis) {
          const Vec3 x = s.origin + s.a * Vec3(i + b[0], j + b[1], k + b[2]);
          if (s.exclude && ((*s.exclude)[0].array() <= x.array()).all() &&
              (x.array() < (*s.exclude)[1].array()).all())
            continue;
          scene.particles.add(s.kind, x, s.mass, s.groups);
          ++count;
        }
  return count;
}

std::vector<std::size_t> select_particles(const Scene& scene, const Selection& sel) {
  const auto& x = scene.particles.x();
  std::vector<std::size_t> out;
  double base = 0;
  if (sel.layers) {
    if (!(sel.spacing > 0)) throw ConfigError("select: layers need a positive spacing (Å)");
    if (x.empty()) return out;
    base = x[0][sel.axis];
    for (const auto& p : x) base = std::min(base, p[sel.axis]);
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (sel.layers) {
      const long layer = std::lround((x[i][sel.axis] - base) / sel.spacing);
      if (layer < (*sel.layers)[0] || layer > (*sel.layers)[1]) continue;
    }
    if (sel.region_lo && sel.region_hi) {
      bool inside = true;
      for (int a = 0; a < 3; ++a)
        inside = inside && x[i][a] >= (*sel.region_lo)[a] && x[i][a] < (*sel.region_hi)[a];
      if (!inside) continue;
    }
    out.push_back(i);
  }
  return out;
}

void shuffle_particles(Scene& scene, std::uint64_t seed) {
  std::vector<std::size_t> order(scene.particles.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  scene.particles.permute(order);
}

void assign_velocities(Scene& scene, double temperature, std::uint64_t seed,
                       std::uint32_t group_mask) {
  if (temperature < 0) throw ConfigError("velocities: temperature must be >= 0 K");
  auto& ps = scene.particles;
  std::vector<std::size_t> sel;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (group_mask == 0 || (ps.group()[i] & group_mask)) sel.push_back(i);
  for (std::size_t i : sel) ps.v()[i].setZero();
  if (sel.size() < 2 || temperature == 0) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  double mass = 0;
  Vec3 p = Vec3::Zero();
  for (std::size_t i : sel) {
    // sqrt(kB T / m) in Å/ps: kB T [eV] / m [amu] * FTM2V
    const double s = std::sqrt(units::kBoltzmann * temperature * units::kFtm2v / ps.m()[i]);
    ps.v()[i] = Vec3(normal(rng), normal(rng), normal(rng)) * s;
    mass += ps.m()[i];
    p += ps.m()[i] * ps.v()[i];
  }
  const Vec3 vcm = p / mass;
  double twice_ke = 0;
  for (std::size_t i : sel) {
    ps.v()[i] -= vcm;
    twice_ke += ps.m()[i] * ps.v()[i].squaredNorm();
  }
  const double dof = 3.0 * double(sel.size()) - 3.0;
  const double t_now = twice_ke * units::kMvv2e / (dof * units::kBoltzmann);
  const double scale = std::sqrt(temperature / t_now);
  for (std::size_t i : sel) ps.v()[i] *= scale;
}

const std::map<std::string, double>& standard_masses() {
  static const std::map<std::string, double> kMass = {
      {"H", 1.008},    {"C", 12.011},  {"N", 14.007},  {"O", 15.999},   {"Al", 26.9815},
      {"Si", 28.0855}, {"Ar", 39.948}, {"Fe", 55.845}, {"Ni", 58.6934}, {"Cu", 63.546}};
  return kMass;
}

double standard_mass(const std::string& s) {
  const auto& table = standard_masses();
  auto it = table.find(s);
  return it == table.end() ? 0.0 : it->second;
}

namespace {

using uchar = unsigned char;

// key=value pairs of an extended-XYZ comment line; values may be "quoted".
std::map<std::string, std::string> parse_header(const std::string& line) {
  std::map<std::string, std::string> kv;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t k0 = i;
    while (i < line.size() && line[i] != '=' && !std::isspace(static_cast<unsigned char>(line[i])))
      ++i;
    std::string key = line.substr(k0, i - k0);
    if (key.empty()) break;
    std::string value;
    if (i < line.size() && line[i] == '=') {
      ++i;
      if (i < line.size() && line[i] == '"') {
        const std::size_t close = line.find('"', i + 1);
        value = line.substr(i + 1, close == std::string::npos ? std::string::npos : close - i - 1);
        i = close == std::string::npos ? line.size() : close + 1;
      } else {
        std::size_t v0 = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        value = line.substr(v0, i - v0);
      }
    }
    std::string lower;
    for (char c : key) lower += char(std::tolower(static_cast<unsigned char>(c)));
    kv[lower] = value;
  }
  return kv;
}

std::vector<double> numbers(const std::string& text, std::size_t expected, const std::string& where,
                            const std::string& what) {
  std::istringstream is(text);
  std::vector<double> v;
  double d;
  while (is >> d) v.push_back(d);
  if (v.size() != expected || !is.eof())
    throw ConfigError(
        what + " must hold " + std::to_string(expected) + " numbers, got \"" + text + "\"", where);
  return v;
}

}  // namespace

std::size_t read_extended_xyz(Scene& scene, const std::string& path, Kind kind,
                              const std::map<std::string, double>& masses) {
  require_regular_file(path, "extended-XYZ file");
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open extended-XYZ file '" + path + "'");
  return read_extended_xyz(scene, in, path, kind, masses);
}

std::size_t read_extended_xyz(Scene& scene, std::istream& in, const std::string& path, Kind kind,
                              const std::map<std::string, double>& masses) {
  std::string line;
  auto where = [&](long l) { return path + ":" + std::to_string(l); };
  auto blank = [](const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isspace(uchar(c)); });
  };
  if (!std::getline(in, line)) throw ConfigError("empty file, expected the atom count", where(1));
  long n = -1;
  {
    std::istringstream is(line);
    std::string rest;
    if (!(is >> n) || n < 0 || (is >> rest))
      throw ConfigError("line 1 must be the number of atoms, got \"" + line + "\"", where(1));
    if (n == 0)
      throw ConfigError("the file has 0 atoms (line 1); give at least one atom", where(1));
  }
  if (!std::getline(in, line)) throw ConfigError("missing comment line (Lattice=...)", where(2));
  auto kv = parse_header(line);
  if (!kv.count("lattice"))
    throw ConfigError("comment line has no Lattice=\"ax ay az bx by bz cx cy cz\" key", where(2));
  auto lat = numbers(kv["lattice"], 9, where(2), "Lattice");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c && lat[3 * r + c] != 0.0)
        throw ConfigError("only orthorhombic boxes are supported: Lattice must be diagonal",
                          where(2));
  Vec3 origin = Vec3::Zero();
  if (kv.count("origin")) {
    auto o = numbers(kv["origin"], 3, where(2), "Origin");
    origin = Vec3(o[0], o[1], o[2]);
  }
  std::array<bool, 3> pbc{true, true, true};
  if (kv.count("pbc")) {
    std::istringstream is(kv["pbc"]);
    std::string t;
    int a = 0;
    while (is >> t) {
      if (a >= 3) throw ConfigError("pbc must hold 3 flags (T or F)", where(2));
      if (t == "T" || t == "t" || t == "True" || t == "true" || t == "1")
        pbc[a] = true;
      else if (t == "F" || t == "f" || t == "False" || t == "false" || t == "0")
        pbc[a] = false;
      else
        throw ConfigError("pbc flag '" + t + "' must be T or F", where(2));
      ++a;
    }
    if (a != 3) throw ConfigError("pbc must hold 3 flags (T or F)", where(2));
  }
  // Properties: name:type:count triples. We need species and pos; mass and velo are optional.
  // The columns we read must have the count we read from them (species 1, pos 3, mass 1,
  // velo 3); other columns are skipped, whatever their count (1 to kMaxCount).
  const std::string props = kv.count("properties") ? kv["properties"] : "species:S:1:pos:R:3";
  constexpr long kMaxCount = 1000;
  int col = 0, c_species = -1, c_pos = -1, c_mass = -1, c_velo = -1, c_id = -1;
  {
    std::vector<std::string> parts;
    std::stringstream ss(props);
    std::string item;
    while (std::getline(ss, item, ':')) parts.push_back(item);
    if (parts.empty() || parts.size() % 3 != 0)
      throw ConfigError("Properties must be name:type:count triples, got \"" + props + "\"",
                        where(2));
    for (std::size_t p = 0; p < parts.size(); p += 3) {
      const std::string& nm = parts[p];
      const std::string& cs = parts[p + 2];
      char* end = nullptr;
      const long count = std::strtol(cs.c_str(), &end, 10);
      if (cs.empty() || *end != '\0' || count < 1 || count > kMaxCount)
        throw ConfigError("Properties: the count of '" + nm +
                              "' must be a whole number from 1 to " + std::to_string(kMaxCount) +
                              ", got \"" + cs + "\"",
                          where(2));
      auto need = [&](long want) {
        if (count != want)
          throw ConfigError("Properties: '" + nm + "' must have " + std::to_string(want) +
                                " column" + (want == 1 ? "" : "s") + ", got " + cs,
                            where(2));
        return col;
      };
      if (nm == "species") c_species = need(1);
      if (nm == "pos") c_pos = need(3);
      if (nm == "mass" || nm == "masses") c_mass = need(1);
      if (nm == "velo" || nm == "vel" || nm == "velocities") c_velo = need(3);
      if (nm == "id") c_id = need(1);
      col += int(count);
      if (col > kMaxCount)
        throw ConfigError("Properties: more than " + std::to_string(kMaxCount) + " columns",
                          where(2));
    }
    if (c_species < 0 || c_pos < 0)
      throw ConfigError("Properties must contain species:S:1 and pos:R:3, got \"" + props + "\"",
                        where(2));
  }
  scene.box.lo = origin;
  scene.box.hi = origin + Vec3(lat[0], lat[4], lat[8]);
  scene.box.periodic = pbc;
  for (int a = 0; a < 3; ++a)
    if (!(scene.box.hi[a] > scene.box.lo[a]) || !std::isfinite(scene.box.lo[a]) ||
        !std::isfinite(scene.box.hi[a]))
      throw ConfigError("Lattice lengths must be positive and the box finite", where(2));
  long l = 2;                                            // line number of the last line read
  std::unordered_map<long long, long> first_line_of_id;  // id column: line of each id
  for (long i = 0; i < n; ++i) {
    ++l;
    if (!std::getline(in, line))
      throw ConfigError("line 1 says " + std::to_string(n) + " atoms but the file ends after " +
                            std::to_string(i) + " atom lines",
                        where(l));
    std::istringstream is(line);
    std::vector<std::string> tok;
    std::string t;
    while (is >> t) tok.push_back(t);
    if (tok.empty())
      throw ConfigError("blank line where atom " + std::to_string(i + 1) + " of " +
                            std::to_string(n) + " (line 1) was expected",
                        where(l));
    if (int(tok.size()) < col)
      throw ConfigError("expected " + std::to_string(col) + " columns (" + props + "), got " +
                            std::to_string(tok.size()),
                        where(l));
    if (int(tok.size()) > col)
      throw ConfigError(std::to_string(tok.size()) + " columns, more than the " +
                            std::to_string(col) + " that Properties declares (" + props +
                            "); declare every column in Properties (name:type:count)",
                        where(l));
    auto num = [&](int c) {
      char* end = nullptr;
      const double d = std::strtod(tok[c].c_str(), &end);
      if (end == tok[c].c_str() || *end != '\0' || !std::isfinite(d))
        throw ConfigError("column " + std::to_string(c + 1) + " is not a number: '" + tok[c] + "'",
                          where(l));
      return d;
    };
    if (c_id >= 0) {
      const std::string& s = tok[c_id];
      char* end = nullptr;
      errno = 0;
      const long long id = std::strtoll(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || errno == ERANGE)
        throw ConfigError(
            "column " + std::to_string(c_id + 1) + " (id) is not a whole number: '" + s + "'",
            where(l));
      if (const auto [it, fresh] = first_line_of_id.emplace(id, l); !fresh)
        throw ConfigError("atom id " + s + " appears twice (first at line " +
                              std::to_string(it->second) + "); ids must be unique",
                          where(l));
    }
    const std::string& sp = tok[c_species];
    double m = 0;
    if (c_mass >= 0) {
      m = num(c_mass);
      if (!(m > 0))
        throw ConfigError("mass must be > 0 amu, got " + tok[c_mass] + " (column " +
                              std::to_string(c_mass + 1) + ", mass)",
                          where(l));
    } else if (masses.count(sp))
      m = masses.at(sp);
    else
      m = standard_mass(sp);
    if (!(m > 0))
      throw ConfigError("no mass for species '" + sp + "': give masses = {" + sp + " = ...} (amu)",
                        where(l));
    const std::size_t idx =
        scene.particles.add(kind, Vec3(num(c_pos), num(c_pos + 1), num(c_pos + 2)), m, 0);
    if (c_velo >= 0) scene.particles.v()[idx] = Vec3(num(c_velo), num(c_velo + 1), num(c_velo + 2));
  }
  // Only one frame, and exactly n atoms: anything but blank lines after them is refused.
  while (std::getline(in, line)) {
    ++l;
    if (!blank(line))
      throw ConfigError("line 1 says " + std::to_string(n) +
                            " atoms but more lines follow them (only one frame is read)",
                        where(l));
  }
  return std::size_t(n);
}

}  // namespace mdsph
