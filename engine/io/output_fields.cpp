#include "engine/io/output_fields.hpp"

#include <algorithm>

#include "engine/core/errors.hpp"
#include "engine/core/units.hpp"

namespace mdsph::io {

namespace {

constexpr const char* kVonMises = "von_mises";

}  // namespace

const std::vector<std::string>& output_field_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& f : field_catalogue()) {
      if (f.resource()) continue;
      v.push_back(f.name);
      if (f.name == "stress") v.push_back(kVonMises);
    }
    return v;
  }();
  return names;
}

OutputField output_field(const std::string& name, const std::string& owner) {
  const bool vm = name == kVonMises;
  const FieldInfo* info = find_field(vm ? "stress" : name);
  if (!info || info->resource()) {
    std::string valid;
    for (const auto& n : output_field_names()) valid += (valid.empty() ? "" : ", ") + n;
    throw ConfigError(owner + ": unknown field '" + name + "'; valid fields: " + valid);
  }
  OutputField f{name, info, vm, vm ? 1 : components(info->type), 1.0, info->unit};
  if (info->unit == "eV/Å³") f.scale = units::kEvPerA3ToGPa, f.unit = "GPa";
  return f;
}

std::vector<OutputField> resolve_output_fields(
    const ParticleStore& ps, const std::vector<std::string>& requested, const std::string& owner,
    const std::function<bool(const std::string&)>& skip) {
  std::vector<OutputField> out;
  for (const auto& a : output_field_names()) {
    if (skip && skip(a)) continue;
    OutputField f = output_field(a, owner);
    const bool wanted = requested.empty()
                            ? f.von_mises || f.source->default_output()
                            : std::find(requested.begin(), requested.end(), a) != requested.end();
    if (wanted && ps.has(f.source->name)) out.push_back(std::move(f));
  }
  return out;
}

std::vector<std::string> component_names(const OutputField& f, bool vtk) {
  if (f.von_mises) return {};
  switch (f.source->type) {
    case FieldType::Vec3:
      if (vtk) return {};
      return {"x", "y", "z"};
    case FieldType::Sym6:
      if (vtk) return {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
      return {"xx", "yy", "zz", "xy", "yz", "xz"};
    case FieldType::Mat3:
      if (vtk) return {"XX", "XY", "XZ", "YX", "YY", "YZ", "ZX", "ZY", "ZZ"};
      return {"xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};
    default:
      return {};
  }
}

std::string ascii_unit(const std::string& unit) {
  if (unit.empty()) return "1";
  std::string out;
  for (std::size_t k = 0; k < unit.size();) {
    auto starts = [&](const char* s) {
      return unit.compare(k, std::char_traits<char>::length(s), s) == 0;
    };
    if (starts("Å")) {
      out += "A", k += std::char_traits<char>::length("Å");
    } else if (starts("³")) {
      out += "^3", k += std::char_traits<char>::length("³");
    } else if (starts("²")) {
      out += "^2", k += std::char_traits<char>::length("²");
    } else {
      out += unit[k++];
    }
  }
  return out;
}

}  // namespace mdsph::io
