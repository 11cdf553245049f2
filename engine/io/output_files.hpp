// Writing output files safely. Every write is checked: a full disk or any other I/O error is an
// IOError (exit status 4) naming the file and the reason, never a crash or a silent short file.
// Whole files are written under a temporary name (NAME.tmp) and renamed, so a killed run never
// leaves a half-written file under the real name; a failed write removes its temporary file.
// No write follows a symbolic link: a link (or a folder, FIFO or device) at an output name or
// its temporary name is a ConfigError (exit status 2) naming it, checked before the file is
// opened and again by the open itself (O_NOFOLLOW), so nothing outside the output set is
// written. Which files of a folder are a run's own is the manifest's business
// (engine/io/output_folder.hpp).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mdsph {

// Write `text` to `path` atomically (temporary file + rename). With `sync`, the data reaches the
// disk before the rename (checkpoints). A regular file at PATH.tmp is the temporary file of a
// killed write and is replaced. Throws IOError, or ConfigError for a link or a non-regular
// file at `path` or PATH.tmp.
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           bool sync = false);
// ConfigError when something other than a regular file is at `path` (a symbolic link, even a
// dangling one; a folder, FIFO, socket or device), naming it; nothing when there is nothing.
void refuse_non_regular(const std::filesystem::path& path);
// Open `path` for writing without following a link: O_WRONLY | O_CREAT | O_NOFOLLOW |
// O_CLOEXEC | `flags` (O_TRUNC, O_APPEND, O_EXCL; O_RDWR in place of O_WRONLY), mode 0644,
// never blocking on a FIFO.
// Returns the descriptor; ConfigError for what refuse_non_regular refuses, IOError otherwise.
int open_output_fd(const std::filesystem::path& path, int flags);
// FNV-1a (64 bits) of `bytes`, continuing from `h` (the offset basis by default).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 14695981039346656037ull);
// Rename `tmp` to `path`, throwing IOError with both names on failure.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path);

// A file written row by row (History): every write and flush is checked (IOError).
class AppendFile {
 public:
  AppendFile() = default;
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  // Start the file empty, or (restart) keep its first `keep_bytes` bytes and append after them.
  // The kept bytes must hash to `expected_hash` (hash() when the checkpoint was taken): a file
  // edited since is a ConfigError, so a continued file never mixes rows of another origin.
  void open(const std::filesystem::path& path);
  void open_truncated_to(const std::filesystem::path& path, std::uint64_t keep_bytes,
                         std::uint64_t expected_hash);
  bool is_open() const { return file_ != nullptr; }
  void write(std::string_view text);
  void flush();
  std::uint64_t bytes() const { return bytes_; }  // written so far, from the file's start
  std::uint64_t hash() const { return hash_; }    // fnv1a64 of those bytes
  void close();

 private:
  [[noreturn]] void fail(const char* what) const;
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
  std::uint64_t hash_ = fnv1a64({});
};

// The files of an earlier run in an output folder: VTU/PVD series, XYZ frames, CSV histories,
// checkpoints, run records and leftover temporary files (names ending in .vtu .pvd .csv .tmp,
// or starting with "checkpoint" or "watchdog_", or run.json), the frames XYZWriter writes
// (PREFIX_NNNNNN.xyz only: not any .xyz, which may be the run's input) and the data files
// LAMMPSDataWriter writes (is_series_file: PREFIX_NNNNNN.data, PREFIX_final.data; not any
// .data). Sorted by name.
std::vector<std::filesystem::path> earlier_outputs(const std::filesystem::path& dir);
// True for PREFIX_NNNNNN<ext> (six or more digits) and PREFIX_final<ext>, PREFIX not empty: the
// names of the series files a writer engine numbers by step.
bool is_series_file(const std::string& name, const std::string& ext);

}  // namespace mdsph
