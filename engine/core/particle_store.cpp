#include "engine/core/particle_store.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mdsph {

const std::vector<FieldInfo>& field_catalogue() {
  // name, type, unit, doc, flags. The order is the order of the arrays in VTU files.
  constexpr unsigned kCoreInit = kCore | kInitial | kDefaultOutput;
  static const std::vector<FieldInfo> kFields = {
      {"id", FieldType::Int, "", "particle id, unique, 0-based in creation order", kCoreInit},
      {"kind", FieldType::Int, "", "0 MD atom, 1 SPH particle", kCoreInit},
      {"group", FieldType::Int, "", "group bits (bit k = k-th group the scene defined)", kCoreInit},
      {"position", FieldType::Vec3, "Å", "position (the points of a VTU file)", kCore | kInitial},
      {"velocity", FieldType::Vec3, "Å/ps", "velocity", kCoreInit},
      {"force", FieldType::Vec3, "eV/Å", "total force", kCore | kDefaultOutput},
      {"mass", FieldType::Real, "amu", "mass", kCoreInit},
      {"potential_energy", FieldType::Real, "eV", "per-atom potential energy (half of each pair)",
       kDefaultOutput},
      {"stress", FieldType::Sym6, "eV/Å³",
       "per-particle Cauchy stress xx yy zz xy yz xz, tension positive (MD: virial / atomic "
       "volume)",
       kDefaultOutput},
      {"density", FieldType::Real, "amu/Å³", "SPH density (continuity or summation)",
       kDefaultOutput},
      {"pressure", FieldType::Real, "eV/Å³",
       "SPH pressure from the equation of state, compression positive", kDefaultOutput},
      {"deviatoric_stress", FieldType::Sym6, "eV/Å³",
       "SPH deviatoric stress S (xx yy zz xy yz xz)"},
      {"kernel_correction", FieldType::Sym6, "",
       "SPH first-order kernel correction B = [sum V (x_j - x_i) (x) grad W]^-1 (symmetric)"},
      {"plastic_strain", FieldType::Real, "", "SPH equivalent plastic strain", kDefaultOutput},
      {"strain_rate", FieldType::Sym6, "1/ps",
       "SPH strain rate D = sym(L) of the velocity gradient (xx yy zz xy yz xz)"},
      {"spin", FieldType::Vec3, "rad/ps",
       "SPH spin: the axial vector w of W = skew(L), W x = w x x (half the vorticity)"},
      {"crystal_orientation", FieldType::Mat3, "",
       "SPHStress with a cubic material: the crystal axes [100], [010], [001] of the particle in "
       "the box frame (rows), rotated with the spin W = skew(L) each step (docs/physics.md §5.7)"},
      {"yielded", FieldType::Int, "", "1 if the SPH particle yielded in the last step"},
      {"atom_norm", FieldType::Real, "",
       "SPHDensity: an atom's summation-density normalisation c_i = sum_j m_j W_ij / rho0 on its "
       "first step (so that rho_i = rho0 then); 1 for SPH particles, 0 until set"},
      {"smoothing_length", FieldType::Real, "Å",
       "SPH smoothing length h of the particle (graded resolution: set by fcc{h}, block{h} and "
       "sph_block{}; 0 where not given, which TLSPH replaces by the sph{} h at setup)",
       kInitial},
      {"lammps_id", FieldType::Int, "",
       "the atom's id in the LAMMPS data file it was read from (read_lammps_data{}; 0 for "
       "particles built otherwise); LAMMPSDataWriter writes it back",
       kInitial},
      {"atom_type", FieldType::Int, "",
       "the atom's type in the LAMMPS data file it was read from (read_lammps_data{}, 1..M; 0 "
       "for particles built otherwise); LAMMPSDataWriter writes it back",
       kInitial},
      {"time_level", FieldType::Int, "",
       "multiple time stepping (TLSPH mts): the stride a particle's own time-step limit allows "
       "now (a power of two; its element's time_stride is the smallest among it and its "
       "reference neighbours); re-chosen every max_stride steps from its speed"},
      {"time_stride", FieldType::Int, "",
       "TLSPH multiple time stepping: the particle's stress and its pair forces are evaluated "
       "every time_stride steps, as impulses of time_stride dt (1 without multiple time "
       "stepping)"},
      {"reference_position", FieldType::Vec3, "Å",
       "position X in the reference configuration (TLSPH: every particle's position at setup; the "
       "reference pairs are rebuilt from it)"},
      {"reference_volume", FieldType::Real, "Å³",
       "volume V0 = m / rho0 in the reference configuration (TLSPH; 0 for atoms)"},
      {"deformation_gradient", FieldType::Mat3, "",
       "deformation gradient F = dx/dX of the last step (TLSPH; identity for atoms)"},
      {"deformation_rate", FieldType::Mat3, "1/ps",
       "rate dF/dt of the deformation gradient (TLSPH; zero for atoms)"},
      {"velocity_gradient", FieldType::Mat3, "1/ps",
       "velocity gradient L = dv/dx = dF/dt F^-1, F at mid-step unless TLSPH{midpoint = false} "
       "(TLSPH; zero for atoms)"},
      {"reference_correction", FieldType::Mat3, "",
       "kernel gradient correction B = M^-1 of the reference configuration, M = sum_j V0_j "
       "(X_j - X_i) (x) grad_i W (TLSPH, full 3x3; identity for atoms)"},
      {"piola_stress_corrected", FieldType::Mat3, "eV/Å³",
       "A = P B^T: first Piola-Kirchhoff stress P times the transposed reference correction, so "
       "that a pair force is A grad W (TLSPH; zero for atoms)"},
      {"transition", FieldType::Int, "",
       "1 for an atom with an SPH particle within 2h at the last step (MD-SPH transition region, "
       "BridgeForce), else 0"},
      {"ghost_force", FieldType::Vec3, "eV/Å",
       "dead load of the ghost-force correction on a particle, recorded on the first step and "
       "subtracted at every step (BridgeForce ghost_correction = initial); zero where none"},
      {"neighbors", FieldType::Resource, "", "half Verlet neighbour list (Scene::neighbors)"},
      {"sph_wave_speed", FieldType::Resource, "",
       "SPH wave speeds c0 and cL (Scene::sph), set at setup from the material by SPHStress or "
       "TLSPH"},
      {"sph_pair_forces", FieldType::Resource, "",
       "SPH pair force of each listed pair (Scene::sph_pair_forces), provided by SPHForce"},
      {"lj_virial", FieldType::Resource, "",
       "each atom's LJ pair virial left in `stress` (Scene::lj_virial), provided by LJForce on "
       "the steps a reader (BridgeForce) runs"},
      {"observables", FieldType::Resource, "",
       "global quantities reported to history.csv (Scene::observables): Indenter, RigidDriver, "
       "BoxDeform, TorqueScaling and Probe write them, History reads them"},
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
    case FieldType::Mat3:
      return "tensor(3x3)";
    case FieldType::Resource:
      return "resource";
  }
  return "?";
}

