// `fibtree bench`: the paper's benchmark protocol on fibtree's planners, counted honestly. Every run
// goes through a child process (one crash or hang is one failed run, not the end of a campaign);
// a run counts as solved only with exact status and a path that the independent re-check
// (engine::checkPath, 10x finer than planning) accepts. Outputs per campaign entry the OMPL 1.5
// benchmark log (what the paper's tooling reads), and for all runs runs.csv, summary.txt (rates
// with Wilson intervals) and one success graph per group.
#include "bench.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <stop_token>
#include <thread>

#include "campaign.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "output_error.hpp"
#include "report.hpp"
#include "run_table.hpp"
#include "view.hpp"

namespace fibtree::cli {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kExitBadInput = 2;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fmt(double v, int digits = 9) {
  if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// ---- what is benchmarked -----------------------------------------------------------------------

struct PlannerChoice {
  engine::PlannerKind kind = engine::PlannerKind::FibrationRrt;
  engine::TreeChoice tree = engine::TreeChoice::Scenario;
  double drrt_roadmap_time_s = 1.0;  ///< drrt only, already scaled
  std::string name;      ///< as given, e.g. "drrt:5" or "fibration-rrt:decomposition"
  int threads = 1;
  std::string log_name;  ///< OMPL planner name, e.g. "geometric_rrt-2t"
  std::string label;     ///< for tables and legends
  bool paper_defaults = false;  ///< "planner:tree:paper": the paper's search, no shortcutting
};

/// "planner[:tree[:paper]]" (the tree only matters to Fibration-RRT and ompl-qrrt; "paper" runs
/// the paper's search exactly, PlannerSettings::paper_defaults) or "drrt[:seconds]".
PlannerChoice parsePlannerChoice(const std::string& name, int threads, bool several_thread_counts, double time_scale) {
  const auto colon = name.find(':');
  const std::string base = name.substr(0, colon);
  const auto kind = engine::parsePlanner(base);
  if (!kind) throw std::invalid_argument("unknown planner '" + name + "'");
  PlannerChoice c;
  c.kind = *kind;
  c.name = name;
  c.threads = threads;
  c.label = name;
  if (colon != std::string::npos) {
    const std::string arg = name.substr(colon + 1);
    if (*kind == engine::PlannerKind::Drrt) {
      std::size_t used = 0;
      double t = 0.0;
      try {
        t = std::stod(arg, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != arg.size() || !(t > 0.0) || !std::isfinite(t))
        throw std::invalid_argument("'" + name + "': drrt:T needs T, the roadmap seconds per robot, a number > 0");
      c.drrt_roadmap_time_s = t;
    } else {
      std::string tree_name = arg;
      if (const auto second = tree_name.find(':'); second != std::string::npos) {
        if (tree_name.substr(second + 1) != "paper")
          throw std::invalid_argument("unknown mode in '" + name + "' (only 'paper' may follow the tree)");
        c.paper_defaults = true;
        tree_name.resize(second);
      }
      const auto tree = engine::parseTreeChoice(tree_name);
      if (!tree) throw std::invalid_argument("unknown tree in '" + name + "' (scenario, none, decomposition, prioritization)");
      c.tree = *tree;
    }
  }
  if (*kind == engine::PlannerKind::Drrt && time_scale != 1.0) {
    c.drrt_roadmap_time_s *= time_scale;
    c.label += " (roadmaps " + fmt(c.drrt_roadmap_time_s, 3) + " s)";
  }
  if (*kind == engine::PlannerKind::OmplQrrt) c.label += " (OMPL 1.5.2 QRRT, 2020)";
  c.log_name = "geometric_" + name;
  std::replace(c.log_name.begin(), c.log_name.end(), ':', '-');
  if (several_thread_counts) {
    const std::string n = std::to_string(threads);
    c.log_name.append("-").append(n).append("t");
    c.label.append(" (").append(n).append(threads == 1 ? " thread)" : " threads)");
  }
  return c;
}

/// One scenario with its planners and limits (a campaign entry, or a scenario named on the command line).
struct Entry {
  std::string key;       ///< names its OMPL log
  std::string group;     ///< names its table and success graph (entries may share one)
  std::string source;    ///< campaign file, for messages ("" on the command line)
  std::string scenario;  ///< scenario key (file stem)
  std::shared_ptr<const engine::Problem> problem;
  std::vector<PlannerChoice> planners;
  int runs = 1;
  double time_limit_s = 0.0;  ///< scaled
  bool scenario_settings = true;  ///< apply the scenario's planner_settings (as `fibtree solve` does)
};

struct Job {
  std::size_t entry = 0, planner = 0;
  int run = 0;
  std::uint64_t seed = 0;
};

// ---- one run, in a child process -----------------------------------------------------------------

/// Why an unsolved run failed, from what the planner returned.
std::string outcomeOf(const engine::Result& r, bool path_correct) {
  if (r.status == engine::Status::Exact) return path_correct ? "solved" : "invalid-path";
  if (r.message.rfind("roadmap-failure", 0) == 0) return "roadmap-failure";
  return engine::toString(r.status);
}

/// The identity of a run's row (which scenario, planner, run and seed); its outcome is filled later.
RunRow rowFor(const Entry& e, const PlannerChoice& p, const Job& job, double time_limit_s) {
  RunRow row;
  row.group = e.group;
  row.scenario = e.scenario;
  row.planner = p.label;
  row.threads = p.threads;
  row.run = job.run;
  row.seed = job.seed;
  row.time_limit_s = time_limit_s;
  return row;
}

/// Runs the job in this process and describes it as a row (never throws).
RunRow runHere(const Entry& e, const PlannerChoice& p, const Job& job, double time_limit_s, bool recheck,
               const std::function<void(const BenchRun&)>& before_run, const std::string& result_json) {
  RunRow row = rowFor(e, p, job, time_limit_s);
  row.status = "none";
  try {
    if (before_run) before_run({e.group, e.scenario, p.name, job.run, job.seed});
    engine::PlannerSettings settings;
    settings.planner = p.kind;
    settings.tree = p.tree;
    settings.time_limit_s = time_limit_s;
    settings.seed = job.seed;
    settings.threads = p.threads;
    settings.drrt_roadmap_time_s = p.drrt_roadmap_time_s;
    settings.paper_defaults = p.paper_defaults;
    settings.use_scenario_overrides = e.scenario_settings;  // as `fibtree solve`, unless --planner-defaults
    const engine::Result r = engine::solve(*e.problem, settings);
    const engine::Problem& problem = *e.problem;
    row.status = engine::toString(r.status);
    row.time_s = r.time_s;
    row.iterations = r.iterations;
    row.vertices = r.vertices;
    row.collision_checks = r.collision_checks;
    row.path_states = r.path.size();
    for (std::size_t i = 1; i < r.path.size(); ++i)
      row.path_length += problem.space.distance(r.path[i - 1].data(), r.path[i].data());
    row.raw_path_length = r.raw_path.empty() ? row.path_length : r.raw_path_length;
    row.simplify_time_s = r.simplify_time_s;
    row.goal_distance = r.goal_distance;
    row.range = r.range;
    row.goal_bias = r.goal_bias;
    row.message = r.message;
    if (recheck && r.status == engine::Status::Exact) {
      const engine::PathCheck check = engine::checkPath(problem, r.path, settings.motion_resolution_fraction / 10.0);
      row.path_correct = check.valid;
      if (!check.valid) row.message = "re-check: " + check.reason;
    }
    row.outcome = outcomeOf(r, row.path_correct);
    // For --view: the whole result (path included), which the row does not carry.
    if (!result_json.empty() && !r.path.empty())
      writeJson(resultToJson(problem, r, RunInfo{problem.source, job.seed, p.threads, engine::toString(p.tree)}),
                result_json);
  } catch (const std::exception& ex) {
    row.outcome = "exception";
    row.message = ex.what();
  } catch (...) {
    row.outcome = "exception";
    row.message = "an exception of unknown type";
  }
  return row;
}

/// A row for a run that never handed one back.
RunRow runHereFailed(const Entry& e, const PlannerChoice& p, const Job& job, double time_limit_s, double elapsed_s,
                     const std::string& outcome, const std::string& message) {
  RunRow row = rowFor(e, p, job, time_limit_s);
  row.outcome = outcome;
  row.status = "none";
  row.time_s = elapsed_s;
  row.message = message;
  return row;
}

void writeAll(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

/// Runs the job in a forked child, which hands its row back through a pipe. A child that dies
/// (signal, exit without a row) is a crash; one that outlives `watchdog_s` is killed. Both count
/// as failures at every time.
RunRow runIsolated(const Entry& e, const PlannerChoice& p, const Job& job, double time_limit_s, bool recheck,
                   const std::function<void(const BenchRun&)>& before_run, double watchdog_s,
                   const std::string& result_json = "") {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("bench: cannot create a pipe for a run's child process");
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error("bench: cannot start a run's child process (fork failed)");
  }
  if (pid == 0) {
    ::close(fds[0]);
    std::ostringstream out;
    writeRun(out, runHere(e, p, job, time_limit_s, recheck, before_run, result_json));
    writeAll(fds[1], out.str());
    ::close(fds[1]);
    ::_exit(0);  // no atexit handlers, no flushing of the parent's copied buffers
  }
  ::close(fds[1]);
  std::string text;
  bool killed = false;
  char buf[4096];
  for (;;) {
    const double left_s = watchdog_s - secondsSince(t0);
    if (left_s <= 0.0) {
      ::kill(pid, SIGKILL);
      killed = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::min(left_s * 1000.0 + 1.0, 1000.0)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child closed its end (finished or died)
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  const double elapsed = secondsSince(t0);
  if (!killed && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 && !text.empty()) {
    try {
      if (text.back() == '\n') text.pop_back();
      return parseRun(text);
    } catch (const std::exception& ex) {
      return runHereFailed(e, p, job, time_limit_s, elapsed, "crash", std::string("unreadable record: ") + ex.what());
    }
  }
  std::string why;
  if (killed) why = "no answer within " + fmt(watchdog_s, 3) + " s: killed";
  else if (WIFSIGNALED(wstatus)) why = std::string("died of signal ") + std::to_string(WTERMSIG(wstatus)) + " (" + strsignal(WTERMSIG(wstatus)) + ")";
  else why = "exited with code " + std::to_string(WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1) + " without a record";
  return runHereFailed(e, p, job, time_limit_s, elapsed, killed ? "killed" : "crash", why);
}

// ---- the OMPL benchmark log --------------------------------------------------------------------

// OMPL's base::PlannerStatus values, in its order (the log stores the index), then fibtree's
// outcomes OMPL has no value for.
constexpr const char* kStatusNames[] = {"Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type",
                                        "Timeout",        "Approximate solution", "Exact solution", "Crash",
                                        "Abort",          "Vertex limit",  "Invalid input",
                                        "Memory limit",   "Internal error"};

int omplStatusIndex(const RunRow& r) {
  if (r.outcome == "crash" || r.outcome == "exception") return 7;
  if (r.outcome == "killed") return 8;
  static const std::map<std::string, int> by_status = {{"exact", 6},        {"approximate", 5},  {"timeout", 4},
                                                       {"cancelled", 8},    {"vertex-limit", 9}, {"invalid-input", 10},
                                                       {"memory-limit", 11}, {"internal-error", 12}};
  const auto it = by_status.find(r.status);
  return it == by_status.end() ? 0 : it->second;
}

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0 || !buf[0]) return "UNKNOWN";
  return buf;
}

std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2) + "\n";
    }
  return "";
}

