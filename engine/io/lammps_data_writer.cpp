#include "engine/io/lammps_data_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "engine/build/lammps_data.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/io/output_files.hpp"
#include "engine/io/output_folder.hpp"

namespace mdsph {

ParamSchema LAMMPSDataWriter::schema() {
  return {
      p_int("every", 0, 0, {}, "steps",
            "write PREFIX_NNNNNN.data every N steps, step 0 included (0 = never)"),
      p_string("prefix", std::string("atoms"), "file name prefix inside the output folder"),
      p_bool("final", true, "write the state at the end of the run to PREFIX_final.data"),
      p_bool("sph", false,
             "also write the SPH particles (as atoms; they have no LAMMPS meaning, default: MD "
             "atoms only)"),
  };
}

LAMMPSDataWriter::LAMMPSDataWriter(const ParamTable& p)
    : Engine(p), prefix_(p.get_string("prefix")), final_(p.get_bool("final")) {
  trigger_.every = p.get_int("every");
  kinds_ = p.get_bool("sph") ? 3u : 1u;
  if (prefix_.empty() || prefix_.find('/') != std::string::npos)
    throw ConfigError("LAMMPSDataWriter: prefix must be a non-empty file name without '/'");
  if (trigger_.every == 0 && !final_)
    throw ConfigError("LAMMPSDataWriter: every = 0 and final = false write nothing");
}

void LAMMPSDataWriter::declare(FieldAccess& access) const {
  // lammps_id and atom_type are read when read_lammps_data{} made them (not declared: a scene
  // without them must not allocate them).
  for (const char* f : {"id", "kind", "position", "velocity", "mass"}) access.reads(f);
  if (trigger_.every > 0) access.writes_file(prefix_ + "_NNNNNN.data");
  if (final_) access.writes_file(prefix_ + "_final.data");
}

void LAMMPSDataWriter::setup(Scene& scene) {
  written_.clear();
  const auto& kind = scene.particles.kind();
  const bool any = std::any_of(kind.begin(), kind.end(),
                               [&](int k) { return (kinds_ & (1u << unsigned(k))) != 0; });
  if (!any)
    throw ConfigError(
        std::string("LAMMPSDataWriter: the scene has no ") +
            (kinds_ == 1 ? "MD atoms (SPH particles are written with sph = true)" : "particles") +
            " to write",
        origin());
  // Masses do not change during a run: a type with two masses is refused now, not at the end.
  check_lammps_types(scene, kinds_);
}

void LAMMPSDataWriter::write(const Scene& scene, const std::string& file) const {
  char title[200];
  std::snprintf(title, sizeof title,
                "LAMMPS data file written by mdsph LAMMPSDataWriter, step %ld, time %.17g ps "
                "(atom_style atomic, metal units)",
                scene.step, scene.time);
  write_file_atomically(output_path(scene, file), format_lammps_data(scene, kinds_, title));
}

void LAMMPSDataWriter::step(Scene& scene) {
  if (scene.dry_run || !trigger_.reports(scene.step)) return;
  char name[64];
  std::snprintf(name, sizeof name, "_%06ld.data", scene.step);
  const std::string file = prefix_ + name;
  write(scene, file);
  if (written_.empty() || written_.back() != file) written_.push_back(file);
}

void LAMMPSDataWriter::finish(Scene& scene) {
  if (final_ && !scene.dry_run) write(scene, prefix_ + "_final.data");
}

// On restart: the files listed at the checkpoint stay; those a killed run wrote after it (step
// files, and a final file) are removed: the restarted run writes them again.
void LAMMPSDataWriter::persist(Scene& scene, StateIO& io) {
  io("written", written_);
  if (!io.loading() || scene.dry_run) return;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(scene.output_dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool step_file = name.size() == prefix_.size() + 12 &&
                           name.rfind(prefix_ + "_", 0) == 0 &&
                           name.compare(name.size() - 5, 5, ".data") == 0 &&
                           std::all_of(name.begin() + long(prefix_.size()) + 1, name.end() - 5,
                                       [](char c) { return c >= '0' && c <= '9'; });
    const bool kept = std::find(written_.begin(), written_.end(), name) != written_.end();
    if (((step_file && !kept) || name == prefix_ + "_final.data") && is_own_output(scene, name))
      std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace mdsph
