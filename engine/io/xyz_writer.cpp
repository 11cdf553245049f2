#include "engine/io/xyz_writer.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <system_error>
#include <type_traits>

#include "engine/build/builders.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/tensor.hpp"
#include "engine/io/output_files.hpp"
#include "engine/io/output_folder.hpp"

namespace mdsph {

namespace {

// The fields every file holds as its fixed columns (species and pos come first).
bool fixed_column(const std::string& name) {
  return name == "id" || name == "kind" || name == "group" || name == "position";
}

// Shortest decimal form that reads back to the same double (std::to_chars).
void put(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
void put_int(std::string& out, std::int64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

// A name written inside a quoted header value or a species column: no blanks, no quotes.
bool plain_name(const std::string& s) {
  return !s.empty() && std::none_of(s.begin(), s.end(), [](char c) {
    return std::isspace(static_cast<unsigned char>(c)) || c == '"' || c == '=';
  });
}

// The step number of a file PREFIX_DIGITS.xyz (at least 6 digits), or -1 for any other name.
long numbered_step(const std::string& name, const std::string& prefix) {
  const std::string head = prefix + "_", tail = ".xyz";
  if (name.size() < head.size() + 6 + tail.size() || name.rfind(head, 0) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return -1;
  const std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (digits.size() > 18 || !std::all_of(digits.begin(), digits.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      }))
    return -1;
  return std::stol(digits);
}

}  // namespace

ParamSchema XYZWriter::schema() {
  return {
      p_int("every", 100, 0, {}, "steps", "write every N steps (0 = never); step 0 included"),
      p_string("prefix", std::string("particles"),
               "file name prefix inside the output folder (files PREFIX_NNNNNN.xyz)"),
      p_list("fields", {},
             "columns after species, pos, id, kind and group: any particle field by name, or "
             "von_mises, in catalogue order (default: velocity, force, mass, potential_energy, "
             "stress, von_mises, density, pressure, plastic_strain, as the scene provides them)"),
      p_int("average", 1, 1, {}, "steps",
            "stress and von_mises are the mean stress over the last `average` steps up to each "
            "file (<= every; 1 = instantaneous), as VTKWriter's"),
      p_list("species", {},
             "species names by mass, \"Name=mass\" (amu), e.g. {\"Al=26.98\"}: a particle whose "
             "mass is within 1e-6 (relative) of a listed mass gets its name, otherwise the name "
             "of read_xyz's built-in table (H C N O Al Si Ar Fe Ni Cu) that matches, otherwise X"),
  };
}

XYZWriter::XYZWriter(const ParamTable& p)
    : Engine(p), prefix_(p.get_string("prefix")), requested_(p.get_list("fields")) {
  trigger_.every = p.get_int("every");
  trigger_.window = p.get_int("average");
  if (trigger_.every > 0 && trigger_.window > trigger_.every)
    throw ConfigError("XYZWriter: average (" + std::to_string(trigger_.window) +
                      " steps) must not exceed every (" + std::to_string(trigger_.every) + ")");
  for (const auto& f : requested_) io::output_field(f, "XYZWriter: fields");
  if (prefix_.empty() || prefix_.find('/') != std::string::npos)
    throw ConfigError("XYZWriter: prefix must be a non-empty file name without '/'");
  for (const auto& entry : p.get_list("species")) {
    const std::size_t eq = entry.find('=');
    const std::string name = entry.substr(0, eq);
    double mass = 0;
    bool ok = eq != std::string::npos && plain_name(name);
    if (ok) {
      const std::string m = entry.substr(eq + 1);
      const auto r = std::from_chars(m.data(), m.data() + m.size(), mass);
      ok = r.ec == std::errc() && r.ptr == m.data() + m.size() && std::isfinite(mass) && mass > 0;
    }
    if (!ok)
      throw ConfigError("XYZWriter: species entry '" + entry +
                        "' must be \"Name=mass\": a name without blanks or quotes and a "
                        "positive mass in amu, e.g. \"Al=26.98\"");
    species_.emplace_back(name, mass);
  }
  for (const auto& [name, mass] : standard_masses()) species_.emplace_back(name, mass);
}

std::string XYZWriter::file_name(long step) const {
  char num[32];
  std::snprintf(num, sizeof num, "_%06ld.xyz", step);
  return prefix_ + num;
}

std::string XYZWriter::column_name(const io::OutputField& f) {
  return f.name == "velocity" ? "velo" : f.name;
}

const std::string& XYZWriter::species_of(double mass) const {
  static const std::string kUnknown = "X";
  for (const auto& [name, m] : species_)
    if (std::abs(mass - m) <= 1e-6 * m) return name;
  return kUnknown;
}

void XYZWriter::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("mass");  // the species
  access.writes_file(prefix_ + "_NNNNNN.xyz");
  if (requested_.empty()) {
    for (const auto& f : field_catalogue())
      if (f.default_output()) access.reads_if_available(f.name);
    return;
  }
  std::vector<std::string> read;  // once each (von_mises and stress both read stress)
  for (const auto& a : requested_) {
    const std::string& f = io::output_field(a, "XYZWriter").source->name;
    if (f == "position" || f == "mass" || std::find(read.begin(), read.end(), f) != read.end())
      continue;
    read.push_back(f);
    access.reads(f);
  }
}

void XYZWriter::setup(Scene& scene) {
  columns_ = io::resolve_output_fields(scene.particles, requested_, "XYZWriter", fixed_column);
  for (const auto& g : scene.group_names)
    if (!plain_name(g))
      throw ConfigError("XYZWriter: group name '" + g +
                        "' cannot be listed in the Groups key of the XYZ header: group names "
                        "written there must have no blanks, quotes or '='");
}

std::string XYZWriter::frame(const Scene& scene, const std::vector<Sym6>* stress) const {
  const auto& ps = scene.particles;
  const std::size_t n = ps.size();
  const Box& box = scene.box;
  std::string out;
  out.reserve(256 + n * (40 + 24 * columns_.size()));

  // Line 1: the count. Line 2: the header keys.
  put_int(out, std::int64_t(n));
  out += "\nLattice=\"";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      if (r || c) out += ' ';
      if (r == c)
        put(out, box.hi[r] - box.lo[r]);
      else
        out += '0';
    }
  out += "\" Origin=\"";
  for (int a = 0; a < 3; ++a) {
    if (a) out += ' ';
    put(out, box.lo[a]);
  }
  out += "\" Properties=species:S:1:pos:R:3:id:I:1:kind:I:1:group:I:1";
  std::string units = "pos:A";
  for (const auto& f : columns_) {
    const bool integer = !f.von_mises && f.source->type == FieldType::Int;
    out += ':' + column_name(f) + (integer ? ":I:" : ":R:") + std::to_string(f.components);
    if (!integer) units += ' ' + column_name(f) + ':' + io::ascii_unit(f.unit);
  }
  out += " pbc=\"";
  for (int a = 0; a < 3; ++a) out += std::string(a ? " " : "") + (box.periodic[a] ? "T" : "F");
  out += "\" Time=";
  put(out, scene.time);
  out += " Step=";
  put_int(out, scene.step);
  out += " Units=\"" + units + " Time:ps\" Kinds=\"MD SPH\"";
  if (!scene.group_names.empty()) {
    out += " Groups=\"";
    for (std::size_t k = 0; k < scene.group_names.size(); ++k)
      out += (k ? " " : "") + scene.group_names[k];
    out += '"';
  }
  out += '\n';

