#include "engine/build/lammps_data.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "engine/build/setup_checks.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/input_file.hpp"

namespace mdsph {

namespace {

using uchar = unsigned char;

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(uchar(s[a]))) ++a;
  while (b > a && std::isspace(uchar(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  std::string t;
  while (is >> t) out.push_back(t);
  return out;
}

// One line of the file: the text before '#' (trimmed) and the comment after it (trimmed).
struct Line {
  std::string text, comment;
  long number = 0;
};

// The section keywords of LAMMPS read_data. Atoms, Velocities and Masses are read; the
// coefficient sections of pair styles are skipped (the scene sets the potential); the rest
// belong to other atom styles and are refused.
const std::set<std::string>& section_names() {
  static const std::set<std::string> names = {"Atoms",
                                              "Velocities",
                                              "Masses",
                                              "Pair Coeffs",
                                              "PairIJ Coeffs",
                                              "Bonds",
                                              "Angles",
                                              "Dihedrals",
                                              "Impropers",
                                              "Ellipsoids",
                                              "Lines",
                                              "Triangles",
                                              "Bodies",
                                              "Bond Coeffs",
                                              "Angle Coeffs",
                                              "Dihedral Coeffs",
                                              "Improper Coeffs",
                                              "BondBond Coeffs",
                                              "BondAngle Coeffs",
                                              "MiddleBondTorsion Coeffs",
                                              "EndBondTorsion Coeffs",
                                              "AngleTorsion Coeffs",
                                              "AngleAngleTorsion Coeffs",
                                              "BondBond13 Coeffs",
                                              "AngleAngle Coeffs"};
  return names;
}

bool is_section(const std::string& text) {
  // "Pair Coeffs" may be written with more spaces: compare word by word.
  const auto words = split(text);
  std::string joined;
  for (const auto& w : words) joined += (joined.empty() ? "" : " ") + w;
  return section_names().count(joined) > 0;
}

std::string section_of(const std::string& text) {
  std::string joined;
  for (const auto& w : split(text)) joined += (joined.empty() ? "" : " ") + w;
  return joined;
}

bool looks_numeric(const std::string& text) {
  return !text.empty() &&
         (std::isdigit(uchar(text[0])) || text[0] == '-' || text[0] == '+' || text[0] == '.');
}

std::string axis_name(int a) {
  return std::string(1, char('x' + a));
}

}  // namespace

std::array<char, 3> parse_lammps_boundary(const std::string& letters, const std::string& what) {
  std::string s;
  for (char c : letters)
    if (!std::isspace(uchar(c))) s += c;
  const std::string valid =
      " must be three LAMMPS boundary letters, one per axis x y z, from p (periodic), f (fixed), "
      "s (shrink-wrapped) and m (shrink-wrapped with a minimum), e.g. \"ppp\" or \"pfp\"; got \"" +
      letters + "\"";
  if (s.size() != 3) throw ConfigError(what + valid);
  std::array<char, 3> out{};
  for (int a = 0; a < 3; ++a) {
    if (s[a] != 'p' && s[a] != 'f' && s[a] != 's' && s[a] != 'm') throw ConfigError(what + valid);
    out[a] = s[a];
  }
  return out;
}

LammpsDataResult read_lammps_data(Scene& scene, const std::string& path,
                                  const LammpsDataOptions& options) {
  require_regular_file(path, "LAMMPS data file");
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open LAMMPS data file '" + path + "'");
  return read_lammps_data(scene, in, path, options);
}

LammpsDataResult read_lammps_data(Scene& scene, std::istream& in, const std::string& path,
                                  const LammpsDataOptions& options) {
  auto where = [&](long l) { return path + ":" + std::to_string(l); };
  std::vector<Line> lines;
  {
    std::string raw;
    long number = 0;
    while (std::getline(in, raw)) {
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      Line l;
      l.number = number;
      const std::size_t hash = raw.find('#');
      // Line 1 is the title: LAMMPS ignores it whole.
      if (number == 1) {
        l.comment = raw;
      } else {
        l.text = trim(raw.substr(0, hash));
        if (hash != std::string::npos) l.comment = trim(raw.substr(hash + 1));
      }
      lines.push_back(std::move(l));
    }
  }
  if (lines.empty())
    throw ConfigError(
        "empty file, expected a LAMMPS data file (a title line, the header, then "
        "the Masses and Atoms sections)",
        where(1));
  const long last_line = lines.back().number;

  // Numbers of a line: whole numbers (ids, types, counts, image flags) and reals.
  auto integer = [&](const std::string& tok, const char* what, long l) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(tok.c_str(), &end, 10);
    if (end == tok.c_str() || *end != '\0' || errno == ERANGE)
      throw ConfigError(std::string(what) + " must be a whole number, got '" + tok + "'", where(l));
    return v;
  };
  auto real = [&](const std::string& tok, const char* what, long l) {
    char* end = nullptr;
    const double d = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      throw ConfigError(std::string(what) + " is not a number: '" + tok + "'", where(l));
    if (!std::isfinite(d))
      throw ConfigError(std::string(what) + " must be finite, got '" + tok + "'", where(l));
    return d;
  };

  // ---- header: counts and box, up to the first section keyword ----
  long long n_atoms = -1, n_types = -1;
  long atoms_at = 0, types_at = 0;
  std::array<bool, 3> have_box{false, false, false};
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::size_t k = 1;
  for (; k < lines.size(); ++k) {
    const Line& ln = lines[k];
    if (ln.text.empty()) continue;
    if (is_section(ln.text)) break;
    const auto t = split(ln.text);
    const long l = ln.number;
    auto count = [&](const char* what) {
      const long long c = integer(t[0], what, l);
      if (c < 0) throw ConfigError(std::string(what) + " must not be negative", where(l));
      return c;
    };
    auto not_atomic = [&](const std::string& what) {
      throw ConfigError("'" + ln.text + "': " + what +
                            " belong to molecular atom styles; only atom_style atomic is supported "
                            "(a count of 0 is accepted)",
                        where(l));
    };
    if (t.size() == 2 && t[1] == "atoms") {
      if (n_atoms >= 0) throw ConfigError("'atoms' is given twice in the header", where(l));
      n_atoms = count("the atom count");
      atoms_at = l;
    } else if (t.size() == 3 && t[1] == "atom" && t[2] == "types") {
      if (n_types >= 0) throw ConfigError("'atom types' is given twice in the header", where(l));
      n_types = count("the number of atom types");
      types_at = l;
    } else if (t.size() == 4 && t[2].size() == 3 && t[3].size() == 3 && t[2][0] == t[3][0] &&
               t[2][0] >= 'x' && t[2][0] <= 'z' && t[2].substr(1) == "lo" &&
               t[3].substr(1) == "hi") {
      const int a = t[2][0] - 'x';
      if (have_box[a])
        throw ConfigError("'" + t[2] + " " + t[3] + "' is given twice in the header", where(l));
      lo[a] = real(t[0], (t[2] + " (Å)").c_str(), l);
      hi[a] = real(t[1], (t[3] + " (Å)").c_str(), l);
      if (!(hi[a] > lo[a]))
        throw ConfigError(t[3] + " must exceed " + t[2] + " (Å), got " + t[0] + " " + t[1],
                          where(l));
      have_box[a] = true;
    } else if (t.size() == 6 && t[3] == "xy" && t[4] == "xz" && t[5] == "yz") {
      throw ConfigError(
          "triclinic boxes ('xy xz yz' tilt factors) are not supported: mdsph boxes "
          "are orthorhombic (xlo xhi, ylo yhi, zlo zhi only; remove the line if "
          "every tilt is 0)",
          where(l));
    } else if (t.size() == 2 && (t[1] == "bonds" || t[1] == "angles" || t[1] == "dihedrals" ||
                                 t[1] == "impropers" || t[1] == "ellipsoids" || t[1] == "lines" ||
                                 t[1] == "triangles" || t[1] == "bodies")) {
      if (count(("the number of " + t[1]).c_str()) > 0) not_atomic(t[1]);
    } else if (t.size() == 3 && t[2] == "types" &&
               (t[1] == "bond" || t[1] == "angle" || t[1] == "dihedral" || t[1] == "improper")) {
      if (count(("the number of " + t[1] + " types").c_str()) > 0) not_atomic(t[1] + " types");
    } else if (t.size() == 5 && t[1] == "extra" && t[3] == "per" && t[4] == "atom") {
      if (count("the extra count") > 0) not_atomic("extra " + t[2] + "s per atom");
    } else {
      throw ConfigError("unrecognised header line '" + ln.text +
                            "'; expected 'N atoms', 'M atom types', 'xlo xhi', 'ylo yhi' or "
                            "'zlo zhi' (atom_style atomic, orthorhombic box), or a section "
                            "keyword (Masses, Atoms, Velocities, Pair Coeffs)",
                        where(l));
    }
  }
  const long header_end = k < lines.size() ? lines[k].number : last_line;
  if (n_atoms < 0)
    throw ConfigError("the header has no 'N atoms' line (it must come before the sections)",
                      where(header_end));
  if (n_atoms == 0) throw ConfigError("the file has 0 atoms", where(atoms_at));
  if (n_types < 0)
    throw ConfigError("the header has no 'M atom types' line (it must come before the sections)",
                      where(header_end));
  if (n_types == 0) throw ConfigError("the file has 0 atom types", where(types_at));
  if (n_types > INT_MAX) throw ConfigError("too many atom types", where(types_at));
  for (int a = 0; a < 3; ++a)
    if (!have_box[a])
      throw ConfigError("the header has no '" + axis_name(a) + "lo " + axis_name(a) +
                            "hi' line: give the box as xlo xhi, ylo yhi, zlo zhi (Å)",
                        where(header_end));
  check_particle_cap(scene, double(n_atoms),
                     "read_lammps_data: " + std::to_string(n_atoms) + " atoms in " + path);

  // Along a non-periodic axis: f = atoms must lie in the box; s, m = the box grows to hold them.
  std::array<bool, 3> periodic{};
  for (int a = 0; a < 3; ++a) periodic[a] = options.boundary[a] == 'p';

  // ---- sections ----
  struct Atom {
    long long id = 0;
    int type = 0;
    Vec3 x = Vec3::Zero(), v = Vec3::Zero();
    long line = 0;
  };
  std::vector<Atom> atoms;
  std::unordered_map<long long, std::size_t> index_of;
  std::vector<double> masses(std::size_t(n_types) + 1, 0.0);
  std::vector<long> mass_at(std::size_t(n_types) + 1, 0);
  std::map<std::string, long> seen;
  LammpsDataResult result;
  std::string previous;  // the last section read and its count, for "more lines" messages
  long long previous_count = 0;
  while (true) {
    while (k < lines.size() && lines[k].text.empty()) ++k;
    if (k >= lines.size()) break;
    const Line& head = lines[k];
    if (!is_section(head.text)) {
      if (!previous.empty() && looks_numeric(head.text))
        throw ConfigError("the " + previous + " section has more lines than the " +
                              std::to_string(previous_count) +
                              (previous == "Masses" || previous == "Pair Coeffs" ? " atom types"
                               : previous == "PairIJ Coeffs"                     ? " type pairs"
                                                                                 : " atoms") +
                              " the header declares",
                          where(head.number));
      throw ConfigError("unknown section '" + head.text +
                            "'; atom_style atomic files have Masses, Atoms, Velocities and "
                            "coefficient sections (Pair Coeffs, PairIJ Coeffs: skipped)",
                        where(head.number));
    }
    const std::string name = section_of(head.text);
    const long at = head.number;
    if (seen.count(name))
      throw ConfigError(
          "a second " + name + " section (the first is at line " + std::to_string(seen[name]) + ")",
          where(at));
    seen[name] = at;
    ++k;
    long long n = 0;
    if (name == "Atoms" || name == "Velocities")
      n = n_atoms;
    else if (name == "Masses" || name == "Pair Coeffs")
      n = n_types;
    else if (name == "PairIJ Coeffs")
      n = n_types * (n_types + 1) / 2;
    else
      throw ConfigError("the " + name +
                            " section belongs to another atom style or to bonded "
                            "interactions; only atom_style atomic (Masses, Atoms, Velocities) is "
                            "supported",
                        where(at));
    if (name == "Atoms" && !head.comment.empty() && head.comment != "atomic")
      throw ConfigError("the Atoms section is of style '" + head.comment +
                            "'; only atom_style atomic is supported (id type x y z, optionally "
                            "followed by the image flags ix iy iz)",
                        where(at));
    if (name == "Velocities" && !seen.count("Atoms"))
      throw ConfigError("the Velocities section comes before the Atoms section", where(at));
    // The section's n lines: blank lines before the first, none among them.
    while (k < lines.size() && lines[k].text.empty()) ++k;
    std::vector<const Line*> body;
    for (long long i = 0; i < n; ++i, ++k) {
      const bool ended = k >= lines.size() || lines[k].text.empty() || is_section(lines[k].text);
      if (ended) {
        const std::string what =
            name == "Atoms" || name == "Velocities"
                ? std::to_string(n_atoms) + " atoms (line " + std::to_string(atoms_at) + ")"
                : std::to_string(n_types) + " atom types (line " + std::to_string(types_at) + ")";
        throw ConfigError("the " + name + " section (line " + std::to_string(at) + ") ends after " +
                              std::to_string(i) + " lines, but the header declares " + what,
                          where(k < lines.size() ? lines[k].number : last_line));
      }
      body.push_back(&lines[k]);
    }
    previous = name;
    previous_count = n;
    if (name == "Pair Coeffs" || name == "PairIJ Coeffs") {
      result.warnings.push_back(where(at) + ": skipped the " + name + " section (" +
                                std::to_string(n) + " lines): the scene's engines set the " +
                                "potential");
      continue;
    }
    for (const Line* ln : body) {
      const auto t = split(ln->text);
      const long l = ln->number;
      if (name == "Masses") {
        if (t.size() != 2)
          throw ConfigError("a Masses line must be 'type mass' (amu), got '" + ln->text + "'",
                            where(l));
        const long long type = integer(t[0], "the atom type", l);
        if (type < 1 || type > n_types)
          throw ConfigError("atom type " + t[0] + " is outside 1.." + std::to_string(n_types) +
                                " (the header's atom types, line " + std::to_string(types_at) + ")",
                            where(l));
        if (mass_at[type])
          throw ConfigError("atom type " + t[0] + " has a second mass (the first at line " +
                                std::to_string(mass_at[type]) + ")",
                            where(l));
        const double m = real(t[1], "the mass (amu)", l);
        if (!(m > 0)) throw ConfigError("the mass must be positive (amu), got " + t[1], where(l));
        masses[type] = m;
        mass_at[type] = l;
      } else if (name == "Atoms") {
        if (t.size() != 5 && t.size() != 8)
          throw ConfigError(
              "an Atoms line (atom_style atomic) has 5 columns 'id type x y z' or 8 "
              "'id type x y z ix iy iz', got " +
                  std::to_string(t.size()) +
                  " (other atom styles, e.g. charge or full, are not supported)",
              where(l));
        Atom atom;
        atom.line = l;
        atom.id = integer(t[0], "the atom id", l);
        if (atom.id < 1 || atom.id > INT_MAX)
          throw ConfigError(
              "the atom id must be from 1 to " + std::to_string(INT_MAX) + ", got " + t[0],
              where(l));
        const long long type = integer(t[1], "the atom type", l);
        if (type < 1 || type > n_types)
          throw ConfigError("atom type " + t[1] + " is outside 1.." + std::to_string(n_types) +
                                " (the header's atom types, line " + std::to_string(types_at) + ")",
                            where(l));
        atom.type = int(type);
        static const char* coord[3] = {"x (Å)", "y (Å)", "z (Å)"};
        for (int a = 0; a < 3; ++a) atom.x[a] = real(t[2 + a], coord[a], l);
        if (t.size() == 8)  // image flags: checked, not kept (mdsph does not count crossings)
          for (int a = 0; a < 3; ++a) {
            const long long im = integer(t[5 + a], "an image flag", l);
            if (im < INT_MIN || im > INT_MAX)
              throw ConfigError("image flag " + t[5 + a] + " is out of range", where(l));
          }
        for (int a = 0; a < 3; ++a)
          if (options.boundary[a] == 'f' && (atom.x[a] < lo[a] || atom.x[a] > hi[a])) {
            std::ostringstream os;
            os.precision(17);
            os << "atom id " << atom.id << " has " << axis_name(a) << " = " << atom.x[a]
               << " Å, outside the box [" << lo[a] << ", " << hi[a] << "] Å along " << axis_name(a)
               << ", which boundary letter 'f' makes non-periodic and fixed "
               << "(use 's' or 'm' to let the box grow to hold the atoms, or 'p')";
            throw ConfigError(os.str(), where(l));
          }
        if (auto it = index_of.find(atom.id); it != index_of.end())
          throw ConfigError("atom id " + t[0] + " appears twice (first at line " +
                                std::to_string(atoms[it->second].line) + ")",
                            where(l));
        index_of.emplace(atom.id, atoms.size());
        atoms.push_back(atom);
      } else {  // Velocities
        if (t.size() != 4)
          throw ConfigError("a Velocities line must be 'id vx vy vz' (Å/ps), got " +
                                std::to_string(t.size()) + " columns",
                            where(l));
        const long long id = integer(t[0], "the atom id", l);
        auto it = index_of.find(id);
        if (it == index_of.end())
          throw ConfigError(
              "velocity of atom id " + t[0] + ", which the Atoms section does not have", where(l));
        static const char* comp[3] = {"vx (Å/ps)", "vy (Å/ps)", "vz (Å/ps)"};
        Atom& atom = atoms[it->second];
        if (atom.line < 0)
          throw ConfigError("atom id " + t[0] + " has a second velocity line", where(l));
        for (int a = 0; a < 3; ++a) atom.v[a] = real(t[1 + a], comp[a], l);
        atom.line = -atom.line;  // marks "velocity read"
      }
    }
    if (name == "Velocities") result.velocities = true;
  }
  if (!seen.count("Atoms"))
    throw ConfigError(
        "the file has no Atoms section (the header declares " + std::to_string(n_atoms) + " atoms)",
        where(last_line));

  // Masses: the scene's list replaces the Masses section.
  if (!options.masses.empty()) {
    if (options.masses.size() != std::size_t(n_types))
      throw ConfigError("masses gives " + std::to_string(options.masses.size()) +
                            " masses, but the file has " + std::to_string(n_types) +
                            " atom types (line " + std::to_string(types_at) +
                            "): give one mass per type, in type order",
                        path);
    for (std::size_t t = 0; t < options.masses.size(); ++t) {
      if (!(options.masses[t] > 0) || !std::isfinite(options.masses[t]))
        throw ConfigError("masses: the mass of type " + std::to_string(t + 1) +
                          " must be a positive number (amu)");
      masses[t + 1] = options.masses[t];
    }
  } else {
    for (long long t = 1; t <= n_types; ++t)
      if (!mass_at[t])
        throw ConfigError("no mass for atom type " + std::to_string(t) +
                              (seen.count("Masses") ? ": the Masses section has no line for it"
                                                    : ": the file has no Masses section") +
                              "; add it, or give masses = {m1, m2, ...} (amu, one per type)",
                          where(seen.count("Masses") ? seen["Masses"] : types_at));
  }

  // Shrink-wrapped axes (s, m): the box grows to hold every atom.
  for (int a = 0; a < 3; ++a)
    if (options.boundary[a] == 's' || options.boundary[a] == 'm')
      for (const Atom& atom : atoms) {
        lo[a] = std::min(lo[a], atom.x[a]);
        hi[a] = std::max(hi[a], atom.x[a]);
      }

  scene.box.lo = lo;
  scene.box.hi = hi;
  scene.box.periodic = periodic;
  std::sort(atoms.begin(), atoms.end(), [](const Atom& a, const Atom& b) { return a.id < b.id; });
  auto& ps = scene.particles;
  ps.allocate("lammps_id");
  ps.allocate("atom_type");
  for (const Atom& atom : atoms) {
    const std::size_t i = ps.add(options.kind, atom.x, masses[std::size_t(atom.type)], 0);
    ps.v()[i] = atom.v;
    ps.get<int>("lammps_id")[i] = int(atom.id);
    ps.get<int>("atom_type")[i] = atom.type;
  }
  result.atoms = atoms.size();
  result.types = int(n_types);
  return result;
}

namespace {

// The particles of `kinds`, in memory order.
std::vector<std::size_t> rows_of(const ParticleStore& ps, unsigned kinds) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (kinds & (1u << unsigned(ps.kind()[i]))) rows.push_back(i);
  return rows;
}

void assign_types(const ParticleStore& ps, const std::vector<std::size_t>& rows,
                  std::vector<int>& types, std::vector<double>& type_mass) {
  // Types: the atom types read, when every written particle has one and the types written are
  // 1..M without gaps; else one type per distinct mass, in ascending order of mass.
  types.assign(ps.size(), 0);
  type_mass.clear();
  const std::vector<int>* at = ps.has("atom_type") ? &ps.get<int>("atom_type") : nullptr;
  bool keep_types =
      at && std::all_of(rows.begin(), rows.end(), [&](std::size_t i) { return (*at)[i] > 0; });
  if (keep_types) {
    int m = 0;
    for (std::size_t i : rows) m = std::max(m, (*at)[i]);
    type_mass.assign(std::size_t(m), 0.0);
    for (std::size_t i : rows) {
      double& tm = type_mass[std::size_t((*at)[i] - 1)];
      if (tm != 0.0 && tm != ps.m()[i]) {
        std::ostringstream os;
        os.precision(17);
        os << "LAMMPS data file: atom type " << (*at)[i] << " has two masses, " << tm << " and "
           << ps.m()[i] << " amu (particle id " << ps.id()[i] << ")";
        throw ConfigError(os.str());
      }
      tm = ps.m()[i];
      types[i] = (*at)[i];
    }
    keep_types = std::all_of(type_mass.begin(), type_mass.end(), [](double x) { return x > 0; });
  }
  if (!keep_types) {
    std::vector<double> distinct;
    for (std::size_t i : rows) distinct.push_back(ps.m()[i]);
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    type_mass = distinct;
    for (std::size_t i : rows)
      types[i] =
          int(std::lower_bound(distinct.begin(), distinct.end(), ps.m()[i]) - distinct.begin()) + 1;
  }
}

}  // namespace