/// OMPL's time::as_string: local time as "%F %T".
std::string localTime(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  localtime_r(&tt, &tm);
  std::ostringstream s;
  s << std::put_time(&tm, "%F %T");
  return s.str();
}

/// The log's readers take the last whitespace token of the experiment name.
std::string noSpaces(std::string s) {
  std::replace_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }, '_');
  return s.empty() ? "NO_NAME" : s;
}

std::string setupInfo(const Entry& e, const BenchOptions& o, const std::string& note) {
  const engine::Problem& p = *e.problem;
  std::ostringstream s;
  s << "fibtree benchmark of scenario " << e.scenario << " (" << p.source << ")\n";
  if (!e.source.empty()) s << "Campaign: " << e.source << ", entry " << e.key << "\n";
  s << "Robots:";
  for (const auto& r : p.robots) s << " " << r.name << " (" << r.model->typeName() << ")";
  s << "\nRoot space: " << p.space.describe() << "\n";
  s << "Start configuration:";
  for (double v : p.space.toConfig(p.start.data())) s << " " << fmt(v, 6);
  s << "\nGoal configuration:";
  for (double v : p.space.toConfig(p.goal.data())) s << " " << fmt(v, 6);
  s << "\nGoal threshold: " << fmt(p.goal_threshold) << "\n";
  s << "Planner settings: "
    << (e.scenario_settings ? "the scenario's planner_settings where it has them, else the defaults"
                            : "defaults for every planner (scenario planner_settings ignored)")
    << ", run k seeded " << o.seed << " + k\n";
  s << "Solved: exact status and a path the independent re-check accepts; every run in its own process\n";
  s << note;
  return s.str();
}

