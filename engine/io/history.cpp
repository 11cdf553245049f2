#include "engine/io/history.hpp"

#include <cstdio>
#include <cstring>
#include <string_view>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/units.hpp"
#include "engine/io/output_folder.hpp"

namespace mdsph {

GlobalSums global_sums(const Scene& scene, const std::vector<double>* pe) {
  const auto& ps = scene.particles;
  const std::size_t n = ps.size();
  GlobalSums g;
  double mass = 0, twice_ke = 0;
  Vec3 mx = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double m = ps.m()[i];
    const Vec3& v = ps.v()[i];
    mass += m;
    mx += m * ps.x()[i];
    g.momentum += m * v;
    twice_ke += m * v.squaredNorm();
    if (pe) g.potential += (*pe)[i];
  }
  g.kinetic = 0.5 * twice_ke * units::kMvv2e;
  if (n > 1) g.temperature = 2.0 * g.kinetic / ((3.0 * double(n) - 3.0) * units::kBoltzmann);
  if (mass > 0) {
    const Vec3 com = mx / mass;
    const Vec3 vcom = g.momentum / mass;
    for (std::size_t i = 0; i < n; ++i)
      g.angular_momentum += ps.m()[i] * (ps.x()[i] - com).cross(ps.v()[i] - vcom);
  }
  return g;
}

ParamSchema History::schema() {
  return {
      p_int("every", 10, 0, {}, "steps", "write a row every N steps (0 = never); step 0 included"),
      p_string("file", std::string("history.csv"), "file name inside the output folder"),
  };
}

History::History(const ParamTable& p) : Engine(p), file_(p.get_string("file")) {
  trigger_.every = p.get_int("every");
  if (file_.empty() || file_.find('/') != std::string::npos)
    throw ConfigError("History: file must be a non-empty file name without '/'");
}

const char* History::header() {
  return "step,time[ps],kinetic[eV],potential[eV],total[eV],temperature[K],px[amu*A/ps],"
         "py[amu*A/ps],pz[amu*A/ps],Lx[amu*A^2/ps],Ly[amu*A^2/ps],Lz[amu*A^2/ps]";
}

void History::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads_if_available("potential_energy");
  access.reads_if_available("observables");  // one column each; reporters must come first
  access.writes_file(file_);
}

void History::setup(Scene& scene) {
  has_pe_ = scene.particles.has("potential_energy");
  header_written_ = false;  // written at the first row: engines listed later add observables
}

void History::step(Scene& scene) {
  // Opened at the first row (setup writes nothing, so a scene refused at setup leaves the
  // output folder as it was); on restart persist() reopened it where the checkpoint left it.
  if (!out_.is_open()) out_.open(output_path(scene, file_));
  std::string row;
  if (!header_written_) {
    row = header();
    for (const auto& o : scene.observables) row += "," + o.name;
    row += "\n";
    header_written_ = true;
  }
  const GlobalSums g =
      global_sums(scene, has_pe_ ? &scene.particles.get<double>("potential_energy") : nullptr);
  char line[512];
  std::snprintf(line, sizeof line,
                "%ld,%.10g,%.15g,%.15g,%.15g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
                scene.step, scene.time, g.kinetic, g.potential, g.kinetic + g.potential,
                g.temperature, g.momentum[0], g.momentum[1], g.momentum[2], g.angular_momentum[0],
                g.angular_momentum[1], g.angular_momentum[2]);
  row.append(line, std::strlen(line) - 1);
  for (const auto& o : scene.observables) {
    std::snprintf(line, sizeof line, ",%.12g", o.value);
    row += line;
  }
  row += "\n";
  out_.write(row);
  out_.flush();
}

void History::finish(Scene&) {
  out_.close();
}

// The rows written so far are kept on restart; the ones a killed run wrote after the
// checkpoint are cut off, and the restarted run writes them again.
void History::persist(Scene& scene, StateIO& io) {
  io("header_written", header_written_);
  std::uint64_t bytes = out_.bytes(), hash = out_.hash();
  io("file_bytes", bytes);
  io("file_hash", hash);  // of those bytes: a file edited since the checkpoint is refused
  if (!io.loading() || scene.dry_run) return;
  if (bytes == 0)
    out_.open(output_path(scene, file_));  // nothing written yet: start it (again)
  else
    out_.open_truncated_to(output_path(scene, file_), bytes, hash);
}

}  // namespace mdsph
