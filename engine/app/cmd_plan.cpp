// `mdsph plan SCENE.lua`: what a run of the scene would do, checked but not run.
#include <cstddef>
#include <ostream>

#include "engine/app/commands.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/pipeline.hpp"
#include "engine/io/output_folder.hpp"

namespace mdsph {

int plan_command(const SceneArgs& args, std::ostream& out) {
  LoadedScene loaded = load_scene(args);
  Scene& scene = *loaded.scene;
  Pipeline pipeline(std::move(loaded.engines));
  pipeline.reserve_files(reserved_output_names());

  out << "scene " << args.scene_path << "\n";
  for (const auto& w : loaded.warnings) out << "warning: " << w << "\n";
  out << "parameters (--set NAME=VALUE):\n";
  // The values the run uses, and where each came from (default, --set, a preset, the scene).
  for (const auto& p : loaded.params) {
    out << "  " << p.name << " = " << (p.has_value ? to_string(p.value) : "unset");
    if (!p.unit.empty() && p.has_value) out << " " << p.unit;
    out << "   [" << p.source;
    if (p.source != "default" && p.has_fallback) out << "; default " << to_string(p.fallback);
    out << "]";
    if (!p.choices.empty()) {
      out << "   one of";
      for (const auto& c : p.choices) out << " " << c;
    }
    if (!p.doc.empty()) out << "   " << p.doc;
    out << "\n";
  }

  if (!loaded.notes.empty()) out << "the scene derived:\n";
  for (const auto& n : loaded.notes) out << "  " << n << "\n";
  const Box& b = scene.box;
  out << "box: lo (" << b.lo.transpose() << ") hi (" << b.hi.transpose() << ") Å, periodic "
      << b.periodic[0] << b.periodic[1] << b.periodic[2] << "\n";
  std::size_t md = 0;
  for (int k : scene.particles.kind()) md += k == 0;
  out << "particles: " << scene.particles.size() << " (" << md << " MD atoms, "
      << scene.particles.size() - md << " SPH particles)\n";
  out << "dt = " << scene.dt << " ps, steps = " << loaded.steps << " ("
      << scene.dt * double(loaded.steps) << " ps)\n";
  // Check order and allocation exactly as a run would, without opening any output file.
  scene.dry_run = true;
  pipeline.setup(scene);
  pipeline.print_plan(out, scene);
  out << "output folder (for run): " << args.out_dir.string() << "\n";
  return kExitOk;
}

}  // namespace mdsph
