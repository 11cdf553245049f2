// Small helpers for writing output files safely: write to a temporary name, then rename, so a
// killed run never leaves a half-written file behind.
#pragma once

#include <filesystem>
#include <string>

namespace mdsph {

// Write `text` to `path` atomically (temporary file + rename). Throws std::runtime_error.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);
// Rename `tmp` to `path`, throwing std::runtime_error with both names on failure.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path);

}  // namespace mdsph
