// Input files (scene scripts, extended-XYZ and LAMMPS data files, material files, calibrate's
// CSV, batch tables) are read from regular files only: a folder, a FIFO or a device named as an
// input is refused before it is opened, so a FIFO cannot block the reader.
#pragma once

#include <string>

namespace mdsph {

// What `path` is when it is not a regular file (stat, following symbolic links): "a directory",
// "a FIFO (named pipe)", "a character device", "a block device", "a socket", "not a file"; empty
// for a regular file; "missing" when it does not exist (or cannot be examined).
std::string input_file_kind(const std::string& path);

// Throws ConfigError unless `path` names an existing regular file. `what` names the input in the
// message ("extended-XYZ file", "the scene file"): "cannot open WHAT 'PATH': no such file" or
// "WHAT 'PATH' is a FIFO (named pipe): regular files only". Never opens the file.
void require_regular_file(const std::string& path, const std::string& what);

}  // namespace mdsph
