#include "engine/app/batch.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/app/json_reader.hpp"
#include "engine/app/run_record.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/input_file.hpp"

namespace mdsph::batch {

namespace {

bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream is(line);
  std::vector<std::string> w;
  for (std::string t; is >> t;) w.push_back(t);
  return w;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

std::string unitless(const std::string& header) {
  return header.substr(0, header.find('['));
}

}  // namespace

Table read_table(const std::string& path) {
  if (input_file_kind(path) != "missing") require_regular_file(path, "the table");
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot read the table " + path);
  Table t;
  t.path = path;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::vector<std::string> w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string at = path + ":" + std::to_string(n);
    if (t.names.empty()) {
      std::set<std::string> seen;
      for (const auto& name : w) {
        if (!is_name(name))
          throw ConfigError(at + ": '" + name +
                            "' is not a parameter name (the first line names the scene's "
                            "parameters: letters, digits and _, e.g. `radius speed`)");
        if (!seen.insert(name).second)
          throw ConfigError(at + ": parameter '" + name + "' is named twice");
      }
      t.names = w;
      continue;
    }
    if (w.size() != t.names.size()) {
      std::string names;
      for (const auto& s : t.names) names += (names.empty() ? "" : " ") + s;
      throw ConfigError(at + ": " + std::to_string(w.size()) + " value(s) for " +
                        std::to_string(t.names.size()) + " parameter(s) (" + names +
                        "); give one value per parameter, separated by white space");
    }
    t.rows.push_back({n, w});
  }
  if (t.names.empty())
    throw ConfigError(path +
                      ": the table is empty; its first line names the parameters "
                      "(e.g. `radius`), each further line is one run");
  if (t.rows.empty())
    throw ConfigError(path + ": the table has parameter names but no rows (one line per run)");
  return t;
}

std::vector<std::string> split_list(const std::string& list, const std::string& option) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream is(list);
  while (std::getline(is, item, ',')) {
    if (item.empty())
      throw ConfigError(option + " '" + list + "': an empty name (give names separated by commas)");
    items.push_back(item);
  }
  if (items.empty()) throw ConfigError(option + ": give one or more names separated by commas");
  return items;
}

std::string row_folder(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "row_%03zu", k);
  return buf;
}

std::vector<std::string> settings_of(const std::vector<std::string>& command_line) {
  std::vector<std::string> s;
  for (std::size_t i = 0; i < command_line.size(); ++i) {
    const std::string& a = command_line[i];
    if (a == "--set" && i + 1 < command_line.size())
      s.push_back(command_line[++i]);
    else if (a.rfind("--set=", 0) == 0)
      s.push_back(a.substr(6));
    else if (a == "--steps" && i + 1 < command_line.size())
      s.push_back("--steps=" + command_line[++i]);
    else if (a.rfind("--steps=", 0) == 0)
      s.push_back(a);
  }
  return s;
}

Record read_record(const std::filesystem::path& dir) {
  Record r;
  const std::filesystem::path file = dir / kRunRecordFile;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return r;
  const json::Value v = json::read_file(file.string());
  const json::Value* status = v.find("status");
  const json::Value* argv = v.find("command_line");
  if (!status || status->type != json::Value::Number || !argv || argv->type != json::Value::Array)
    throw ConfigError(file.string() + ": not a run record of mdsph (no status or command_line)");
  r.present = true;
  r.status = int(status->number);
  if (const json::Value* w = v.find("wall_seconds"); w && w->type == json::Value::Number)
    r.wall_seconds = w->number;
  if (const json::Value* m = v.find("message"); m && m->type == json::Value::String)
    r.message = m->string;
  if (const json::Value* h = v.find("scene_fnv1a"); h && h->type == json::Value::String)
    r.scene_hash = h->string;
  std::vector<std::string> args;
  for (const auto& a : argv->array)
    if (a.type == json::Value::String) args.push_back(a.string);
  r.settings = settings_of(args);
  return r;
}

Collected final_values(const std::filesystem::path& history,
                       const std::vector<std::string>& columns) {
  Collected c;
  c.headers.assign(columns.size(), "");
  c.values.assign(columns.size(), "");
  std::ifstream in(history);
  std::string header, line, last;
  if (!in || !std::getline(in, header)) return c;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  c.all = split_csv_line(header);
  if (last.empty()) return c;
  c.read = true;
  const std::vector<std::string> cells = split_csv_line(last);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    for (std::size_t j = 0; j < c.all.size() && j < cells.size(); ++j) {
      if (c.all[j] == columns[k] || unitless(c.all[j]) == columns[k]) {
        c.headers[k] = c.all[j];
        c.values[k] = cells[j];
        break;
      }
    }
  }
  return c;
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string r = "\"";
  for (char c : text) r += c == '"' ? std::string("\"\"") : std::string(1, c);
  return r + "\"";
}

}  // namespace mdsph::batch