void check_lammps_types(const Scene& scene, unsigned kinds) {
  std::vector<int> types;
  std::vector<double> type_mass;
  assign_types(scene.particles, rows_of(scene.particles, kinds), types, type_mass);
}

std::string format_lammps_data(const Scene& scene, unsigned kinds, const std::string& title) {
  const auto& ps = scene.particles;
  std::vector<std::size_t> rows = rows_of(ps, kinds);
  // Ids: the LAMMPS ids read, when every written particle has one; else mdsph id + 1.
  const std::vector<int>* lid = ps.has("lammps_id") ? &ps.get<int>("lammps_id") : nullptr;
  const bool keep_ids =
      lid && std::all_of(rows.begin(), rows.end(), [&](std::size_t i) { return (*lid)[i] > 0; });
  std::vector<long long> ids(ps.size(), 0);
  for (std::size_t i : rows) ids[i] = keep_ids ? (*lid)[i] : ps.id()[i] + 1;
  std::sort(rows.begin(), rows.end(),
            [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  std::vector<int> types;
  std::vector<double> type_mass;  // index type - 1
  assign_types(ps, rows, types, type_mass);
  std::string out;
  out.reserve(200 + rows.size() * 200);
  char buf[320];
  auto put = [&](const char* fmt, auto... args) {
    const int w = std::snprintf(buf, sizeof buf, fmt, args...);
    out.append(buf, std::size_t(std::min<int>(w, int(sizeof buf) - 1)));
  };
  std::string first = title;
  std::replace(first.begin(), first.end(), '\n', ' ');
  out += first + "\n\n";
  put("%zu atoms\n%zu atom types\n\n", rows.size(), type_mass.size());
  const char* axes[3] = {"xlo xhi", "ylo yhi", "zlo zhi"};
  for (int a = 0; a < 3; ++a) put("%.17g %.17g %s\n", scene.box.lo[a], scene.box.hi[a], axes[a]);
  out += "\nMasses\n\n";
  for (std::size_t t = 0; t < type_mass.size(); ++t) put("%zu %.17g\n", t + 1, type_mass[t]);
  out += "\nAtoms # atomic\n\n";
  for (std::size_t i : rows) {
    // Wrapped into the box along periodic axes (between neighbour-list builds a position may
    // lie outside it), so that image flags 0 are right for LAMMPS.
    const Vec3 x = scene.box.wrap(ps.x()[i]);
    put("%lld %d %.17g %.17g %.17g 0 0 0\n", ids[i], types[i], x[0], x[1], x[2]);
  }
  out += "\nVelocities\n\n";
  for (std::size_t i : rows) {
    const Vec3& v = ps.v()[i];
    put("%lld %.17g %.17g %.17g\n", ids[i], v[0], v[1], v[2]);
  }
  return out;
}

}  // namespace mdsph
