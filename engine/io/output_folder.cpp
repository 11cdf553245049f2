#include "engine/io/output_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "engine/core/errors.hpp"
#include "engine/core/scene.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/output_files.hpp"

namespace mdsph {

namespace {

constexpr const char* kManifestHeader =
    "# mdsph manifest 1: the files mdsph wrote in this folder, one name a line; --overwrite and "
    "--restart touch only these\n";

bool exists_no_follow(const std::filesystem::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0;
}

std::string read_fd(int fd) {
  std::string text;
  char buf[4096];
  for (off_t at = 0;;) {
    const ssize_t r = ::pread(fd, buf, sizeof buf, at);
    if (r <= 0) break;
    text.append(buf, std::size_t(r));
    at += r;
    if (text.size() > 65536) break;
  }
  return text;
}

// "pid 123, command ..., since ..." from a lock file's lines.
std::string holder_of(const std::string& text) {
  std::string pid, command, since;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    if (line.rfind("pid ", 0) == 0) pid = line.substr(4);
    if (line.rfind("command ", 0) == 0) command = line.substr(8);
    if (line.rfind("since ", 0) == 0) since = line.substr(6);
    at = end + 1;
  }
  if (pid.empty()) return "";
  return "PID " + pid + " (" + command + "), since " + since;
}

}  // namespace

OutputFolder::OutputFolder(std::filesystem::path dir, const std::string& command, std::string& note)
    : dir_(std::move(dir)) {
  note.clear();
  const std::filesystem::path lock = dir_ / kLockFile;
  lock_fd_ = open_output_fd(lock, O_RDWR);
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string who;
    // The holder writes its name just after taking the lock: wait a moment for it.
    for (int k = 0; k < 20 && who.empty(); ++k) {
      who = holder_of(read_fd(lock_fd_));
      if (who.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err != EWOULDBLOCK)
      throw IOError("cannot lock " + lock.string() + ": " + std::strerror(err));
    throw ConfigError("output folder " + dir_.string() + " is in use by another mdsph " +
                      (who.empty() ? std::string("process") : who) + " (it holds " + lock.string() +
                      "): wait for it to end, or give this one another --out");
  }
  const std::string old = holder_of(read_fd(lock_fd_));
  if (!old.empty())
    note = "took over the lock of " + dir_.string() + " left by " + old +
           ", which ended without releasing it";
  const std::string mine =
      "pid " + std::to_string(::getpid()) + "\ncommand " + command + "\nsince " + utc_now() + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 ||
      ::pwrite(lock_fd_, mine.data(), mine.size(), 0) != ssize_t(mine.size())) {
    const int err = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw IOError("cannot write " + lock.string() + ": " + std::strerror(err));
  }
  try {
    read_manifest();
  } catch (...) {
    [[maybe_unused]] const int r = ::ftruncate(lock_fd_, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (manifest_fd_ >= 0) ::close(manifest_fd_);
  if (lock_fd_ >= 0) {
    [[maybe_unused]] const int r = ::ftruncate(lock_fd_, 0);  // free: no holder to report
    ::close(lock_fd_);                                        // releases the flock
  }
}

void OutputFolder::read_manifest() {
  const std::filesystem::path path = dir_ / kManifestFile;
  if (!exists_no_follow(path)) return;
  refuse_non_regular(path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw IOError("cannot read " + path.string() + ": " + std::strerror(errno));
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      const int err = errno;
      ::close(fd);
      throw IOError("cannot read " + path.string() + ": " + std::strerror(err));
    }
    if (r == 0) break;
    text.append(buf, std::size_t(r));
  }
  ::close(fd);
  const std::string first = text.substr(0, text.find('\n'));
  if (first.rfind("# mdsph manifest 1", 0) != 0)
    throw ConfigError(path.string() +
                      " is not an mdsph manifest (its first line is not '# mdsph manifest 1 "
                      "...'): mdsph keeps the list of its files under that name; move the file "
                      "away or give another --out");
  has_manifest_ = true;
  std::size_t at = text.find('\n');
  int line_no = 1;
  // Only complete lines: a killed append leaves at most a partial last one, whose file was
  // never created.
  while (at != std::string::npos && at + 1 < text.size()) {
    const std::size_t end = text.find('\n', at + 1);
    if (end == std::string::npos) break;
    const std::string name = text.substr(at + 1, end - at - 1);
    ++line_no;
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
        name.find('\0') != std::string::npos)
      throw ConfigError(path.string() + ":" + std::to_string(line_no) + ": '" + name +
                        "' is not a file name of this folder (a manifest lists names without "
                        "'/'): the manifest was edited; remove it or give another --out");
    if (names_.insert(name).second) order_.push_back(name);
    at = end;
  }
}

