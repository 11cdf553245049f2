// The pieces of `mdsph batch` (engine/app/cmd_batch.cpp) that need no processes: the parameter
// table, the run record of a row's earlier run, the final history values a row collects, and the
// summary CSV's cells.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mdsph::batch {

// A whitespace table: the first line names the parameters, each further line is one run with
// those values. Blank lines and lines starting with '#' are skipped.
struct Table {
  struct Row {
    int line = 0;  // 1-based line of the table file
    std::vector<std::string> values;
  };
  std::string path;
  std::vector<std::string> names;
  std::vector<Row> rows;
};
// ConfigError with path:line for a missing header, a name that is not a parameter name
// ([A-Za-z_][A-Za-z0-9_]*), a name given twice, a row with another number of values, no rows.
Table read_table(const std::string& path);

// "a,b,c" -> {a, b, c}; ConfigError for an empty item.
std::vector<std::string> split_list(const std::string& list, const std::string& option);

// The folder of row k (1-based): row_001, row_002, ...
std::string row_folder(std::size_t k);

// What run.json in a row's folder says about the run that wrote it.
struct Record {
  bool present = false;
  int status = -1;
  double wall_seconds = 0.0;
  std::string message;
  std::string scene_hash;
  std::vector<std::string> settings;  // the run's settings (settings_of)
};
// The record in `dir`, or present = false when it has none; ConfigError for a damaged one.
Record read_record(const std::filesystem::path& dir);
// The settings of a command line: each --set NAME=VALUE as "NAME=VALUE" and --steps N as
// "--steps=N" (either form of each option: "--set X" or "--set=X"), in order.
std::vector<std::string> settings_of(const std::vector<std::string>& command_line);

// The last row of a history CSV, for the columns asked: a column is matched by its full header
// (`depth[A]`) or by its name without the unit (`depth`).
struct Collected {
  bool read = false;                 // the file exists and has a data row
  std::vector<std::string> headers;  // the matched full header per column ("" when missing)
  std::vector<std::string> values;   // "" when missing
  std::vector<std::string> all;      // every header of the file, for error messages
};
Collected final_values(const std::filesystem::path& history,
                       const std::vector<std::string>& columns);

// A CSV cell: quoted (with "" for ") when it holds a comma, a quote or a line break.
std::string csv_cell(const std::string& text);

}  // namespace mdsph::batch