int components(FieldType t) {
  switch (t) {
    case FieldType::Int:
    case FieldType::Real:
      return 1;
    case FieldType::Vec3:
      return 3;
    case FieldType::Sym6:
      return 6;
    case FieldType::Mat3:
      return 9;
    case FieldType::Resource:
      return 0;
  }
  return 0;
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

void ParticleStore::permute(const std::vector<std::size_t>& order) {
  const std::size_t n = size();
  if (order.size() != n)
    throw std::logic_error("ParticleStore::permute: the order has " + std::to_string(order.size()) +
                           " entries for " + std::to_string(n) + " particles");
  new_index_of_old_.assign(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (order[k] >= n || new_index_of_old_[order[k]] >= 0)
      throw std::logic_error("ParticleStore::permute: the order is not a permutation");
    new_index_of_old_[order[k]] = std::int32_t(k);
  }
  for (auto& [name, data] : columns_)
    std::visit(
        [&](auto& vec) {
          using T = typename std::decay_t<decltype(vec)>::value_type;
          std::vector<T> gathered(n);
          const T* src = vec.data();
          T* dst = gathered.data();
#pragma omp parallel for schedule(static)
          for (std::size_t k = 0; k < n; ++k) dst[k] = src[order[k]];
          std::copy(gathered.begin(), gathered.end(), vec.begin());  // the storage stays put
        },
        data);
  ++permutations_;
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
    case FieldType::Mat3:
      data = std::vector<Mat3>(n, Mat3::Zero());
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

void ParticleStore::persist(StateIO& io) {
  io.check("particles", std::uint64_t(size()), "the number of particles");
  io.check("fields", allocated(), "the set of allocated particle fields");
  io("next_id", next_id_);
  io("permutations", permutations_);
  io("new_index_of_old", new_index_of_old_);
  for (auto& [name, data] : columns_)
    std::visit([&, &name = name](auto& v) { io.bytes(name, v.data(), v.size() * sizeof(v[0])); },
               data);
}

}  // namespace mdsph