  // One writer per column: appends " value..." of particle i.
  std::vector<std::function<void(std::string&, std::size_t)>> writers;
  for (const auto& f : columns_) {
    const double scale = f.scale;
    const int nc = f.components;
    auto add = [&](const auto& data) {
      using T = typename std::decay_t<decltype(data)>::value_type;
      writers.emplace_back([&data, scale, nc, vm = f.von_mises](std::string& s, std::size_t i) {
        if constexpr (std::is_integral_v<T>) {
          (void)scale, (void)nc, (void)vm;  // used by the real-valued columns only
          s += ' ';
          put_int(s, std::int64_t(data[i]));
        } else if constexpr (std::is_same_v<T, Sym6>) {
          if (vm) {
            s += ' ';
            put(s, von_mises(data[i]) * scale);
            return;
          }
          for (int c = 0; c < nc; ++c) s += ' ', put(s, io::component(data[i], c) * scale);
        } else {
          (void)vm;
          for (int c = 0; c < nc; ++c) s += ' ', put(s, io::component(data[i], c) * scale);
        }
      });
    };
    if (f.source->name == "stress" && stress)
      add(*stress);
    else
      ps.visit(f.source->name, add);
  }

  // The particles in id order (the store's order changes with the spatial sort).
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), std::size_t(0));
  const auto& id = ps.id();
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
  for (const std::size_t i : order_) {
    out += species_of(ps.m()[i]);
    for (int a = 0; a < 3; ++a) out += ' ', put(out, ps.x()[i][a]);
    out += ' ';
    put_int(out, id[i]);
    out += ' ';
    put_int(out, ps.kind()[i]);
    out += ' ';
    put_int(out, std::int64_t(ps.group()[i]));
    for (const auto& w : writers) w(out, i);
    out += '\n';
  }
  return out;
}

void XYZWriter::step(Scene& scene) {
  // The stress of the file: the mean over the window ending here, or the instantaneous one.
  if (!window_.sample(scene.particles, trigger_, scene.step)) return;
  write_file_atomically(output_path(scene, file_name(scene.step)), frame(scene, window_.stress()));
}

void XYZWriter::reordered(Scene&, const std::vector<std::int32_t>& new_index_of_old) {
  window_.reordered(new_index_of_old);
}

// On restart (scene.step is the checkpoint's step): the files of steps after the checkpoint,
// which a killed run wrote, are removed; the restarted run writes them again.
void XYZWriter::persist(Scene& scene, StateIO& io) {
  window_.persist(io);  // "stress_sum", "samples"
  if (!io.loading() || scene.dry_run) return;
  std::error_code ec;
  std::vector<std::filesystem::path> later;
  for (const auto& entry : std::filesystem::directory_iterator(scene.output_dir, ec)) {
    const long s = numbered_step(entry.path().filename().string(), prefix_);
    if (s > scene.step && is_own_output(scene, entry.path().filename().string()))
      later.push_back(entry.path());
  }
  for (const auto& p : later) std::filesystem::remove(p, ec);
}

}  // namespace mdsph
