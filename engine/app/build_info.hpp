// What this binary is: version, the git commit it was configured from, its build type, and the
// folders where the shipped scenes are looked for. Only build_info.cpp carries the commit (a
// compile definition set when cmake configures), so a new commit recompiles that one file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mdsph {

std::string mdsph_version();     // "0.1.0"
std::string mdsph_commit();      // short hash, "-dirty" appended for local changes; "unknown"
std::string mdsph_build_type();  // CMAKE_BUILD_TYPE, e.g. "Release"
// "mdsph 0.1.0 (commit 7d194b5, Release)": what --version prints.
std::string mdsph_version_line();

// The folders that hold the shipped scenes, in the order they are searched: the installed one
// (the executable's folder/../share/mdsph/scenes) and the source tree's scenes/ of the build.
// Only folders that exist are listed.
std::vector<std::filesystem::path> shipped_scene_dirs();
// Every folder searched, existing or not (for the message of a scene that is not found).
std::vector<std::filesystem::path> scene_search_dirs();

}  // namespace mdsph
