#include "engine/app/run_record.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <system_error>

#include <omp.h>
#include <sys/resource.h>

#include "engine/app/build_info.hpp"
#include "engine/app/commands.hpp"
#include "engine/core/pipeline.hpp"
#include "engine/core/scene.hpp"
#include "engine/io/output_files.hpp"

namespace mdsph {

namespace {

// User + system CPU time of the process, all threads, seconds.
double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  auto s = [](const timeval& tv) { return double(tv.tv_sec) + 1e-6 * double(tv.tv_usec); };
  return s(ru.ru_utime) + s(ru.ru_stime);
}

// The shortest text that reads back as `x`; null for a non-finite value (JSON has none).
std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string json_value(const ParamValue& v) {
  struct Visit {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return json_number(d); }
    std::string operator()(const std::string& s) const { return json_string(s); }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string r = "[";
      for (std::size_t k = 0; k < l.size(); ++k) r += (k ? ", " : "") + json_string(l[k]);
      return r + "]";
    }
  };
  return std::visit(Visit{}, v);
}

}  // namespace

std::vector<std::filesystem::path> earlier_run_files(const std::filesystem::path& dir) {
  auto files = earlier_outputs(dir);
  if (files.size() == 1 && files.front().filename() == kRunRecordFile) files.clear();
  return files;
}

bool holds_nothing_but_a_record(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return false;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const auto name = entry.path().filename();
    if (name != kRunRecordFile && name != kLockFile && name != kManifestFile) return false;
  }
  return !ec;
}

std::string json_string(std::string_view text) {
  std::string r = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        r += "\\\"";
        break;
      case '\\':
        r += "\\\\";
        break;
      case '\n':
        r += "\\n";
        break;
      case '\t':
        r += "\\t";
        break;
      case '\r':
        r += "\\r";
        break;
      case '\b':
        r += "\\b";
        break;
      case '\f':
        r += "\\f";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char hex[] = "0123456789abcdef";
          r += "\\u00";
          r += hex[(c >> 4) & 0xf];
          r += hex[c & 0xf];
        } else {
          r += c;  // printable ASCII, and UTF-8 bytes as they are
        }
    }
  }
  return r + "\"";
}

RunRecord::RunRecord(const SceneArgs& args)
    : args_(args),
      start_time_(utc_now()),
      start_(std::chrono::steady_clock::now()),
      cpu_start_(cpu_seconds()) {}

void RunRecord::loaded(const LoadedScene& scene, const RunIdentity& id, const Scene& s,
                       const Pipeline& p) {
  loaded_ = &scene;
  id_ = id;
  scene_ = &s;
  pipeline_ = &p;
}

std::string RunRecord::json(int status) const {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double cpu = cpu_seconds() - cpu_start_;
  std::error_code ec;
  const auto scene_abs = std::filesystem::absolute(args_.scene_path, ec);
  const auto cwd = std::filesystem::current_path(ec);

  std::string j = "{\n";
  auto field = [&j](std::string_view name, const std::string& value, bool last = false) {
    j += "  " + json_string(name) + ": " + value + (last ? "\n" : ",\n");
  };
  std::string argv = "[";
  for (std::size_t k = 0; k < args_.command_line.size(); ++k)
    argv += (k ? ", " : "") + json_string(args_.command_line[k]);
  field("command_line", argv + "]");
  field("working_directory", json_string(cwd.string()));
  field("scene", json_string(args_.scene_path));
  field("scene_absolute", json_string(scene_abs.string()));
  field("scene_fnv1a", json_string(id_.scene_hash));
  field("output_folder", json_string(args_.out_dir.string()));
  field("version", json_string(mdsph_version()));
  field("commit", json_string(mdsph_commit()));
  field("build_type", json_string(mdsph_build_type()));
  field("threads", std::to_string(omp_get_max_threads()));
  std::string params = "[";
  if (loaded_)
    for (std::size_t k = 0; k < loaded_->params.size(); ++k) {
      const DeclaredParam& p = loaded_->params[k];
      params += std::string(k ? "," : "") + "\n    {\"name\": " + json_string(p.name) +
                ", \"value\": " + (p.has_value ? json_value(p.value) : "null") +
                ", \"source\": " + json_string(p.source) + ", \"unit\": " + json_string(p.unit) +
                "}";
    }
  field("params", params + (params.size() > 1 ? "\n  ]" : "]"));
  field("start_time", json_string(start_time_));
  field("end_time", json_string(utc_now()));
  field("wall_seconds", json_number(wall));
  field("cpu_seconds", json_number(cpu));
  std::string engines = "[";
  if (pipeline_)
    for (std::size_t k = 0; k < pipeline_->engines().size(); ++k) {
      const Engine& e = *pipeline_->engines()[k];
      engines += std::string(k ? "," : "") + "\n    {\"name\": " + json_string(e.name()) +
                 ", \"origin\": " + json_string(e.origin()) +
                 ", \"calls\": " + std::to_string(pipeline_->calls(k)) +
                 ", \"seconds\": " + json_number(pipeline_->seconds(k)) + "}";
    }
  field("engines", engines + (engines.size() > 1 ? "\n  ]" : "]"));
  field("particles", scene_ ? std::to_string(scene_->particles.size()) : "null");
  field("scene_steps", loaded_ ? std::to_string(loaded_->steps) : "null");
  field("first_step", first_step_ ? std::to_string(*first_step_) : "null");
  field("last_step", first_step_ && scene_ ? std::to_string(scene_->step) : "null");
  field("steps_run", first_step_ && scene_ ? std::to_string(scene_->step - *first_step_) : "0");
  field("restart", args_.restart ? json_string(args_.restart->string()) : "null");
  field("status", std::to_string(status));
  field("message", json_string(message_), true);
  return j + "}\n";
}

void RunRecord::write(int status) {
  write_file_atomically(folder_ ? folder_->claim(kRunRecordFile) : args_.out_dir / kRunRecordFile,
                        json(status));
}

void RunRecord::write_failure(const std::exception_ptr& e, std::ostream& err) noexcept {
  try {
    if (!loaded_) return;  // the scene did not load: no record
    if (!folder_) return;  // the folder was not locked (or not made): maybe another run's
    // Before the folder was accepted: only into a folder of nothing else, never a restart's.
    if (!writable_ && (args_.restart || !holds_nothing_but_a_record(args_.out_dir))) return;
    const ExitReport r = describe_failure(e);
    message_ = r.message;
    write(r.status);
  } catch (const std::exception& w) {
    err << "mdsph: the run record " << kRunRecordFile
        << " could not be written either: " << w.what() << "\n";
  } catch (...) {
    err << "mdsph: the run record " << kRunRecordFile << " could not be written either\n";
  }
}

}  // namespace mdsph