/// The text OMPL 1.5's Benchmark::saveResultsToStream produces: header, one enum, then per
/// planner its common properties, the run property names (sorted, "name TYPE") and one line per
/// run of "; "-terminated values, an empty value where a property does not apply, then ".".
void writeOmplLog(const Entry& e, const BenchOptions& o, const std::string& note,
                  const std::vector<std::vector<const RunRow*>>& runs, std::chrono::system_clock::time_point started,
                  double duration_s, const std::string& path) {
  using Field = std::pair<std::string, std::function<std::string(const RunRow&)>>;
  auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
  std::vector<Field> fields = {
      {"time REAL", [](const RunRow& r) { return fmt(r.time_s, 15); }},
      {"solved BOOLEAN", [&](const RunRow& r) { return flag(r.solved()); }},
      {"status ENUM", [](const RunRow& r) { return std::to_string(omplStatusIndex(r)); }},
      {"iterations INTEGER", [](const RunRow& r) { return std::to_string(r.iterations); }},
      {"graph states INTEGER", [](const RunRow& r) { return std::to_string(r.vertices); }},
      {"collision checks INTEGER", [](const RunRow& r) { return std::to_string(r.collision_checks); }},
      {"seed INTEGER", [](const RunRow& r) { return std::to_string(r.seed); }},
      {"threads INTEGER", [](const RunRow& r) { return std::to_string(r.threads); }},
      // Like OMPL, path properties only for runs that have a path (exact or approximate).
      {"solution length REAL", [](const RunRow& r) { return r.path_states ? fmt(r.path_length, 15) : std::string(); }},
      {"solution segments INTEGER",
       [](const RunRow& r) { return r.path_states ? std::to_string(r.path_states - 1) : std::string(); }},
      {"solution difference REAL",
       [](const RunRow& r) { return r.path_states ? fmt(r.goal_distance, 15) : std::string(); }},
      {"approximate solution BOOLEAN",
       [&](const RunRow& r) { return r.path_states ? flag(r.status != "exact") : std::string(); }},
      {"correct solution BOOLEAN", [&](const RunRow& r) { return r.path_states ? flag(r.solved()) : std::string(); }},
  };
  // OMPL keeps run properties in a sorted map; readers only rely on names and values agreeing.
  std::sort(fields.begin(), fields.end(), [](const Field& a, const Field& b) { return a.first < b.first; });

  const engine::Problem& p = *e.problem;
  std::ostringstream s;
  s << "OMPL version 1.5.2\n";  // the log format written here is OMPL 1.5's
  s << "Experiment " << noSpaces(p.name.empty() ? e.scenario : p.name) << "\n";
  // Experiment properties are "name TYPE = value"; the reader drops spaces in names.
  double range = 0.0, goal_bias = 0.0;
  for (const auto& planner_runs : runs)
    if (!planner_runs.empty()) range = planner_runs.front()->range, goal_bias = planner_runs.front()->goal_bias;
  s << "5 experiment properties\n";
  s << "scenario STRING = " << e.scenario << "\n";
  // The reader adds them as columns of its experiments table: names must be valid SQL column names.
  s << "robot_count INTEGER = " << p.robots.size() << "\n";
  s << "dof INTEGER = " << p.space.dof() << "\n";
  s << "extension_range REAL = " << fmt(range) << "\n";
  s << "goal_bias REAL = " << fmt(goal_bias) << "\n";
  s << "Running on " << hostName() << "\n";
  s << "Starting at " << localTime(started) << "\n";
  s << "<<<|\n" << setupInfo(e, o, note) << "|>>>\n";
  s << "<<<|\n" << cpuInfo() << "|>>>\n";
  s << o.seed << " is the random seed\n";
  s << fmt(e.time_limit_s) << " seconds per run\n";
  s << "0 MB per run\n";  // fibtree sets no memory limit
  s << e.runs << " runs per planner\n";
  s << fmt(duration_s) << " seconds spent to collect the data\n";
  s << "1 enum type\nstatus";
  for (const char* name : kStatusNames) s << "|" << name;
  s << "\n";
  s << e.planners.size() << " planners\n";
  for (std::size_t c = 0; c < e.planners.size(); ++c) {
    s << e.planners[c].log_name << "\n";
    s << "0 common properties\n";
    s << fields.size() << " properties for each run\n";
    for (const auto& f : fields) s << f.first << "\n";
    s << runs[c].size() << " runs\n";
    for (const RunRow* r : runs[c]) {
      for (const auto& f : fields) s << f.second(*r) << "; ";
      s << "\n";
    }
    s << ".\n";
  }
  std::ofstream out(path);
  if (!out) throw OutputError(path + ": cannot write the benchmark log");
  out << s.str();
  if (!out.flush()) throw OutputError(path + ": cannot write the benchmark log");
}

