#include "engine/core/particle_store.hpp"

#include <stdexcept>

namespace mdsph {

const std::vector<FieldInfo>& field_catalogue() {
  // name, type, unit, doc, core, initial
  static const std::vector<FieldInfo> kFields = {
      {"id", FieldType::Int, "", "particle id, unique, 0-based in creation order", true, true},
      {"kind", FieldType::Int, "", "0 MD atom, 1 SPH particle", true, true},
      {"group", FieldType::Int, "", "group bits (bit k = k-th group the scene defined)", true,
       true},
      {"position", FieldType::Vec3, "Å", "position", true, true},
      {"velocity", FieldType::Vec3, "Å/ps", "velocity", true, true},
      {"force", FieldType::Vec3, "eV/Å", "total force", true, false},
      {"mass", FieldType::Real, "amu", "mass", true, true},
      {"potential_energy", FieldType::Real, "eV", "per-atom potential energy (half of each pair)",
       false, false},
      {"stress", FieldType::Sym6, "eV/Å³",
       "per-particle Cauchy stress xx yy zz xy yz xz, tension positive (MD: virial / atomic "
       "volume)",
       false, false},
      {"density", FieldType::Real, "amu/Å³", "SPH density (continuity or summation)", false, false},
      {"pressure", FieldType::Real, "eV/Å³",
       "SPH pressure from the equation of state, compression positive", false, false},
      {"deviatoric_stress", FieldType::Sym6, "eV/Å³", "SPH deviatoric stress S (xx yy zz xy yz xz)",
       false, false},
      {"kernel_correction", FieldType::Sym6, "",
       "SPH first-order kernel correction B = [sum V (x_j - x_i) (x) grad W]^-1 (symmetric)", false,
       false},
      {"plastic_strain", FieldType::Real, "", "SPH equivalent plastic strain", false, false},
      {"strain_rate", FieldType::Sym6, "1/ps",
       "SPH strain rate D = sym(L) of the velocity gradient (xx yy zz xy yz xz)", false, false},
      {"spin", FieldType::Vec3, "rad/ps",
       "SPH spin: the axial vector w of W = skew(L), W x = w x x (half the vorticity)", false,
       false},
      {"yielded", FieldType::Int, "", "1 if the SPH particle yielded in the last step", false,
       false},
      {"neighbors", FieldType::Resource, "", "half Verlet neighbour list (not a particle array)",
       false, false},
  };
  return kFields;
}

const FieldInfo* find_field(std::string_view name) {
  for (const auto& f : field_catalogue())
    if (f.name == name) return &f;
  return nullptr;
}

std::string_view type_name(FieldType t) {
  switch (t) {
    case FieldType::Int:
      return "int";
    case FieldType::Real:
      return "real";
    case FieldType::Vec3:
      return "vector(3)";
    case FieldType::Sym6:
      return "symmetric tensor(6)";
    case FieldType::Resource:
      return "resource";
  }
  return "?";
}

ParticleStore::ParticleStore() {
  id_ = &std::get<std::vector<std::int64_t>>(columns_["id"] = std::vector<std::int64_t>{});
  kind_ = &std::get<std::vector<int>>(columns_["kind"] = std::vector<int>{});
  group_ = &std::get<std::vector<std::uint32_t>>(columns_["group"] = std::vector<std::uint32_t>{});
  x_ = &std::get<std::vector<Vec3>>(columns_["position"] = std::vector<Vec3>{});
  v_ = &std::get<std::vector<Vec3>>(columns_["velocity"] = std::vector<Vec3>{});
  f_ = &std::get<std::vector<Vec3>>(columns_["force"] = std::vector<Vec3>{});
  m_ = &std::get<std::vector<double>>(columns_["mass"] = std::vector<double>{});
}

std::size_t ParticleStore::add(Kind kind, const Vec3& x, double mass, std::uint32_t groups) {
  const std::size_t i = size();
  for (auto& [name, data] : columns_) std::visit([](auto& vec) { vec.emplace_back(); }, data);
  for (auto& [name, data] : columns_)
    std::visit(
        [i](auto& vec) {
          using T = typename std::decay_t<decltype(vec)>::value_type;
          if constexpr (std::is_arithmetic_v<T>)
            vec[i] = T(0);
          else
            vec[i].setZero();
        },
        data);
  (*id_)[i] = next_id_++;
  (*kind_)[i] = static_cast<int>(kind);
  (*group_)[i] = groups;
  (*x_)[i] = x;
  (*m_)[i] = mass;
  return i;
}

void ParticleStore::clear() {
  for (auto& [name, data] : columns_) std::visit([](auto& vec) { vec.clear(); }, data);
  next_id_ = 0;
}

void ParticleStore::allocate(std::string_view name) {
  if (has(name)) return;
  const FieldInfo* info = find_field(name);
  if (!info) throw std::logic_error("unknown particle field '" + std::string(name) + "'");
  const std::size_t n = size();
  Data data;
  switch (info->type) {
    case FieldType::Int:
      data = std::vector<int>(n, 0);
      break;
    case FieldType::Real:
      data = std::vector<double>(n, 0.0);
      break;
    case FieldType::Vec3:
      data = std::vector<Vec3>(n, Vec3::Zero());
      break;
    case FieldType::Sym6:
      data = std::vector<Sym6>(n, Sym6::Zero());
      break;
    case FieldType::Resource:
      return;  // not a particle array
  }
  columns_.emplace(std::string(name), std::move(data));
}

std::vector<std::string> ParticleStore::allocated() const {
  std::vector<std::string> names;
  for (const auto& [name, data] : columns_) names.push_back(name);
  return names;
}

FieldType ParticleStore::type_of(std::string_view name) const {
  const FieldInfo* info = find_field(name);
  if (!info) throw std::logic_error("unknown particle field '" + std::string(name) + "'");
  return info->type;
}

}  // namespace mdsph
