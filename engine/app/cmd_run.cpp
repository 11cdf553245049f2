// `mdsph run SCENE.lua`: the simulation itself, with a progress line and the timing summary.
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <system_error>

#include <omp.h>
#include <unistd.h>

#include "engine/app/commands.hpp"
#include "engine/app/progress.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/pipeline.hpp"

namespace mdsph {

int run_command(const SceneArgs& args, std::ostream& out, std::ostream& err) {
  LoadedScene loaded = load_scene(args);
  Scene& scene = *loaded.scene;
  Pipeline pipeline(std::move(loaded.engines));
  const std::filesystem::path& out_dir = args.out_dir;

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec)
    throw ConfigError("cannot create output folder " + out_dir.string() + ": " + ec.message());
  scene.output_dir = out_dir;
  pipeline.setup(scene);
  err << "mdsph: " << args.scene_path << ": " << scene.particles.size() << " particles, "
      << loaded.steps << " steps of " << scene.dt << " ps, " << omp_get_max_threads()
      << " threads (" << (args.threads > 0 ? "--threads" : "default: all cores")
      << ", OMP_WAIT_POLICY "
      << (std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "unset")
      << "), output in " << out_dir.string() << "\n";
  Progress progress(err, &err == &std::cerr && isatty(STDERR_FILENO));
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  scene.last_step = scene.step + loaded.steps;
  pipeline.initialize(scene);
  const auto t1 = clock::now();
  progress.start(scene.step);
  pipeline.run(scene, loaded.steps, [&](const Scene& s) { progress(s); });
  const auto t2 = clock::now();
  const double setup = std::chrono::duration<double>(t1 - t0).count();
  const double loop = std::chrono::duration<double>(t2 - t1).count();
  pipeline.print_timing(out);
  const double atom_steps = double(loaded.steps) * double(scene.particles.size());
  out << "loop time " << std::fixed << std::setprecision(3) << loop << " s, "
      << std::setprecision(1) << (atom_steps > 0 ? loop * 1e9 / atom_steps : 0.0)
      << " ns per particle-step (steps 1.." << loaded.steps
      << "; setup and step 0: " << std::setprecision(3) << setup << " s), "
      << scene.neighbors.builds() << " neighbour-list builds\n";
  if (scene.neighbors.cutoff > 0)
    out << "neighbours per particle within the cutoff " << std::setprecision(3)
        << scene.neighbors.cutoff << " Å: " << std::setprecision(1)
        << scene.neighbors.mean_neighbors(scene.particles.x(), scene.neighbors.cutoff) << "\n";
  out.unsetf(std::ios::floatfield);
  return kExitOk;
}

}  // namespace mdsph
