// The commands of `mdsph`, one file each (cmd_<name>.cpp); run_cli (engine/app/cli.cpp) picks
// one. A command writes its results to `out` and its messages to `err` and returns the exit
// status; bad input and numerical failure are thrown (ConfigError, NumericalError) and run_cli
// turns them into the exit status and the message.
#pragma once

#include <exception>
#include <iosfwd>
#include <string>
#include <vector>

#include "engine/app/scene_options.hpp"

namespace mdsph {

// The usage lines of every command, printed with --help and after a command-line error.
extern const char* const kUsage;

// `mdsph run SCENE.lua`: set up, run the steps with a progress line on `err`, print the engines'
// timing table and the loop time.
int run_command(const SceneArgs& args, std::ostream& out, std::ostream& err);

// `mdsph scenes`: the shipped scenes (build_info.hpp: shipped_scene_dirs), each with the first
// line of its leading comment.
int scenes_command(std::ostream& out);

// The exit status and message (without the "mdsph: " prefix) of a run ended by the exception
// `e`: ConfigError 2, NumericalError 3, IOError 4, anything else 2. run_cli prints them so.
struct ExitReport {
  int status = 0;
  std::string message;
};
ExitReport describe_failure(const std::exception_ptr& e);

// `mdsph plan SCENE.lua`: the scene's parameters, box, particles and engine plan, checked as a
// run would check them, without running a step or opening an output file.
int plan_command(const SceneArgs& args, std::ostream& out);

// `mdsph engines [--markdown]`: the reference of every registered engine and its parameters;
// with markdown, the text of docs/engines.md.
int engines_command(bool markdown, std::ostream& out);

// `mdsph calibrate HISTORY.csv [options]`: fit the J2 material to a tension history
// (engine/app/calibration.hpp). Takes the whole command line; parses its own options.
int calibrate_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// `mdsph batch SCENE --table FILE [options]`: a parameter sweep, one run per table row in its
// own process and folder, a summary CSV, resume (engine/app/cmd_batch.cpp). Takes the whole
// command line; parses its own options.
int batch_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace mdsph
