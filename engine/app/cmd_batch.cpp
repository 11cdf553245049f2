// `mdsph batch SCENE --table FILE`: a parameter sweep. Each row of the table is one `mdsph run`
// of the scene with the row's --set values, in its own folder (OUT/row_NNN), as a child process
// (a row that crashes or fails does not touch the others); up to --jobs run at a time. The
// summary (OUT/summary.csv) has one line per row: its parameters, result, exit status, wall
// time, the collected final history values and the message. A row whose run.json says it
// finished (status 0) with the same settings and scene is skipped when the batch runs again.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <thread>

#include <fcntl.h>
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/program_options.hpp>

#include "engine/app/batch.hpp"
#include "engine/app/commands.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/input_file.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/output_files.hpp"
#include "engine/io/output_folder.hpp"

namespace po = boost::program_options;

namespace mdsph {

namespace {

volatile std::sig_atomic_t g_batch_signal = 0;
extern "C" void on_batch_signal(int sig) {
  g_batch_signal = sig;
}

struct Options {
  std::string scene, table, collect;
  std::filesystem::path out;
  std::vector<std::string> sets;
  SceneOptions lua;  // --lua-path DIR..., --trust-scene: passed on to every run
  std::optional<long> steps;
  int jobs = 1, threads = 0;
  bool overwrite = false;
};

enum class Result { NotRun, Ok, Failed, Interrupted };
const char* name_of(Result r) {
  switch (r) {
    case Result::Ok:
      return "ok";
    case Result::Failed:
      return "failed";
    case Result::Interrupted:
      return "interrupted";
    default:
      return "not_run";
  }
}

struct RowState {
  std::vector<std::string> settings;  // batch --set, row --set, --steps (batch::settings_of)
  std::filesystem::path dir;
  Result result = Result::NotRun;
  bool skipped = false;  // finished in an earlier batch
  bool rerun = false;    // the folder holds an earlier run of this row: --overwrite
  int status = -1;
  double wall = 0.0;
  std::string message;
  pid_t pid = 0;
  std::chrono::steady_clock::time_point started;
};

std::string row_label(const batch::Table& t, std::size_t k) {
  std::string s;
  for (std::size_t j = 0; j < t.names.size(); ++j)
    s += (j ? " " : "") + t.names[j] + "=" + t.rows[k].values[j];
  return s;
}

std::string last_line_of(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  if (last.rfind("mdsph: ", 0) == 0) last = last.substr(7);
  return last;
}

std::string scene_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return fnv1a_hex(
      std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
}

pid_t launch(const Options& o, const RowState& row, int threads, const std::filesystem::path& log) {
  // Before the fork: a link or another file at the log's name is refused here, in the batch.
  const int fd = open_output_fd(log, O_TRUNC);
  std::vector<std::string> argv = {
      "mdsph", "run", o.scene, "--out", row.dir.string(), "--threads", std::to_string(threads)};
  for (const auto& s : row.settings) {
    if (s.rfind("--steps=", 0) == 0)
      argv.push_back(s);
    else
      argv.insert(argv.end(), {"--set", s});
  }
  if (row.rerun) argv.push_back("--overwrite");
  for (const auto& d : o.lua.lua_paths) argv.insert(argv.end(), {"--lua-path", d});
  if (o.lua.trust_scene) argv.push_back("--trust-scene");
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) {
    ::close(fd);
    throw IOError(std::string("cannot start a run: fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // Its own process group: a Ctrl-C at the terminal reaches the batch alone, which passes it
    // on once (a second SIGINT would stop a run without its checkpoint).
    setpgid(0, 0);
    dup2(fd, 1);
    dup2(fd, 2);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv("/proc/self/exe", cargv.data());
    const char msg[] = "mdsph batch: cannot start mdsph (execv /proc/self/exe)\n";
    [[maybe_unused]] const ssize_t w = ::write(2, msg, sizeof msg - 1);
    _exit(127);
  }
  ::close(fd);
  return pid;
}

void write_summary(OutputFolder& folder, const batch::Table& t, const std::vector<RowState>& rows,
                   const std::vector<std::string>& collect,
                   std::vector<std::string>& collect_headers) {
  std::vector<batch::Collected> got;
  for (const auto& r : rows) {
    got.push_back(batch::final_values(r.dir / "history.csv", collect));
    for (std::size_t k = 0; k < collect.size(); ++k)
      if (collect_headers[k].empty() && !got.back().headers[k].empty())
        collect_headers[k] = got.back().headers[k];
  }
  std::string s = "row,folder";
  for (const auto& n : t.names) {
    s += ',';
    s += batch::csv_cell(n);
  }
  s += ",result,status,wall[s]";
  for (std::size_t k = 0; k < collect.size(); ++k) {
    s += ',';
    s += batch::csv_cell(collect_headers[k].empty() ? collect[k] : collect_headers[k]);
  }
  s += ",message\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RowState& r = rows[i];
    s += std::to_string(i + 1) + "," + batch::csv_cell(r.dir.filename().string());
    for (const auto& v : t.rows[i].values) {
      s += ',';
      s += batch::csv_cell(v);
    }
    s += std::string(",") + name_of(r.result) + "," +
         (r.status >= 0 ? std::to_string(r.status) : std::string()) + ",";
    if (r.result != Result::NotRun) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3f", r.wall);
      s += buf;
    }
    for (std::size_t k = 0; k < collect.size(); ++k) {
      s += ',';
      if (r.result != Result::NotRun) s += batch::csv_cell(got[i].values[k]);
    }
    s += ',';
    s += batch::csv_cell(r.message);
    s += '\n';
  }
  write_file_atomically(folder.claim("summary.csv"), s);
}

Options parse(const std::vector<std::string>& args, std::ostream& out, bool& help) {
  po::options_description opts("batch options");
  opts.add_options()("help,h", "show this help")(
      "table", po::value<std::string>(),
      "the parameter table: first line parameter names, then one line of values per run")(
      "jobs,j", po::value<int>()->default_value(1), "runs at a time")(
      "out,o", po::value<std::string>(), "the batch folder (default out/<scene name>_batch)")(
      "collect", po::value<std::string>(),
      "history columns whose final values go into summary.csv: name,name,...")(
      "set,s", po::value<std::vector<std::string>>()->composing(),
      "a scene parameter for every row: --set name=value (repeatable)")(
      "steps,n", po::value<long>(), "number of steps of every run (overrides the scene)")(
      "threads,t", po::value<int>(), "OpenMP threads of each run (default: cores / jobs)")(
      "overwrite", "run every row again, also those that finished in an earlier batch");
  add_lua_options(opts);
  po::options_description hidden;
  hidden.add_options()("command", po::value<std::string>())("scene", po::value<std::string>());
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("command", 1).add("scene", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    throw ConfigError(std::string("batch: ") + e.what());
  }
  Options o;
  if (vm.count("help")) {
    out << kUsage << "\n" << opts;
    help = true;
    return o;
  }
  if (!vm.count("scene"))
    throw ConfigError("batch: missing scene file (mdsph batch SCENE --table FILE)");
  if (!vm.count("table"))
    throw ConfigError(
        "batch: missing --table FILE (first line parameter names, then one row per run)");
  o.scene = resolve_scene_path(vm["scene"].as<std::string>());
  require_regular_file(o.scene, "the scene file");
  read_lua_options(vm, o.lua);
  (void)lua_roots(o.scene, o.lua);  // a --lua-path that is not a folder: refused here
  o.table = vm["table"].as<std::string>();
  o.jobs = vm["jobs"].as<int>();
  if (o.jobs < 1 || o.jobs > max_threads())
    throw ConfigError("batch: --jobs must be 1.." + std::to_string(max_threads()) + ", got " +
                      std::to_string(o.jobs));
  if (vm.count("threads")) {
    o.threads = vm["threads"].as<int>();
    if (o.threads < 1 || o.threads > max_threads())
      throw ConfigError("batch: --threads must be 1.." + std::to_string(max_threads()) + ", got " +
                        std::to_string(o.threads));
  }
  if (vm.count("steps")) {
    o.steps = vm["steps"].as<long>();
    if (*o.steps < 0) throw ConfigError("batch: --steps must be 0 or more");
  }
  if (vm.count("set")) o.sets = vm["set"].as<std::vector<std::string>>();
  for (const auto& s : o.sets)
    if (s.find('=') == std::string::npos || s.front() == '=')
      throw ConfigError("batch: --set '" + s + "' must be NAME=VALUE");
  if (vm.count("collect")) o.collect = vm["collect"].as<std::string>();
  o.overwrite = vm.count("overwrite") > 0;
  o.out = vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>())
                          : std::filesystem::path("out") /
                                (std::filesystem::path(o.scene).stem().string() + "_batch");
  return o;
}

}  // namespace

