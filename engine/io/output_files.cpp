#include "engine/io/output_files.hpp"
#include <cctype>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "engine/core/errors.hpp"

namespace mdsph {

namespace {

[[noreturn]] void io_error(const std::string& what, const std::filesystem::path& path, int err) {
  throw IOError("cannot " + what + " " + path.string() + ": " + std::strerror(err));
}

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw IOError("cannot rename " + tmp.string() + " to " + path.string() + ": " + why);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text, bool sync) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) io_error("write", tmp, errno);
  auto fail = [&](const char* what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    io_error(what, tmp, err);
  };
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    done += std::size_t(w);
  }
  if (sync && ::fsync(fd) != 0) fail("sync");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    io_error("write", tmp, err);
  }
  commit_file(tmp, path);
}

AppendFile::~AppendFile() {
  if (file_) std::fclose(file_);
}

void AppendFile::fail(const char* what) const {
  throw IOError(std::string("cannot ") + what + " " + path_.string() + ": " +
                std::strerror(errno ? errno : EIO));
}

void AppendFile::open(const std::filesystem::path& path) {
  close();
  path_ = path;
  errno = 0;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) fail("write");
  bytes_ = 0;
}

void AppendFile::open_truncated_to(const std::filesystem::path& path, std::uint64_t keep_bytes) {
  close();
  path_ = path;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec)
    throw ConfigError("restart: " + path.string() + " is missing (" + ec.message() +
                      "): it must be the file of the run the checkpoint belongs to");
  if (size < keep_bytes)
    throw ConfigError("restart: " + path.string() + " has " + std::to_string(size) +
                      " bytes, fewer than the " + std::to_string(keep_bytes) +
                      " it had at the checkpoint: it is not the file of this run");
  errno = 0;
  if (::truncate(path.c_str(), off_t(keep_bytes)) != 0) fail("truncate");
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) fail("append to");
  bytes_ = keep_bytes;
}

void AppendFile::write(std::string_view text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write");
  bytes_ += text.size();
}

void AppendFile::flush() {
  if (!file_) return;
  errno = 0;
  if (std::fflush(file_) != 0) fail("write");
}

void AppendFile::close() {
  if (!file_) return;
  std::FILE* f = file_;
  file_ = nullptr;
  errno = 0;
  if (std::fclose(f) != 0) fail("write");
}

bool is_series_file(const std::string& name, const std::string& ext) {
  if (!ends_with(name, ext)) return false;
  const std::string stem = name.substr(0, name.size() - ext.size());
  if (ends_with(stem, "_final")) return stem.size() > 6;
  std::size_t digits = 0;
  while (digits < stem.size() &&
         std::isdigit(static_cast<unsigned char>(stem[stem.size() - 1 - digits])))
    ++digits;
  return digits >= 6 && digits + 1 < stem.size() && stem[stem.size() - 1 - digits] == '_';
}

namespace {

// PREFIX_NNNNNN.xyz (6 or more digits): an XYZWriter frame. XYZWriter writes no _final file.
bool numbered_xyz(const std::string& name) {
  return is_series_file(name, ".xyz") && !ends_with(name, "_final.xyz");
}

}  // namespace

std::vector<std::filesystem::path> earlier_outputs(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec) && !entry.is_symlink(ec)) continue;
    const std::string name = entry.path().filename().string();
    if (ends_with(name, ".vtu") || ends_with(name, ".pvd") || ends_with(name, ".csv") ||
        ends_with(name, ".tmp") || numbered_xyz(name) || name.rfind("checkpoint", 0) == 0 ||
        name.rfind("watchdog_", 0) == 0 || name == "run.json")
      found.push_back(entry.path());
    else if (is_series_file(name, ".data"))  // LAMMPSDataWriter
      found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::size_t remove_temporary_files(const std::filesystem::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& p : earlier_outputs(dir))
    if (ends_with(p.filename().string(), ".tmp") && std::filesystem::remove(p, ec)) ++removed;
  return removed;
}

}  // namespace mdsph