std::vector<std::string> OutputFolder::present() const {
  std::vector<std::string> here;
  for (const auto& n : order_)
    if (exists_no_follow(dir_ / n)) here.push_back(n);
  return here;
}

void OutputFolder::append(const std::string& line) {
  const std::filesystem::path path = dir_ / kManifestFile;
  if (manifest_fd_ < 0) {
    if (!has_manifest_) {
      write_file_atomically(path, kManifestHeader);
      has_manifest_ = true;
    }
    manifest_fd_ = open_output_fd(path, O_APPEND);
  }
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t w = ::write(manifest_fd_, line.data() + done, line.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) throw IOError("cannot write " + path.string() + ": " + std::strerror(errno));
    done += std::size_t(w);
  }
}

std::filesystem::path OutputFolder::claim(const std::string& name) {
  const std::filesystem::path path = dir_ / name;
  if (names_.count(name)) return path;
  for (const auto& p : {path, std::filesystem::path(path.string() + ".tmp")})
    if (exists_no_follow(p)) {
      refuse_non_regular(p);  // a link or a folder: said as such
      throw ConfigError(p.string() +
                        " is in the output folder but is not a file mdsph wrote "
                        "there (" +
                        kManifestFile +
                        " does not list it): mdsph never overwrites or removes a file it did "
                        "not write; move it away, or give the writer another name or the run "
                        "another --out");
    }
  append(name + "\n");
  names_.insert(name);
  order_.push_back(name);
  return path;
}

std::size_t OutputFolder::remove_written() {
  std::size_t removed = 0;
  for (const auto& n : order_)
    for (const auto& p : {dir_ / n, std::filesystem::path((dir_ / n).string() + ".tmp")}) {
      if (!exists_no_follow(p)) continue;
      // A link or a folder at a listed name was put there since: not the run's file.
      refuse_non_regular(p);
      if (::unlink(p.c_str()) != 0)
        throw IOError("--overwrite: cannot remove " + p.string() + ": " + std::strerror(errno));
      ++removed;
    }
  start_afresh();
  return removed;
}

void OutputFolder::start_afresh() {
  if (manifest_fd_ >= 0) ::close(manifest_fd_);
  manifest_fd_ = -1;
  names_.clear();
  order_.clear();
  if (has_manifest_) write_file_atomically(dir_ / kManifestFile, kManifestHeader);
}

std::size_t OutputFolder::remove_temporaries() {
  std::size_t removed = 0;
  for (const auto& n : order_) {
    const std::filesystem::path tmp = (dir_ / n).string() + ".tmp";
    if (!exists_no_follow(tmp)) continue;
    refuse_non_regular(tmp);
    if (::unlink(tmp.c_str()) == 0) ++removed;
  }
  return removed;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::filesystem::path output_path(const Scene& scene, const std::string& name) {
  if (scene.outputs) return scene.outputs->claim(name);
  return scene.output_dir / name;
}

bool is_own_output(const Scene& scene, const std::string& name) {
  return !scene.outputs || scene.outputs->wrote(name);
}

std::vector<std::pair<std::string, std::string>> reserved_output_names() {
  return {{kRunRecordFile, "the run record mdsph run writes"},
          {kCheckpointFile, "the checkpoint mdsph run writes (--checkpoint-every)"},
          {kManifestFile, "the list of the run's files mdsph keeps"},
          {kLockFile, "the lock mdsph holds on the output folder during a run"}};
}

}  // namespace mdsph
