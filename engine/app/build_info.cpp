#include "engine/app/build_info.hpp"

#include <system_error>

#ifndef MDSPH_COMMIT
#define MDSPH_COMMIT "unknown"
#endif
#ifndef MDSPH_BUILD_TYPE
#define MDSPH_BUILD_TYPE "unknown"
#endif

namespace mdsph {

std::string mdsph_version() {
  return MDSPH_VERSION;
}

std::string mdsph_commit() {
  return MDSPH_COMMIT;
}

std::string mdsph_build_type() {
  return MDSPH_BUILD_TYPE;
}

std::string mdsph_version_line() {
  return "mdsph " + mdsph_version() + " (commit " + mdsph_commit() + ", " + mdsph_build_type() +
         ")";
}

std::vector<std::filesystem::path> scene_search_dirs() {
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.has_parent_path())
    dirs.push_back((exe.parent_path() / ".." / "share" / "mdsph" / "scenes").lexically_normal());
#ifdef MDSPH_SOURCE_DIR
  dirs.push_back(std::filesystem::path(MDSPH_SOURCE_DIR) / "scenes");
#endif
  return dirs;
}

std::vector<std::filesystem::path> shipped_scene_dirs() {
  std::vector<std::filesystem::path> found;
  for (const auto& d : scene_search_dirs()) {
    std::error_code ec;
    if (std::filesystem::is_directory(d, ec)) found.push_back(d);
  }
  return found;
}

}  // namespace mdsph