// ---- progress on stderr --------------------------------------------------------------------------

/// On a terminal: one line, redrawn in place (a ticker keeps the elapsed time moving during long
/// runs). Otherwise (logs, CI): a plain line at most every few seconds and at the end.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(enabled && isatty(STDERR_FILENO)) {
    if (tty_)
      ticker_ = std::jthread([this](std::stop_token stop) {
        std::unique_lock lock(mutex_);
        while (!stop.stop_requested()) {
          wake_.wait_for(lock, stop, std::chrono::milliseconds(250), [] { return false; });
          if (active_) drawLine(true);
        }
      });
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() {
    ticker_ = {};  // joins before the members it reads go away
  }

  void beginScenario(const std::string& scenario, std::size_t total) {
    if (!enabled_) return;
    std::unique_lock lock(mutex_);
    scenario_ = scenario;
    total_ = total;
    done_ = solved_ = 0;
    start_ = last_plain_ = Clock::now();
    last_draw_ = {};  // draw the first line at once
    active_ = true;
    if (!tty_) std::fprintf(stderr, "bench: %s: %zu runs\n", scenario.c_str(), total);
  }

  void running(const std::string& planner, int run, int runs) {
    if (!enabled_) return;
    std::unique_lock lock(mutex_);
    planner_ = planner;
    run_ = run;
    runs_ = runs;
    if (tty_) drawLine(false);
  }

  void finished(bool solved) {
    if (!enabled_) return;
    std::unique_lock lock(mutex_);
    ++done_;
    if (solved) ++solved_;
    if (tty_) {
      drawLine(false);
    } else if (secondsSince(last_plain_) >= 5.0 && done_ < total_) {
      std::fprintf(stderr, "bench: %s\n", text().c_str());
      last_plain_ = Clock::now();
    }
  }

  void endScenario() {
    if (!enabled_) return;
    std::unique_lock lock(mutex_);
    active_ = false;
    std::fprintf(stderr, "%sbench: %s: %zu runs, %zu solved, %.1f s\n", tty_ ? "\r\033[K" : "", scenario_.c_str(), done_,
                 solved_, secondsSince(start_));
  }

 private:
  std::string text() const {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s  %s  run %d/%d  solved %zu/%zu  %.1f s", scenario_.c_str(), planner_.c_str(),
                  run_, runs_, solved_, done_, secondsSince(start_));
    return buf;
  }
  /// Fast runs finish thousands of times a second: redraw at most every 100 ms unless forced.
  void drawLine(bool force) {
    if (!force && secondsSince(last_draw_) < 0.1) return;
    last_draw_ = Clock::now();
    constexpr int kWidth = 24;
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : 0;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r\033[K[%s] %s", bar.c_str(), text().c_str());
    std::fflush(stderr);
  }

  const bool enabled_, tty_;
  mutable std::mutex mutex_;
  std::condition_variable_any wake_;
  std::string scenario_, planner_;
  int run_ = 0, runs_ = 0;
  std::size_t total_ = 0, done_ = 0, solved_ = 0;
  bool active_ = false;
  Clock::time_point start_ = Clock::now(), last_plain_ = Clock::now(), last_draw_ = Clock::now();
  std::jthread ticker_;  // last: destroyed (stopped and joined) first
};

