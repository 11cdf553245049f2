#include "engine/cli.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <omp.h>
#include <unistd.h>
#include <boost/program_options.hpp>

#include "engine/errors.hpp"
#include "engine/pipeline.hpp"
#include "engine/registry.hpp"
#include "lua/scene_script.hpp"

namespace po = boost::program_options;

namespace mdsph {

namespace {

const char* kUsage =
    "usage: mdsph run SCENE.lua [--out DIR] [--steps N] [--set NAME=VALUE]... [--threads N]\n"
    "       mdsph plan SCENE.lua [--set NAME=VALUE]...\n"
    "       mdsph engines | --help | --version\n";

// Progress on stderr: redrawn in place on a terminal, one line every few seconds otherwise.
class Progress {
 public:
  explicit Progress(std::ostream& err, bool tty) : err_(err), tty_(tty) {}
  void operator()(const Scene& s) {
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (s.step != s.last_step && since < (tty_ ? 0.25 : 5.0)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const long done = s.step - first_;
    const double rate = elapsed > 0 ? done / elapsed : 0;
    const double eta = rate > 0 ? (s.last_step - s.step) / rate : 0;
    char line[160];
    std::snprintf(line, sizeof line, "step %ld/%ld  t = %.4f ps  %.1f steps/s  ETA %.0f s",
                  s.step, s.last_step, s.time, rate, eta);
    if (tty_) err_ << "\r" << line << "\033[K" << (s.step == s.last_step ? "\n" : "") << std::flush;
    else err_ << line << "\n" << std::flush;
  }
  void start(long step) { first_ = step; }

 private:
  using clock = std::chrono::steady_clock;
  std::ostream& err_;
  bool tty_;
  clock::time_point start_ = clock::now(), last_ = clock::now();
  long first_ = 0;
};

void print_engines(std::ostream& out) {
  for (const auto& e : Registry::instance().engines()) {
    out << e.name << "\n  " << e.doc << "\n";
    for (const auto& p : e.schema) {
      out << "  " << p.name << " (" << type_name(p.type);
      if (!p.unit.empty()) out << ", " << p.unit;
      out << ") default " << (p.fallback ? to_string(*p.fallback) : std::string("required"));
      if (p.min || p.max)
        out << ", range [" << (p.min ? std::to_string(*p.min) : "") << ", "
            << (p.max ? std::to_string(*p.max) : "") << "]";
      if (!p.choices.empty()) {
        out << ", one of";
        for (const auto& c : p.choices) out << " " << c;
      }
      out << ": " << p.doc << "\n";
    }
  }
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  po::options_description opts("options");
  opts.add_options()("help,h", "show this help")("version", "show the version")(
      "out,o", po::value<std::string>(), "output folder (default out/<scene name>)")(
      "steps,n", po::value<long>(), "number of steps (overrides the scene)")(
      "set,s", po::value<std::vector<std::string>>()->composing(),
      "override a scene parameter: --set name=value (repeatable)")(
      "threads,t", po::value<int>(), "OpenMP threads (default: all cores)");
  po::options_description hidden;
  hidden.add_options()("command", po::value<std::string>())("scene", po::value<std::string>());
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("command", 1).add("scene", 1);

  po::variables_map vm;
  try {
    std::vector<std::string> a(args.begin(), args.end());
    po::store(po::command_line_parser(a).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    err << "mdsph: " << e.what() << "\n" << kUsage;
    return kExitBadInput;
  }
  if (vm.count("help")) {
    out << kUsage << "\n" << opts << "\nExit status: 0 ok, 2 bad input, 3 numerical failure.\n";
    return kExitOk;
  }
  if (vm.count("version")) {
    out << "mdsph " << MDSPH_VERSION << "\n";
    return kExitOk;
  }
  const std::string command = vm.count("command") ? vm["command"].as<std::string>() : "";
  if (command == "engines") {
    print_engines(out);
    return kExitOk;
  }
  if (command != "run" && command != "plan") {
    err << "mdsph: " << (command.empty() ? "missing command" : "unknown command '" + command + "'")
        << "\n" << kUsage;
    return kExitBadInput;
  }
  if (!vm.count("scene")) {
    err << "mdsph: missing scene file\n" << kUsage;
    return kExitBadInput;
  }
  const std::string scene_path = vm["scene"].as<std::string>();

  try {
    SceneOptions options;
    if (vm.count("set"))
      for (const auto& kv : vm["set"].as<std::vector<std::string>>()) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
          throw ConfigError("--set expects NAME=VALUE, got '" + kv + "'");
        options.sets[kv.substr(0, eq)] = kv.substr(eq + 1);
      }
    if (vm.count("steps")) options.steps = vm["steps"].as<long>();
    if (vm.count("threads")) {
      const int t = vm["threads"].as<int>();
      if (t < 1) throw ConfigError("--threads must be at least 1");
      omp_set_num_threads(t);
    }
    LoadedScene loaded = load_scene(scene_path, options);
    Scene& scene = *loaded.scene;
    const std::filesystem::path out_dir =
        vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>())
                        : std::filesystem::path("out") / std::filesystem::path(scene_path).stem();
    Pipeline pipeline(std::move(loaded.engines));

    if (command == "plan") {
      out << "scene " << scene_path << "\n";
      out << "parameters (--set NAME=VALUE):\n";
      for (const auto& p : loaded.params) {
        out << "  " << p.name << " = " << to_string(p.value);
        if (!p.unit.empty()) out << " " << p.unit;
        if (p.value != p.fallback) out << "   (default " << to_string(p.fallback) << ")";
        if (!p.doc.empty()) out << "   " << p.doc;
        out << "\n";
      }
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
      out << "output folder (for run): " << out_dir.string() << "\n";
      return kExitOk;
    }

    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw ConfigError("cannot create output folder " + out_dir.string() + ": " + ec.message());
    scene.output_dir = out_dir;
    pipeline.setup(scene);
    err << "mdsph: " << scene_path << ": " << scene.particles.size() << " particles, "
        << loaded.steps << " steps of " << scene.dt << " ps, " << omp_get_max_threads()
        << " threads, output in " << out_dir.string() << "\n";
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
        << " ns per particle-step (steps 1.." << loaded.steps << "; setup and step 0: "
        << std::setprecision(3) << setup << " s), " << scene.neighbors.builds()
        << " neighbour-list builds\n";
    out.unsetf(std::ios::floatfield);
    return kExitOk;
  } catch (const ConfigError& e) {
    err << "mdsph: " << e.message() << "\n";
    return kExitBadInput;
  } catch (const NumericalError& e) {
    err << "mdsph: numerical failure: " << e.what() << "\n";
    return kExitNumerical;
  } catch (const std::exception& e) {
    err << "mdsph: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace mdsph
