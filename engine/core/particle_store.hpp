// ParticleStore: one contiguous array per named field (structure of arrays).
//
// Core fields (id, kind, group, position, velocity, force, mass) always exist. Every other field
// is optional: it is allocated only when an engine declares it (see pipeline.hpp), so a scene that
// does not use an effect pays no memory for it. Engines look fields up by name once, at setup, and
// keep the returned std::vector reference: a field's storage never moves once allocated (it may
// grow when particles are added, but engines only cache after the scene is built).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Dense>

#include "engine/core/state_io.hpp"

namespace mdsph {

using Vec3 = Eigen::Vector3d;
// Symmetric tensor, components xx yy zz xy yz xz.
using Sym6 = Eigen::Matrix<double, 6, 1>;
// Full 3x3 tensor (deformation gradient, velocity gradient); outputs list it row by row.
using Mat3 = Eigen::Matrix3d;

// Int fields are stored as int, except id (int64) and group (uint32).
enum class FieldType { Int, Real, Vec3, Sym6, Mat3, Resource };
enum class Kind : int { MD = 0, SPH = 1 };

// Flags of a catalogue entry.
enum FieldFlag : unsigned {
  kCore = 1u,           // always allocated
  kInitial = 2u,        // written by the scene when it builds particles
  kDefaultOutput = 4u,  // written by VTKWriter when no `fields` list is given (if allocated)
};

// A field known to mdsph: its name is also its VTU array name and Probe's field name.
struct FieldInfo {
  std::string name;
  FieldType type;
  std::string unit;  // unit inside the code (metal units); outputs convert eV/Å³ to GPa
  std::string doc;
  unsigned flags = 0;
  bool core() const { return flags & kCore; }
  bool initial() const { return flags & kInitial; }
  bool default_output() const { return flags & kDefaultOutput; }
  bool resource() const { return type == FieldType::Resource; }
};

// The catalogue of all particle fields and of the non-particle scene resources ("neighbors",
// "sph_wave_speed", "sph_pair_forces", "observables"). Adding a particle field is one entry here.
const std::vector<FieldInfo>& field_catalogue();
const FieldInfo* find_field(std::string_view name);  // nullptr when unknown
std::string_view type_name(FieldType t);
int components(FieldType t);  // 1, 3, 6 or 9 (0 for a resource)

class ParticleStore {
 public:
  ParticleStore();

  std::size_t size() const { return id_->size(); }

  // Append one particle; optional fields get zero. Returns its index.
  std::size_t add(Kind kind, const Vec3& x, double mass, std::uint32_t groups = 0);
  void clear();

  // Reorder the particles: afterwards particle k is the one that was at order[k], in every
  // allocated field (order must be a permutation of 0..size()-1). Each field is permuted in
  // place, so the vectors and their storage stay where they are (engines' cached references
  // stay valid). Counts the permutation and keeps its inverse for Engine::reordered.
  void permute(const std::vector<std::size_t>& order);
  // How many times permute() has run, and the inverse map of the last one:
  // new_index_of_old()[old] = new index of the particle that was at `old`.
  long permutations() const { return permutations_; }
  const std::vector<std::int32_t>& new_index_of_old() const { return new_index_of_old_; }

  bool has(std::string_view name) const {
    return columns_.find(std::string(name)) != columns_.end();
  }
  // Allocate an optional field (idempotent). Throws std::logic_error for unknown names.
  void allocate(std::string_view name);
  std::vector<std::string> allocated() const;

  template <class T>
  std::vector<T>& get(std::string_view name);
  template <class T>
  const std::vector<T>& get(std::string_view name) const {
    return const_cast<ParticleStore*>(this)->get<T>(name);
  }
  FieldType type_of(std::string_view name) const;

  // Every allocated field and the id counter, for checkpoints (state_io.hpp). On load the
  // particle count and the allocated fields must be those of the checkpoint; each field's
  // storage stays where it is.
  void persist(StateIO& io);

  // Call fn(const std::vector<T>&) with the allocated field `name`, whatever its element type T
  // (int, int64, uint32, double, Vec3, Sym6, Mat3). For outputs that take any field by name.
  template <class Fn>
  void visit(std::string_view name, Fn&& fn) const {
    auto it = columns_.find(name);
    if (it == columns_.end())
      throw std::logic_error("particle field '" + std::string(name) + "' is not allocated");
    std::visit(fn, it->second);
  }

  // Core fields.
  std::vector<std::int64_t>& id() { return *id_; }
  std::vector<int>& kind() { return *kind_; }
  std::vector<std::uint32_t>& group() { return *group_; }
  std::vector<Vec3>& x() { return *x_; }
  std::vector<Vec3>& v() { return *v_; }
  std::vector<Vec3>& f() { return *f_; }
  std::vector<double>& m() { return *m_; }
  const std::vector<std::int64_t>& id() const { return *id_; }
  const std::vector<int>& kind() const { return *kind_; }
  const std::vector<std::uint32_t>& group() const { return *group_; }
  const std::vector<Vec3>& x() const { return *x_; }
  const std::vector<Vec3>& v() const { return *v_; }
  const std::vector<Vec3>& f() const { return *f_; }
  const std::vector<double>& m() const { return *m_; }

 private:
  using Data =
      std::variant<std::vector<int>, std::vector<std::int64_t>, std::vector<std::uint32_t>,
                   std::vector<double>, std::vector<Vec3>, std::vector<Sym6>, std::vector<Mat3>>;
  std::map<std::string, Data, std::less<>> columns_;  // map nodes never move
  std::vector<std::int64_t>* id_;
  std::vector<int>* kind_;
  std::vector<std::uint32_t>* group_;
  std::vector<Vec3>* x_;
  std::vector<Vec3>* v_;
  std::vector<Vec3>* f_;
  std::vector<double>* m_;
  std::int64_t next_id_ = 0;
  long permutations_ = 0;
  std::vector<std::int32_t> new_index_of_old_;
};

template <class T>
std::vector<T>& ParticleStore::get(std::string_view name) {
  auto it = columns_.find(name);
  if (it == columns_.end())
    throw std::logic_error("particle field '" + std::string(name) + "' is not allocated");
  auto* p = std::get_if<std::vector<T>>(&it->second);
  if (!p) throw std::logic_error("particle field '" + std::string(name) + "' has another type");
  return *p;
}

}  // namespace mdsph