int badInput(const std::string& message) {
  std::cerr << "fibtree: bench: " << message << "\n";
  return kExitBadInput;
}

/// What the output says about the limits and the slice.
std::string limitsNote(const BenchOptions& o, std::size_t jobs, std::size_t mine) {
  std::ostringstream s;
  if (o.time_scale != 1.0)
    s << "Time limits scaled by " << fmt(o.time_scale, 6) << " (every limit, dRRT roadmap times alike): a "
      << "600 s limit of the campaign is " << fmt(600.0 * o.time_scale, 4) << " s here.\n";
  if (o.campaign_runs && !o.campaigns.empty())
    s << "Campaign run counts replaced by " << *o.campaign_runs << " runs per planner (--runs).\n";
  if (o.shard_count > 1)
    s << "Shard " << o.shard_index << "/" << o.shard_count << ": " << mine << " of " << jobs
      << " runs (the rounds, one run of every planner each, whose index is " << (o.shard_index - 1) << " modulo "
      << o.shard_count << ").\n";
  return s.str();
}

/// Time a child may take before it is killed: the limit, then its re-check and start-up.
double watchdogFor(double time_limit_s) { return 2.0 * time_limit_s + 120.0; }

// The run a viewer shows for a planner: solved with the shortest path, else nearest the goal.
bool betterRun(const RunRow& a, const RunRow& b) {
  if (a.solved() != b.solved()) return a.solved();
  if ((a.path_states == 0) != (b.path_states == 0)) return a.path_states != 0;
  return a.solved() ? a.path_length < b.path_length : a.goal_distance < b.goal_distance;
}

