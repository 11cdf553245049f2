// run_cli: the command line parsed, the command picked (engine/app/commands.hpp), and the one
// place where a thrown error becomes a message and an exit status.
#include "engine/app/cli.hpp"

#include <iostream>
#include <new>

#include <boost/program_options.hpp>

#include "engine/app/build_info.hpp"
#include "engine/app/commands.hpp"
#include "engine/app/scene_options.hpp"
#include "engine/core/errors.hpp"

namespace po = boost::program_options;

namespace mdsph {

const char* const kUsage =
    "usage: mdsph run SCENE.lua [--out DIR] [--steps N] [--set NAME=VALUE]... [--threads N]\n"
    "                 [--checkpoint-every N] [--restart CHECKPOINT] [--overwrite]\n"
    "                 [--lua-path DIR]... [--trust-scene]\n"
    "       mdsph plan SCENE.lua [--set NAME=VALUE]... [--lua-path DIR]... [--trust-scene]\n"
    "       mdsph batch SCENE.lua --table FILE [--jobs N] [--out DIR] [--collect COL,...]\n"
    "                 [--set NAME=VALUE]... [--steps N] [--threads N] [--overwrite]\n"
    "                 [--lua-path DIR]... [--trust-scene]\n"
    "       mdsph calibrate HISTORY.csv [--mode uniaxial_strain|uniaxial_stress]\n"
    "                 [--hardening swift|ludwik|linear] [--convention paper|consistent]\n"
    "                 [--max-strain X] [--material FILE.lua]\n"
    "       mdsph scenes | engines [--markdown] | --help | --version\n";

ExitReport describe_failure(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const ConfigError& c) {
    return {kExitBadInput, c.message()};
  } catch (const NumericalError& n) {
    return {kExitNumerical, std::string("numerical failure: ") + n.what()};
  } catch (const IOError& i) {
    return {kExitIO, std::string("I/O error: ") + i.what()};
  } catch (const std::bad_alloc&) {
    return {kExitOutOfMemory,
            "out of memory: an allocation failed (std::bad_alloc); the scene needs more memory "
            "than this machine could give (fewer particles, a smaller cutoff, box or output "
            "fields; `mdsph plan SCENE` shows the neighbour list and the allocated fields)"};
  } catch (const std::exception& x) {
    return {kExitBadInput, std::string("error: ") + x.what()};
  } catch (...) {
    return {kExitBadInput, "error: unknown exception"};
  }
}

namespace {

// Runs a command; a thrown error becomes its message on `err` and its exit status
// (describe_failure).
template <class Command>
int guarded(std::ostream& err, Command&& command) {
  try {
    return command();
  } catch (...) {
    const ExitReport r = describe_failure(std::current_exception());
    err << "mdsph: " << r.message << "\n";
    return r.status;
  }
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  // calibrate has options of its own.
  if (!args.empty() && args[0] == "calibrate")
    return guarded(err, [&] { return calibrate_command(args, out, err); });
  if (!args.empty() && args[0] == "batch")
    return guarded(err, [&] { return batch_command(args, out, err); });

  // The options of run, plan and engines (one list: --help shows them together).
  po::options_description opts("options");
  opts.add_options()("help,h", "show this help")("version", "show the version");
  add_scene_options(opts);
  add_run_options(opts);
  opts.add_options()("markdown",
                     "with `engines`: print the engine reference as Markdown (docs/engines.md)");
  po::options_description hidden;
  hidden.add_options()("command", po::value<std::string>())("scene", po::value<std::string>());
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("command", 1).add("scene", 1);

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    err << "mdsph: " << e.what() << "\n" << kUsage;
    return kExitBadInput;
  }
  if (vm.count("help")) {
    out << kUsage << "\n"
        << opts
        << "\nExit status: 0 ok, 1 a batch row failed, 2 bad input, 3 numerical failure, 4 I/O "
           "error, 5 out of memory, 130 SIGINT, 143 SIGTERM.\n";
    return kExitOk;
  }
  if (vm.count("version")) {
    out << mdsph_version_line() << "\n";
    return kExitOk;
  }
  const std::string command = vm.count("command") ? vm["command"].as<std::string>() : "";
  if (command == "scenes") return guarded(err, [&] { return scenes_command(out); });
  if (command == "engines")
    return guarded(err, [&] { return engines_command(vm.count("markdown") > 0, out); });
  if (command != "run" && command != "plan") {
    err << "mdsph: " << (command.empty() ? "missing command" : "unknown command '" + command + "'")
        << "\n"
        << kUsage;
    return kExitBadInput;
  }
  if (!vm.count("scene")) {
    err << "mdsph: missing scene file\n" << kUsage;
    return kExitBadInput;
  }
  const std::string scene_path = vm["scene"].as<std::string>();
  return guarded(err, [&] {
    SceneArgs a = scene_args(scene_path, vm);
    a.command_line.push_back("mdsph");
    a.command_line.insert(a.command_line.end(), args.begin(), args.end());
    return command == "plan" ? plan_command(a, out) : run_command(a, out, err);
  });
}

}  // namespace mdsph
