#include "engine/io/output_files.hpp"
#include <cctype>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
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

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (const char c : bytes) {
    h ^= std::uint8_t(c);
    h *= 1099511628211ull;
  }
  return h;
}

namespace {

std::string kind_of(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

[[noreturn]] void refuse(const std::filesystem::path& path, mode_t mode) {
  throw ConfigError("output file " + path.string() + " is " + kind_of(mode) +
                    ": mdsph writes only regular files and never through a link; remove it, or "
                    "give the writer another name or the run another --out");
}

}  // namespace

void refuse_non_regular(const std::filesystem::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // nothing there (or unreachable: open says)
  if (!S_ISREG(st.st_mode)) refuse(path, st.st_mode);
}

int open_output_fd(const std::filesystem::path& path, int flags) {
  refuse_non_regular(path);
  const int fd = ::open(
      path.c_str(),
      ((flags & O_RDWR) ? 0 : O_WRONLY) | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK | flags,
      0644);
  if (fd < 0) {
    const int err = errno;
    struct stat st {};
    // ELOOP: a link appeared since the check; ENXIO: a FIFO without a reader.
    if ((err == ELOOP || err == ENXIO || err == EISDIR) && ::lstat(path.c_str(), &st) == 0 &&
        !S_ISREG(st.st_mode))
      refuse(path, st.st_mode);
    io_error("write", path, err);
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const mode_t mode = st.st_mode;
    ::close(fd);
    refuse(path, mode);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  std::error_code ec;
  struct stat st {};
  // rename() would replace a link by the file (not write through it), but a link or a folder
  // at the name is not the run's: refused like at every other output name.
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    std::filesystem::remove(tmp, ec);
    refuse(path, st.st_mode);
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw IOError("cannot rename " + tmp.string() + " to " + path.string() + ": " + why);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text, bool sync) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  refuse_non_regular(path);
  // The temporary file of a killed write (a regular file) is replaced; a link there is refused.
  const int fd = open_output_fd(tmp, O_TRUNC);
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

namespace {

std::FILE* stream_of(int fd, const char* mode, const std::filesystem::path& path) {
  std::FILE* f = ::fdopen(fd, mode);
  if (!f) {
    const int err = errno;
    ::close(fd);
    io_error("write", path, err);
  }
  return f;
}

}  // namespace

void AppendFile::open(const std::filesystem::path& path) {
  close();
  path_ = path;
  file_ = stream_of(open_output_fd(path, O_TRUNC), "wb", path);
  bytes_ = 0;
  hash_ = fnv1a64({});
}

void AppendFile::open_truncated_to(const std::filesystem::path& path, std::uint64_t keep_bytes,
                                   std::uint64_t expected_hash) {
  close();
  path_ = path;
  refuse_non_regular(path);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec)
    throw ConfigError("restart: " + path.string() + " is missing (" + ec.message() +
                      "): it must be the file of the run the checkpoint belongs to");
  if (size < keep_bytes)
    throw ConfigError("restart: " + path.string() + " has " + std::to_string(size) +
                      " bytes, fewer than the " + std::to_string(keep_bytes) +
                      " it had at the checkpoint: it is not the file of this run");
  const int fd = open_output_fd(path, O_RDWR);
  // The kept part must be what the run wrote: its hash at the checkpoint.
  std::uint64_t h = fnv1a64({});
  std::string buf(1 << 16, '\0');
  for (std::uint64_t done = 0; done < keep_bytes;) {
    const std::size_t want = std::size_t(std::min<std::uint64_t>(buf.size(), keep_bytes - done));
    const ssize_t r = ::pread(fd, buf.data(), want, off_t(done));
    if (r <= 0) {
      const int err = r < 0 ? errno : EIO;
      ::close(fd);
      io_error("read", path, err);
    }
    h = fnv1a64(std::string_view(buf.data(), std::size_t(r)), h);
    done += std::uint64_t(r);
  }
  if (h != expected_hash) {
    ::close(fd);
    throw ConfigError("restart: the first " + std::to_string(keep_bytes) + " bytes of " +
                      path.string() +
                      " are not the ones the run had written at the checkpoint (the file was "
                      "edited or replaced since): the continued file would mix rows of another "
                      "origin; restore the run's file, or start the run afresh with --overwrite");
  }
  errno = 0;
  if (::ftruncate(fd, off_t(keep_bytes)) != 0 || ::lseek(fd, 0, SEEK_END) < 0) {
    const int err = errno;
    ::close(fd);
    io_error("truncate", path, err);
  }
  file_ = stream_of(fd, "ab", path);
  bytes_ = keep_bytes;
  hash_ = h;
}

void AppendFile::write(std::string_view text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write");
  bytes_ += text.size();
  hash_ = fnv1a64(text, hash_);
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

}  // namespace mdsph