/// --view: one 3-D page per planner of the entry from its best run's result file; the result
/// files (one per run, written by the runs' child processes) are removed afterwards.
void writeBestViews(const Entry& e, const std::vector<std::vector<const RunRow*>>& by_planner,
                    const std::filesystem::path& out_dir, const std::function<std::string(std::size_t)>& json_of) {
  for (std::size_t c = 0; c < e.planners.size(); ++c) {
    const RunRow* best = nullptr;
    for (const RunRow* r : by_planner[c])
      if (!best || betterRun(*r, *best)) best = r;
    if (best && best->path_states > 0) {
      std::ifstream in(json_of(best->job));
      if (in) {
        const nlohmann::json result = nlohmann::json::parse(in);
        std::string name = e.planners[c].log_name.substr(std::string("geometric_").size());
        std::replace(name.begin(), name.end(), ':', '_');
        ViewOptions view;
        view.result_file = "best run of " + e.planners[c].label;
        writeViewPage(*e.problem, result, view, (out_dir / (e.key + "-" + name + "-view.html")).string());
      }
    }
    std::error_code ec;
    for (const RunRow* r : by_planner[c]) std::filesystem::remove(json_of(r->job), ec);
  }
}

}  // namespace

bool parseShard(const std::string& text, BenchOptions& options, std::string& error) {
  const auto slash = text.find('/');
  int i = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    try {
      std::size_t a = 0, b = 0;
      const std::string left = text.substr(0, slash), right = text.substr(slash + 1);
      i = std::stoi(left, &a);
      n = std::stoi(right, &b);
      ok = a == left.size() && b == right.size();
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || n < 1 || i < 1 || i > n) {
    error = "--shard: '" + text + "' is not I/N with 1 <= I <= N (e.g. 2/4: the second of four slices)";
    return false;
  }
  options.shard_index = i;
  options.shard_count = n;
  return true;
}

