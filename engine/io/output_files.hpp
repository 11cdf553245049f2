// Writing output files safely. Every write is checked: a full disk or any other I/O error is an
// IOError (exit status 4) naming the file and the reason, never a crash or a silent short file.
// Whole files are written under a temporary name (NAME.tmp) and renamed, so a killed run never
// leaves a half-written file under the real name; a failed write removes its temporary file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mdsph {

// Write `text` to `path` atomically (temporary file + rename). With `sync`, the data reaches the
// disk before the rename (checkpoints). Throws IOError.
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           bool sync = false);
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
  void open(const std::filesystem::path& path);
  void open_truncated_to(const std::filesystem::path& path, std::uint64_t keep_bytes);
  bool is_open() const { return file_ != nullptr; }
  void write(std::string_view text);
  void flush();
  std::uint64_t bytes() const { return bytes_; }  // written so far, from the file's start
  void close();

 private:
  [[noreturn]] void fail(const char* what) const;
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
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
// Remove the temporary files (NAME.tmp) a killed run left in `dir`. Returns how many.
std::size_t remove_temporary_files(const std::filesystem::path& dir);

}  // namespace mdsph
