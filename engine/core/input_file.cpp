#include "engine/core/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "engine/core/errors.hpp"

namespace mdsph {

std::string input_file_kind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "missing";
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a file";
}

void require_regular_file(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    throw ConfigError("cannot open " + what + " '" + path + "': " +
                      (e == ENOENT ? std::string("no such file") : std::string(std::strerror(e))));
  }
  const std::string kind = input_file_kind(path);
  if (!kind.empty())
    throw ConfigError(what + " '" + path + "' is " + kind +
                      ": regular files only (give the path of a file)");
}

}  // namespace mdsph