int runBench(const BenchOptions& options) {
  if (options.scenarios.empty() && options.campaigns.empty()) return badInput("no scenario or campaign given");
  if (options.planners.empty()) return badInput("no planner given");
  if (options.runs < 1) return badInput("--runs must be at least 1");
  if (!(options.time_limit_s >= 0.0) || !std::isfinite(options.time_limit_s))
    return badInput("--time-limit must be a non-negative number");
  if (!(options.time_scale > 0.0) || !std::isfinite(options.time_scale))
    return badInput("--time-scale: must be a finite number > 0 (0.01 runs every limit at 1 %)");
  if (options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count)
    return badInput("--shard: " + std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count) +
                    " is not I/N with 1 <= I <= N");
  if (options.threads.empty()) return badInput("no thread count given");
  for (int t : options.threads)
    if (t < 1) return badInput("--threads: " + std::to_string(t) + " is not a positive integer");
  const bool several_threads = options.threads.size() > 1;

  // Every planner and scenario is checked before anything runs: a typo in the last one should not cost hours.
  std::vector<Entry> entries;
  std::map<std::string, std::shared_ptr<const engine::Problem>> loaded;  // by file: each loaded once
  std::set<std::string> keys;
  auto load = [&](const std::string& file, const std::string& data_dir) {
    auto& slot = loaded[file];
    if (!slot) {
      scenarios::LoadOptions lo;
      lo.data_dir = data_dir;
      slot = std::make_shared<const engine::Problem>(scenarios::loadFile(file, lo));
    }
    return slot;
  };
  auto uniqueKey = [&](const std::string& stem) {
    std::string key = stem;
    for (int n = 2; keys.count(key); ++n) key = stem + "-" + std::to_string(n);
    keys.insert(key);
    return key;
  };
  try {
    std::vector<PlannerChoice> cli_planners;
    for (int t : options.threads)
      for (const auto& name : options.planners) cli_planners.push_back(parsePlannerChoice(name, t, several_threads, options.time_scale));
    for (const auto& name : options.scenarios) {
      const std::string file = scenarios::resolve(name);
      Entry e;
      e.scenario = uniqueKey(std::filesystem::path(file).stem().string());
      e.key = e.group = e.scenario;
      e.problem = load(file, options.data_dir);
      e.planners = cli_planners;
      e.runs = options.runs;
      e.time_limit_s = options.time_limit_s * options.time_scale;
      e.scenario_settings = !options.planner_defaults;
      entries.push_back(std::move(e));
    }
    for (const auto& file : options.campaigns) {
      const Campaign c = readCampaign(file, options.data_dir);
      for (const CampaignEntry& ce : c.entries) {
        Entry e;
        e.source = file;
        e.scenario = std::filesystem::path(ce.scenario_file).stem().string();
        e.key = uniqueKey(c.name + "-" + ce.key);
        e.group = c.name + " / " + ce.name;
        e.problem = load(ce.scenario_file, options.data_dir);
        for (int t : options.threads)
          for (const auto& p : ce.planners) {
            PlannerChoice choice = parsePlannerChoice(p.fibtree, t, several_threads, options.time_scale);
            choice.label = p.authors + " -> " + choice.label;
            e.planners.push_back(std::move(choice));
          }
        e.runs = options.campaign_runs.value_or(ce.runs);
        e.time_limit_s = ce.time_limit_s * options.time_scale;
        e.scenario_settings = !options.planner_defaults;
        entries.push_back(std::move(e));
      }
    }
  } catch (const std::invalid_argument& e) {
    return badInput(e.what());
  }

  // The run list: per entry, run k of every planner before run k + 1 of any (drift in machine load
  // then hits all alike). Seeds depend on the run only, so any slicing gives the same runs. Shards
  // are dealt whole rounds (one entry's run k of every planner), so each shard runs every planner
  // alike: dealing single runs would give all of one planner to one shard whenever the shard
  // count divides the planner count.
  std::vector<Job> jobs;
  std::vector<std::size_t> mine;
  std::size_t round = 0;
  for (std::size_t e = 0; e < entries.size(); ++e)
    for (int k = 0; k < entries[e].runs; ++k, ++round)
      for (std::size_t p = 0; p < entries[e].planners.size(); ++p) {
        if (static_cast<int>(round % static_cast<std::size_t>(options.shard_count)) == options.shard_index - 1)
          mine.push_back(jobs.size());
        jobs.push_back({e, p, k, options.seed + static_cast<std::uint64_t>(k)});
      }

  // A zero-time probe per scenario and planner (in a child, like every run): bad input, such as a
  // dRRT on a tree that is not a decomposition, ends the campaign before it starts.
  for (const Entry& e : entries)
    for (const PlannerChoice& p : e.planners) {
      const RunRow probe = runIsolated(e, p, Job{0, 0, 0, options.seed}, 0.0, false, nullptr, watchdogFor(0.0));
      if (probe.outcome == "invalid-input")
        return badInput((e.source.empty() ? e.problem->source : e.source + ": " + e.key) + ": planner " + p.name + ": " +
                        probe.message);
    }

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw OutputError(options.out_dir + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path out_dir(options.out_dir);
  const std::string csv_path = (out_dir / "runs.csv").string();
  std::ofstream csv(csv_path);
  if (!csv) throw OutputError(csv_path + ": cannot write the run table");
  writeRunHeader(csv);
  const std::string note = limitsNote(options, jobs.size(), mine.size());
  auto json_of = [&](std::size_t job) { return (out_dir / (".run-" + std::to_string(job) + ".json")).string(); };

  std::vector<RunRow> rows;
  rows.reserve(mine.size());
  Progress progress(options.progress);
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const Entry& entry = entries[e];
    std::vector<std::size_t> todo;
    for (std::size_t j : mine)
      if (jobs[j].entry == e) todo.push_back(j);
    if (todo.empty()) continue;
    const auto started = std::chrono::system_clock::now();
    const auto t0 = Clock::now();
    progress.beginScenario(entry.key, todo.size());
    std::vector<std::vector<const RunRow*>> by_planner(entry.planners.size());
    const std::size_t first_row = rows.size();
    for (std::size_t j : todo) {
      const Job& job = jobs[j];
      const PlannerChoice& planner = entry.planners[job.planner];
      progress.running(planner.label, job.run + 1, entry.runs);
      RunRow row = runIsolated(entry, planner, job, entry.time_limit_s, true, options.before_run,
                               watchdogFor(entry.time_limit_s), options.view ? json_of(j) : std::string());
      row.job = j;
      row.jobs = jobs.size();
      writeRun(csv, row);
      csv.flush();
      progress.finished(row.solved());
      rows.push_back(std::move(row));
    }
    for (std::size_t r = first_row; r < rows.size(); ++r) by_planner[jobs[rows[r].job].planner].push_back(&rows[r]);
    progress.endScenario();
    if (!csv) throw OutputError(csv_path + ": cannot write the run table");
    writeOmplLog(entry, options, note, by_planner, started, secondsSince(t0), (out_dir / (entry.key + ".log")).string());
    if (options.view) writeBestViews(entry, by_planner, out_dir, json_of);
  }
  writeSummary(rows, note, options.out_dir);
  std::printf("\n%s%s", note.c_str(), summaryTable(rows).c_str());
  std::printf("(solved = exact status and a path the re-check accepts; 95%% Wilson intervals; medians over all runs, "
              "failures as +inf; written to %s)\n", options.out_dir.c_str());
  std::fflush(stdout);
  return 0;
}

