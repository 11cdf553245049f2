// The mdsph command line: `mdsph run|plan SCENE.lua [options]`, `mdsph engines`,
// `mdsph calibrate`. Returns the exit status (0 ok, 2 bad input, 3 numerical failure); messages
// go to `out` and `err`. The commands themselves are in engine/app/commands.hpp.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace mdsph {

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace mdsph
