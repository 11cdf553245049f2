// `mdsph scenes`: the shipped scenes, found where `mdsph run NAME` looks for them.
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <system_error>

#include "engine/app/build_info.hpp"
#include "engine/app/commands.hpp"
#include "engine/core/errors.hpp"

namespace mdsph {

namespace {

// The first line of the file's leading "--" comment, without the dashes; "" when it has none.
std::string first_comment_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line) || line.rfind("--", 0) != 0) return "";
  const auto text = line.find_first_not_of("- ");
  return text == std::string::npos ? "" : line.substr(text);
}

}  // namespace

int scenes_command(std::ostream& out) {
  const auto dirs = shipped_scene_dirs();
  if (dirs.empty()) {
    std::string where;
    for (const auto& d : scene_search_dirs()) where += (where.empty() ? "" : ", ") + d.string();
    throw ConfigError("no scenes folder found (looked for " + where + ")");
  }
  // The first folder that has a scene of a name wins, as in `mdsph run NAME`.
  std::map<std::string, std::filesystem::path> scenes;
  for (const auto& dir : dirs) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
      if (entry.path().extension() == ".lua")
        scenes.emplace(entry.path().stem().string(), entry.path());
  }
  std::size_t width = 0;
  for (const auto& [name, path] : scenes) width = std::max(width, name.size());
  out << "scenes (mdsph run NAME), from " << dirs.front().string();
  for (std::size_t k = 1; k < dirs.size(); ++k)
    out << (k == 1 ? " and " : ", ") << dirs[k].string();
  out << ":\n";
  for (const auto& [name, path] : scenes)
    out << "  " << std::left << std::setw(int(width)) << name << "  " << first_comment_line(path)
        << "\n";
  out << std::right;
  return kExitOk;
}

}  // namespace mdsph