int batch_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  bool help = false;
  const Options o = parse(args, out, help);
  if (help) return kExitOk;
  const batch::Table table = batch::read_table(o.table);
  const std::vector<std::string> collect =
      o.collect.empty() ? std::vector<std::string>{} : batch::split_list(o.collect, "--collect");
  for (const auto& s : o.sets) {
    const std::string name = s.substr(0, s.find('='));
    for (const auto& n : table.names)
      if (n == name)
        throw ConfigError("batch: parameter '" + name + "' is both in --set and a column of " +
                          o.table + "; give it in one place");
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw IOError("cannot create " + o.out.string() + ": " + ec.message());
  // The batch folder's lock, held to the end: a second batch (or a run) on it is refused now,
  // before any row is looked at. Each row's run locks its own folder.
  std::string command = "mdsph", note;
  for (const auto& a : args) command += " " + a;
  OutputFolder folder(o.out, command, note);
  if (!note.empty()) err << "mdsph batch: " << note << "\n";

  const std::string hash = scene_hash(o.scene);
  std::vector<RowState> rows(table.rows.size());
  std::vector<std::size_t> skipped;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    RowState& r = rows[i];
    r.dir = o.out / batch::row_folder(i + 1);
    r.settings = o.sets;
    for (std::size_t j = 0; j < table.names.size(); ++j)
      r.settings.push_back(table.names[j] + "=" + table.rows[i].values[j]);
    if (o.steps) r.settings.push_back("--steps=" + std::to_string(*o.steps));
    if (!std::filesystem::exists(r.dir, ec)) continue;
    r.rerun = true;  // the folder holds an earlier try of this row (complete or not)
    const batch::Record rec = batch::read_record(r.dir);
    // Only a finished run is kept; a failed or interrupted one runs again (also when its row
    // was mended in the table since).
    if (!rec.present || o.overwrite || rec.status != kExitOk) continue;
    std::vector<std::string> mine = r.settings, theirs = rec.settings;
    std::sort(mine.begin(), mine.end());
    std::sort(theirs.begin(), theirs.end());
    if (mine != theirs) {
      std::string was;
      for (const auto& s : rec.settings) was += " " + s;
      throw ConfigError("batch: " + r.dir.string() + " holds a run with" +
                        (was.empty() ? std::string(" no --set") : was) +
                        " (its run.json), but row " + std::to_string(i + 1) + " (" + o.table + ":" +
                        std::to_string(table.rows[i].line) + ") is " + row_label(table, i) +
                        ": the table or the batch's --set changed since that batch. Give another "
                        "--out, or --overwrite to run every row again");
    }
    if (rec.scene_hash == hash) {
      r.skipped = true;
      r.result = Result::Ok;
      r.status = rec.status;
      r.wall = rec.wall_seconds;
      r.message = rec.message;
      skipped.push_back(i + 1);
    }
  }

  const int cores = std::max(1, omp_get_num_procs());
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / o.jobs);
  err << "mdsph batch: " << rows.size() << " row(s) of " << o.table << ", " << o.jobs
      << " at a time, " << threads << " thread(s) each, into " << o.out.string() << "\n";
  if (!skipped.empty()) {
    err << "mdsph batch: skipped row(s)";
    for (std::size_t k : skipped) err << " " << k;
    err << ": finished in an earlier batch with the same settings (run.json status 0); "
           "--overwrite runs them again\n";
  }

  struct sigaction sa {
  }, old_int{}, old_term{};
  sa.sa_handler = on_batch_signal;
  sigemptyset(&sa.sa_mask);
  g_batch_signal = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  struct Restore {
    struct sigaction i, t;
    ~Restore() {
      sigaction(SIGINT, &i, nullptr);
      sigaction(SIGTERM, &t, nullptr);
    }
  } restore{old_int, old_term};

  std::vector<std::string> collect_headers(collect.size());
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool forwarded = false;
  write_summary(folder, table, rows, collect, collect_headers);
  for (;;) {
    const int sig = g_batch_signal;
    if (sig && !forwarded) {
      for (const auto& [pid, i] : running) kill(pid, sig);
      forwarded = true;
      err << "mdsph batch: " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << ": passed on to "
          << running.size() << " running row(s); no more rows start\n";
    }
    while (!sig && running.size() < std::size_t(o.jobs) && next < rows.size()) {
      RowState& r = rows[next];
      if (r.skipped) {
        ++next;
        continue;
      }
      std::filesystem::create_directories(r.dir, ec);
      if (ec) throw IOError("cannot create " + r.dir.string() + ": " + ec.message());
      // A run that failed before its scene loaded writes no record: an older one must not be
      // read as this run's.
      std::filesystem::remove(r.dir / "run.json", ec);
      const std::filesystem::path log = folder.claim(batch::row_folder(next + 1) + ".log");
      r.started = std::chrono::steady_clock::now();
      r.pid = launch(o, r, threads, log);
      running[r.pid] = next;
      err << "mdsph batch: row " << next + 1 << " (" << row_label(table, next) << ") started\n";
      ++next;
    }
    if (running.empty()) break;
    int wstatus = 0;
    const pid_t done = waitpid(-1, &wstatus, WNOHANG);
    if (done == 0 || (done < 0 && errno == EINTR)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (done < 0) throw IOError(std::string("waitpid: ") + std::strerror(errno));
    auto it = running.find(done);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    RowState& r = rows[i];
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
    r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    const std::filesystem::path log = o.out / (batch::row_folder(i + 1) + ".log");
    batch::Record rec;
    try {
      rec = batch::read_record(r.dir);
    } catch (const ConfigError&) {
      rec.present = false;
    }
    if (rec.present && rec.status == r.status) {
      r.wall = rec.wall_seconds;
      r.message = rec.message;
    } else {
      r.message = last_line_of(log);
    }
    r.result = r.status == kExitOk                                           ? Result::Ok
               : r.status == kExitInterrupted || r.status == kExitTerminated ? Result::Interrupted
                                                                             : Result::Failed;
    err << "mdsph batch: row " << i + 1 << " (" << row_label(table, i) << ") "
        << (r.status == 0 ? "finished" : "ended with exit status " + std::to_string(r.status))
        << " in " << r.wall << " s" << (r.status ? ": " + r.message : std::string()) << "\n";
    write_summary(folder, table, rows, collect, collect_headers);
  }
  write_summary(folder, table, rows, collect, collect_headers);

  // A collected column that a finished row's history does not have is a typo in --collect.
  int status = kExitOk;
  for (std::size_t k = 0; k < collect.size(); ++k) {
    for (const auto& r : rows) {
      if (r.result != Result::Ok) continue;
      const batch::Collected c = batch::final_values(r.dir / "history.csv", collect);
      if (!c.headers[k].empty()) continue;
      std::string all;
      for (const auto& h : c.all) all += (all.empty() ? "" : ", ") + h;
      err << "mdsph batch: --collect: '" << collect[k] << "' is not a column of "
          << (r.dir / "history.csv").string()
          << (c.all.empty() ? std::string(" (no such file)") : "; its columns are " + all) << "\n";
      status = kExitBadInput;
      break;
    }
  }
  std::vector<std::size_t> failed;
  std::size_t ok = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].result == Result::Ok)
      ++ok;
    else if (rows[i].result != Result::NotRun)
      failed.push_back(i + 1);
  }
  err << "mdsph batch: " << ok << " of " << rows.size() << " row(s) finished";
  if (!failed.empty()) {
    err << "; failed:";
    for (std::size_t k : failed) err << " " << k;
  }
  err << "; summary " << (o.out / "summary.csv").string() << "\n";
  if (g_batch_signal) return g_batch_signal == SIGINT ? kExitInterrupted : kExitTerminated;
  if (status != kExitOk) return status;
  return failed.empty() ? kExitOk : kExitSomeRowsFailed;
}

}  // namespace mdsph