int runGraph(const GraphOptions& options) {
  if (options.inputs.empty()) return badInput("graph: no run table given");
  std::vector<std::vector<RunRow>> parts;
  std::vector<std::string> sources;
  try {
    for (const auto& input : options.inputs) {
      const std::filesystem::path p(input);
      const std::string file = std::filesystem::is_directory(p) ? (p / "runs.csv").string() : input;
      parts.push_back(readRuns(file));
      sources.push_back(file);
    }
  } catch (const std::runtime_error& e) {
    std::cerr << "fibtree: graph: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<RunRow> rows;
  try {
    rows = mergeRuns(std::move(parts), sources);
  } catch (const std::runtime_error& e) {
    std::cerr << "fibtree: graph: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::size_t expected = 0;
  for (const RunRow& r : rows) expected = std::max(expected, r.jobs);
  std::string note;
  if (expected != rows.size())
    note = "Incomplete: " + std::to_string(rows.size()) + " of " + std::to_string(expected) +
           " runs (a shard missing or unfinished?).\n";
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw OutputError(options.out_dir + ": cannot create the output folder: " + ec.message());
  const std::string csv_path = (std::filesystem::path(options.out_dir) / "runs.csv").string();
  std::ofstream csv(csv_path);
  writeRunHeader(csv);
  for (const RunRow& r : rows) writeRun(csv, r);
  if (!csv.flush()) throw OutputError(csv_path + ": cannot write the run table");
  writeSummary(rows, note, options.out_dir);
  if (!note.empty()) std::cerr << "fibtree: graph: " << note;
  std::printf("%s%s", note.c_str(), summaryTable(rows).c_str());
  return 0;
}

}  // namespace fibtree::cli
