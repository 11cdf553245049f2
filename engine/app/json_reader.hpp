// A small JSON reader for the files mdsph writes itself (run.json): objects, arrays, strings
// (with \uXXXX escapes), numbers, true/false/null. `mdsph batch` reads the run records of its
// rows with it. Errors are ConfigError naming the file and the byte offset.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mdsph::json {

struct Value {
  enum Type { Null, Bool, Number, String, Array, Object } type = Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Value> array;
  std::map<std::string, Value> object;

  // The member `key` of an object, or nullptr (also when this is not an object).
  const Value* find(const std::string& key) const;
};

// Parses the whole of `text` (trailing white space allowed); `where` names it in errors.
Value parse(std::string_view text, const std::string& where);
// Reads and parses a file; ConfigError when it cannot be read or is not JSON.
Value read_file(const std::string& path);

}  // namespace mdsph::json
