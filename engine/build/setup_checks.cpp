#include "engine/build/setup_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "engine/core/errors.hpp"

namespace mdsph {

namespace {

std::string text(const Vec3& x) {
  std::ostringstream os;
  os << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return os.str();
}

std::string box_text(const Box& b) {
  std::ostringstream os;
  os << "the box " << text(b.lo) << " to " << text(b.hi) << " Å, periodic "
     << (b.periodic[0] ? "x" : "") << (b.periodic[1] ? "y" : "") << (b.periodic[2] ? "z" : "")
     << (b.periodic[0] || b.periodic[1] || b.periodic[2] ? "" : "along no axis");
  return os.str();
}

bool outside_periodic(const Box& b, const Vec3& x) {
  for (int a = 0; a < 3; ++a)
    if (b.periodic[a] && (x[a] < b.lo[a] || x[a] >= b.hi[a])) return true;
  return false;
}

}  // namespace

void check_particle_cap(const Scene& scene, double added, const std::string& what) {
  const double total = double(scene.particles.size()) + added;
  if (total <= kMaxParticles) return;
  std::ostringstream os;
  os << what << " adds " << added << " particles";
  if (scene.particles.size() > 0)
    os << " to the " << scene.particles.size() << " already built (" << total << " in all)";
  os << ", more than the limit of " << kMaxParticles << " particles of a scene";
  throw ConfigError(os.str());
}

void check_initial_positions(const Scene& scene, const ParticleOrigin& origin) {
  const auto& ps = scene.particles;
  const Box& b = scene.box;
  const Vec3 L = b.length();
  auto from = [&](std::int64_t id) {
    const std::string s = origin ? origin(id) : std::string();
    return s.empty() ? std::string() : ", created by " + s;
  };
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3& x = ps.x()[i];
    if (!x.allFinite())
      throw ConfigError("particle id " + std::to_string(ps.id()[i]) +
                        " has a non-finite position " + text(x) + from(ps.id()[i]));
    for (int a = 0; a < 3; ++a)
      if (!b.periodic[a] && !(x[a] >= b.lo[a] && x[a] <= b.hi[a])) {
        std::ostringstream os;
        os << "particle id " << ps.id()[i] << " at " << text(x) << " Å is outside " << box_text(b)
           << ": along " << kAxis[a] << ", which is not periodic, it must lie in [" << b.lo[a]
           << ", " << b.hi[a] << "] Å" << from(ps.id()[i])
           << "; enlarge the box or move the particles";
        throw ConfigError(os.str());
      }
  }

  // Atoms on top of each other after wrapping: a cell grid of about one atom per cell, cells at
  // least kMinAtomSeparation wide, so a close pair is in the same or adjacent cells.
  // Only pairs with an atom that wrapping moves: atoms that coincide inside the box are left to
  // LJForce, which stops the run with the pair's ids (exit status 3).
  std::vector<std::size_t> md;
  bool any_outside = false;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind()[i] == static_cast<int>(Kind::MD)) {
      md.push_back(i);
      any_outside = any_outside || outside_periodic(b, ps.x()[i]);
    }
  const std::size_t n = md.size();
  if (n < 2 || !any_outside) return;
  const double side = std::max(kMinAtomSeparation, std::cbrt(b.volume() / double(n)));
  std::array<long, 3> nc{};
  Vec3 cs;
  for (int a = 0; a < 3; ++a) {
    nc[a] = std::max(1L, long(std::floor(L[a] / side)));
    cs[a] = L[a] / double(nc[a]);
  }
  std::vector<Vec3> w(n);
  std::vector<long> cell(n);
  const std::size_t cells = std::size_t(nc[0] * nc[1] * nc[2]);
  std::vector<long> head(cells, -1), next(n, -1);
  auto coord = [&](const Vec3& x, int a) {
    return std::clamp(long(std::floor((x[a] - b.lo[a]) / cs[a])), 0L, nc[a] - 1);
  };
  for (std::size_t k = 0; k < n; ++k) {
    w[k] = b.wrap(ps.x()[md[k]]);
    cell[k] = (coord(w[k], 0) * nc[1] + coord(w[k], 1)) * nc[2] + coord(w[k], 2);
    next[k] = head[std::size_t(cell[k])];
    head[std::size_t(cell[k])] = long(k);
  }
  const double min2 = kMinAtomSeparation * kMinAtomSeparation;
  std::vector<long> around;
  for (std::size_t k = 0; k < n; ++k) {
    const long c[3] = {coord(w[k], 0), coord(w[k], 1), coord(w[k], 2)};
    around.clear();
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          long q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          bool ok = true;
          for (int a = 0; a < 3; ++a) {
            if (q[a] >= 0 && q[a] < nc[a]) continue;
            if (!b.periodic[a]) ok = false;
            q[a] = (q[a] + nc[a]) % nc[a];
          }
          if (ok) around.push_back((q[0] * nc[1] + q[1]) * nc[2] + q[2]);
        }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for (long q : around)
      for (long j = head[std::size_t(q)]; j >= 0; j = next[std::size_t(j)]) {
        if (std::size_t(j) <= k) continue;
        Vec3 d = w[std::size_t(j)] - w[k];
        for (int a = 0; a < 3; ++a)
          if (b.periodic[a]) d[a] -= L[a] * std::round(d[a] / L[a]);
        if (d.squaredNorm() >= min2) continue;
        const std::size_t i1 = md[k], i2 = md[std::size_t(j)];
        if (!outside_periodic(b, ps.x()[i1]) && !outside_periodic(b, ps.x()[i2])) continue;
        const std::int64_t id1 = ps.id()[i1], id2 = ps.id()[i2];
        std::ostringstream os;
        os << "atoms id " << id1 << " at " << text(ps.x()[i1]) << " Å and id " << id2 << " at "
           << text(ps.x()[i2]) << " Å are " << d.norm() << " Å apart";
        const bool w2 = outside_periodic(b, ps.x()[i2]);
        os << " once wrapped into " << box_text(b) << " (less than " << kMinAtomSeparation
           << " Å: the LJ forces would blow up at once); id " << (w2 ? id2 : id1)
           << " lies outside the periodic box and its image falls on the other";
        os << from(id1);
        if (from(id2) != from(id1)) os << "; id " << id2 << from(id2).substr(1);
        os << "; remove the overlap (box size, lattice cells, origin)";
        throw ConfigError(os.str());
      }
  }
}

}  // namespace mdsph
