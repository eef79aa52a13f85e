// `fibtree bench`: the paper's benchmark protocol on fibtree's planners. Per scenario it writes the
// OMPL 1.5 benchmark log (what the paper's tooling reads: ompl_benchmark_statistics.py, Planner
// Arena, the success-graph plotter) and the success graph; every run is a row of runs.csv.
#include "bench.hpp"
#include "output_error.hpp"

#include <unistd.h>

#include <algorithm>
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
#include <cctype>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <stop_token>
#include <thread>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "report.hpp"
#include "success_graph.hpp"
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

struct Config {
  engine::PlannerKind kind;
  engine::TreeChoice tree = engine::TreeChoice::Scenario;
  std::string planner;   ///< fibtree name, e.g. "rrt"
  int threads = 1;
  std::string log_name;  ///< OMPL planner name, e.g. "geometric_rrt-2t"
  std::string label;     ///< for the table and the graph's legend
  bool paper_defaults = false;  ///< "planner:tree:paper": the paper's search, no shortcutting
};

struct RunRecord {
  int run = 0;
  std::uint64_t seed = 0;
  engine::Status status = engine::Status::Timeout;
  double time_s = 0.0;
  std::uint64_t iterations = 0, vertices = 0, collision_checks = 0;
  std::size_t path_states = 0;  ///< 0: no path (neither exact nor approximate)
  double path_length = 0.0, goal_distance = 0.0;
  double raw_path_length = 0.0, simplify_time_s = 0.0;  ///< before shortcutting, and its time
  bool correct = false;  ///< the path re-validated from scratch
  double range = 0.0, goal_bias = 0.0;

  bool solved() const { return status == engine::Status::Exact; }
  double iterationsPerSecond() const { return time_s > 0 ? iterations / time_s : 0.0; }
  double checksPerSecond() const { return time_s > 0 ? collision_checks / time_s : 0.0; }
};

struct Scenario {
  std::string key;  ///< file stem: names the log, the graph and the CSV rows
  engine::Problem problem;
};

/// Re-checks a path like OMPL's PathGeometric::check(): validity of every segment. An approximate
/// path ends short of the goal by definition, so it is checked against its own end instead.
bool pathIsCorrect(const engine::Problem& problem, const engine::Result& result, double resolution) {
  if (result.path.empty()) return false;
  if (result.status == engine::Status::Exact) return engine::checkPath(problem, result.path, resolution).valid;
  engine::Problem own_end = problem;
  own_end.goal = result.path.back();
  own_end.goal_threshold = 0.0;
  return engine::checkPath(own_end, result.path, resolution).valid;
}

RunRecord record(const engine::Problem& problem, const engine::Result& r, int run, std::uint64_t seed, double resolution) {
  RunRecord rec;
  rec.run = run;
  rec.seed = seed;
  rec.status = r.status;
  rec.time_s = r.time_s;
  rec.iterations = r.iterations;
  rec.vertices = r.vertices;
  rec.collision_checks = r.collision_checks;
  rec.path_states = r.path.size();
  for (std::size_t i = 1; i < r.path.size(); ++i) rec.path_length += problem.space.distance(r.path[i - 1].data(), r.path[i].data());
  rec.raw_path_length = r.raw_path.empty() ? rec.path_length : r.raw_path_length;
  rec.simplify_time_s = r.simplify_time_s;
  rec.goal_distance = r.goal_distance;
  rec.correct = pathIsCorrect(problem, r, resolution);
  rec.range = r.range;
  rec.goal_bias = r.goal_bias;
  return rec;
}

// ---- the OMPL benchmark log --------------------------------------------------------------------

// OMPL's base::PlannerStatus values, in its order (the log stores the index), then fibtree's
// outcomes OMPL has no value for.
constexpr const char* kStatusNames[] = {"Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type",
                                        "Timeout",        "Approximate solution", "Exact solution", "Crash",
                                        "Abort",          "Vertex limit",  "Invalid input",
                                        "Memory limit",   "Internal error"};

int omplStatusIndex(engine::Status s) {
  switch (s) {
    case engine::Status::Exact: return 6;
    case engine::Status::Approximate: return 5;
    case engine::Status::Timeout: return 4;
    case engine::Status::Cancelled: return 8;
    case engine::Status::VertexLimit: return 9;
    case engine::Status::InvalidInput: return 10;
    case engine::Status::MemoryLimit: return 11;
    case engine::Status::InternalError: return 12;
  }
  return 0;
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

std::string setupInfo(const Scenario& sc, const BenchOptions& o) {
  const engine::Problem& p = sc.problem;
  std::ostringstream s;
  s << "fibtree benchmark of scenario " << sc.key << " (" << p.source << ")\n";
  s << "Robots:";
  for (const auto& r : p.robots) s << " " << r.name << " (" << r.model->typeName() << ")";
  s << "\nRoot space: " << p.space.describe() << "\n";
  s << "Start configuration:";
  for (double v : p.space.toConfig(p.start.data())) s << " " << fmt(v, 6);
  s << "\nGoal configuration:";
  for (double v : p.space.toConfig(p.goal.data())) s << " " << fmt(v, 6);
  s << "\nGoal threshold: " << fmt(p.goal_threshold) << "\n";
  s << "Planner settings: defaults for every planner (scenario planner_settings ignored), run k seeded "
    << o.seed << " + k\n";
  return s.str();
}

struct LogInput {
  const Scenario& scenario;
  const BenchOptions& options;
  const std::vector<Config>& configs;
  const std::vector<std::vector<RunRecord>>& runs;  ///< per config
  std::chrono::system_clock::time_point started;
  double duration_s = 0.0;
};

/// The text OMPL 1.5's Benchmark::saveResultsToStream produces: header, one enum, then per
/// planner its common properties, the run property names (sorted, "name TYPE") and one line per
/// run of "; "-terminated values, an empty value where a property does not apply, then ".".
void writeOmplLog(const LogInput& in, const std::string& path) {
  using Field = std::pair<std::string, std::function<std::string(const RunRecord&, const Config&)>>;
  auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
  std::vector<Field> fields = {
      {"time REAL", [](const RunRecord& r, const Config&) { return fmt(r.time_s, 15); }},
      {"solved BOOLEAN", [&](const RunRecord& r, const Config&) { return flag(r.solved()); }},
      {"status ENUM", [](const RunRecord& r, const Config&) { return std::to_string(omplStatusIndex(r.status)); }},
      {"iterations INTEGER", [](const RunRecord& r, const Config&) { return std::to_string(r.iterations); }},
      {"graph states INTEGER", [](const RunRecord& r, const Config&) { return std::to_string(r.vertices); }},
      {"collision checks INTEGER", [](const RunRecord& r, const Config&) { return std::to_string(r.collision_checks); }},
      {"seed INTEGER", [](const RunRecord& r, const Config&) { return std::to_string(r.seed); }},
      {"threads INTEGER", [](const RunRecord&, const Config& c) { return std::to_string(c.threads); }},
      // Like OMPL, path properties only for runs that have a path (exact or approximate).
      {"solution length REAL",
       [](const RunRecord& r, const Config&) { return r.path_states ? fmt(r.path_length, 15) : std::string(); }},
      {"solution segments INTEGER",
       [](const RunRecord& r, const Config&) { return r.path_states ? std::to_string(r.path_states - 1) : std::string(); }},
      {"solution difference REAL",
       [](const RunRecord& r, const Config&) { return r.path_states ? fmt(r.goal_distance, 15) : std::string(); }},
      {"approximate solution BOOLEAN",
       [&](const RunRecord& r, const Config&) { return r.path_states ? flag(!r.solved()) : std::string(); }},
      {"correct solution BOOLEAN",
       [&](const RunRecord& r, const Config&) { return r.path_states ? flag(r.correct) : std::string(); }},
  };
  // OMPL keeps run properties in a sorted map; readers only rely on names and values agreeing.
  std::sort(fields.begin(), fields.end(), [](const Field& a, const Field& b) { return a.first < b.first; });

  const engine::Problem& p = in.scenario.problem;
  std::ostringstream s;
  s << "OMPL version 1.5.2\n";  // the log format written here is OMPL 1.5's
  s << "Experiment " << noSpaces(p.name.empty() ? in.scenario.key : p.name) << "\n";
  // Experiment properties are "name TYPE = value"; the reader drops spaces in names.
  double range = 0.0, goal_bias = 0.0;
  for (const auto& runs : in.runs)
    if (!runs.empty()) range = runs.front().range, goal_bias = runs.front().goal_bias;
  s << "5 experiment properties\n";
  s << "scenario STRING = " << in.scenario.key << "\n";
  // The reader adds them as columns of its experiments table: names must be valid SQL column names.
  s << "robot_count INTEGER = " << p.robots.size() << "\n";
  s << "dof INTEGER = " << p.space.dof() << "\n";
  s << "extension_range REAL = " << fmt(range) << "\n";
  s << "goal_bias REAL = " << fmt(goal_bias) << "\n";
  s << "Running on " << hostName() << "\n";
  s << "Starting at " << localTime(in.started) << "\n";
  s << "<<<|\n" << setupInfo(in.scenario, in.options) << "|>>>\n";
  s << "<<<|\n" << cpuInfo() << "|>>>\n";
  s << in.options.seed << " is the random seed\n";
  s << fmt(in.options.time_limit_s) << " seconds per run\n";
  s << "0 MB per run\n";  // fibtree sets no memory limit
  s << in.options.runs << " runs per planner\n";
  s << fmt(in.duration_s) << " seconds spent to collect the data\n";
  s << "1 enum type\nstatus";
  for (const char* name : kStatusNames) s << "|" << name;
  s << "\n";
  s << in.configs.size() << " planners\n";
  for (std::size_t c = 0; c < in.configs.size(); ++c) {
    s << in.configs[c].log_name << "\n";
    s << "0 common properties\n";
    s << fields.size() << " properties for each run\n";
    for (const auto& f : fields) s << f.first << "\n";
    s << in.runs[c].size() << " runs\n";
    for (const auto& r : in.runs[c]) {
      for (const auto& f : fields) s << f.second(r, in.configs[c]) << "; ";
      s << "\n";
    }
    s << ".\n";
  }
  std::ofstream out(path);
  if (!out) throw OutputError(path + ": cannot write the benchmark log");
  out << s.str();
  if (!out.flush()) throw OutputError(path + ": cannot write the benchmark log");
}

// ---- runs.csv ------------------------------------------------------------------------------------

std::string csvField(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void writeCsvRow(std::ostream& out, const std::string& scenario, const Config& c, const RunRecord& r) {
  out << csvField(scenario) << "," << c.planner << "," << c.threads << "," << r.run << "," << r.seed << ","
      << (r.solved() ? 1 : 0) << "," << engine::toString(r.status) << "," << fmt(r.time_s) << "," << r.iterations << ","
      << r.vertices << "," << r.collision_checks << "," << (r.path_states ? fmt(r.path_length) : "") << ","
      << std::llround(r.iterationsPerSecond()) << "," << (r.path_states ? fmt(r.raw_path_length) : "") << ","
      << fmt(r.simplify_time_s) << "\n";
}

// ---- the summary table ---------------------------------------------------------------------------

/// Linear interpolation between order statistics (the common "type 7" quantile).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - i;
  return i + 1 < v.size() ? v[i] + frac * (v[i + 1] - v[i]) : v[i];
}

void printTable(const Scenario& sc, const BenchOptions& o, const std::vector<Config>& configs,
                const std::vector<std::vector<RunRecord>>& runs, double duration_s) {
  const engine::Problem& p = sc.problem;
  std::printf("\n%s (%s, %zu robots, %d DoF): %d runs per planner, %s s limit, %.3g s in all\n", sc.key.c_str(),
              p.name.c_str(), p.robots.size(), p.space.dof(), o.runs, fmt(o.time_limit_s).c_str(), duration_s);
  std::printf("  %-38s %7s %8s %9s %9s %9s %9s %9s %11s %10s %10s\n", "planner", "threads", "solved", "median s",
              "q1 s", "q3 s", "p90 s", "max s", "iter/s", "raw len", "length");
  for (std::size_t c = 0; c < configs.size(); ++c) {
    std::vector<double> times, ips, raw, shortened;
    for (const auto& r : runs[c]) {
      if (r.solved()) {
        times.push_back(r.time_s);
        raw.push_back(r.raw_path_length);
        shortened.push_back(r.path_length);
      }
      ips.push_back(r.iterationsPerSecond());
    }
    auto cell = [&](const std::vector<double>& v, double q) { return v.empty() ? std::string("-") : fmt(quantile(v, q), 4); };
    const std::string solved = std::to_string(times.size()) + "/" + std::to_string(runs[c].size());
    // Path lengths: medians over the solved runs, before and after shortcutting.
    std::printf("  %-38s %7d %8s %9s %9s %9s %9s %9s %11.0f %10s %10s\n", configs[c].planner.c_str(), configs[c].threads,
                solved.c_str(), cell(times, 0.5).c_str(), cell(times, 0.25).c_str(), cell(times, 0.75).c_str(),
                cell(times, 0.9).c_str(), cell(times, 1.0).c_str(), quantile(ips, 0.5), cell(raw, 0.5).c_str(),
                cell(shortened, 0.5).c_str());
  }
  std::fflush(stdout);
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

// The run a viewer shows for a planner: solved with the shortest path, else nearest the goal.
bool betterRun(const engine::Result& a, const engine::Result& b, const engine::Problem& problem) {
  auto length = [&](const engine::Result& r) {
    double sum = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i) sum += problem.space.distance(r.path[i - 1].data(), r.path[i].data());
    return sum;
  };
  if (a.solved() != b.solved()) return a.solved();
  if (a.path.empty() != b.path.empty()) return !a.path.empty();
  return a.solved() ? length(a) < length(b) : a.goal_distance < b.goal_distance;
}

void writeBestViews(const Scenario& sc, const std::vector<Config>& configs, const std::vector<engine::Result>& best,
                    const std::vector<std::uint64_t>& best_seed, const std::filesystem::path& out_dir) {
  for (std::size_t c = 0; c < configs.size(); ++c) {
    if (best[c].path.empty()) continue;
    std::string name = configs[c].log_name.substr(std::string("geometric_").size());
    std::replace(name.begin(), name.end(), ':', '_');
    const std::string file = (out_dir / (sc.key + "-" + name + "-view.html")).string();
    RunInfo info{sc.problem.source, best_seed[c], configs[c].threads, engine::toString(configs[c].tree)};
    ViewOptions view;
    view.result_file = "best run of " + configs[c].label;
    writeViewPage(sc.problem, resultToJson(sc.problem, best[c], info), view, file);
  }
}

}  // namespace

int runBench(const BenchOptions& options) {
  if (options.scenarios.empty()) return badInput("no scenario given");
  if (options.planners.empty()) return badInput("no planner given");
  if (options.runs < 1) return badInput("--runs must be at least 1");
  if (!(options.time_limit_s >= 0.0) || !std::isfinite(options.time_limit_s))
    return badInput("--time-limit must be a non-negative number");
  if (options.threads.empty()) return badInput("no thread count given");
  for (int t : options.threads)
    if (t < 1) return badInput("--threads: " + std::to_string(t) + " is not a positive integer");

  std::vector<Config> configs;
  for (int t : options.threads)
    for (const auto& name : options.planners) {
      // "planner[:tree[:paper]]", e.g. fibration-rrt:decomposition:paper; the tree only matters to
      // Fibration-RRT; "paper" runs the paper's search exactly (PlannerSettings::paper_defaults).
      const auto colon = name.find(':');
      const auto kind = engine::parsePlanner(name.substr(0, colon));
      if (!kind) return badInput("unknown planner '" + name + "'");
      auto tree = engine::TreeChoice::Scenario;
      bool paper = false;
      if (colon != std::string::npos) {
        std::string tree_name = name.substr(colon + 1);
        if (const auto second = tree_name.find(':'); second != std::string::npos) {
          if (tree_name.substr(second + 1) != "paper")
            return badInput("unknown mode in '" + name + "' (only 'paper' may follow the tree)");
          paper = true;
          tree_name.resize(second);
        }
        const auto parsed = engine::parseTreeChoice(tree_name);
        if (!parsed) return badInput("unknown tree in '" + name + "' (scenario, none, decomposition, prioritization)");
        tree = *parsed;
      }
      Config c{*kind, tree, name, t, "geometric_" + name, name, paper};
      if (options.threads.size() > 1) {
        const std::string n = std::to_string(t);
        c.log_name.append("-").append(n).append("t");
        c.label.append(" (").append(n).append(t == 1 ? " thread)" : " threads)");
      }
      configs.push_back(std::move(c));
    }

  // Load every scenario before running anything: a typo in the last one should not cost hours.
  std::vector<Scenario> scenarios;
  std::set<std::string> keys;
  scenarios::LoadOptions load;
  load.data_dir = options.data_dir;
  for (const auto& name : options.scenarios) {
    const std::string file = scenarios::resolve(name);
    std::string key = std::filesystem::path(file).stem().string();
    for (int n = 2; keys.count(key); ++n) key = std::filesystem::path(file).stem().string() + "-" + std::to_string(n);
    keys.insert(key);
    scenarios.push_back({key, scenarios::loadFile(file, load)});
  }

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw OutputError(options.out_dir + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path out_dir(options.out_dir);
  const std::string csv_path = (out_dir / "runs.csv").string();
  std::ofstream csv(csv_path);
  if (!csv) throw OutputError(csv_path + ": cannot write the run table");
  csv << "scenario,planner,threads,run,seed,solved,status,time_s,iterations,vertices,collision_checks,path_length,"
         "iterations_per_s,raw_path_length,simplify_time_s\n";

  Progress progress(options.progress);
  for (const Scenario& sc : scenarios) {
    const auto started = std::chrono::system_clock::now();
    const auto t0 = Clock::now();
    std::vector<std::vector<RunRecord>> runs(configs.size());
    std::vector<engine::Result> best(configs.size());
    std::vector<std::uint64_t> best_seed(configs.size(), 0);
    progress.beginScenario(sc.key, configs.size() * static_cast<std::size_t>(options.runs));
    // Run k of every configuration before run k + 1 of any: drift in machine load then hits all alike.
    for (int k = 0; k < options.runs; ++k) {
      for (std::size_t c = 0; c < configs.size(); ++c) {
        engine::PlannerSettings settings;
        settings.planner = configs[c].kind;
        settings.tree = configs[c].tree;
        settings.time_limit_s = options.time_limit_s;
        settings.seed = options.seed + static_cast<std::uint64_t>(k);
        settings.threads = configs[c].threads;
        settings.paper_defaults = configs[c].paper_defaults;
        settings.use_scenario_overrides = false;  // the paper's benchmarks use the planners' defaults
        progress.running(configs[c].label, k + 1, options.runs);
        const engine::Result result = engine::solve(sc.problem, settings);
        if (result.status == engine::Status::InvalidInput) {
          progress.endScenario();
          return badInput(sc.problem.source + ": " + result.message);
        }
        runs[c].push_back(record(sc.problem, result, k, settings.seed, settings.motion_resolution_fraction));
        if (options.view && (k == 0 || betterRun(result, best[c], sc.problem))) {
          best[c] = result;
          best_seed[c] = settings.seed;
        }
        writeCsvRow(csv, sc.key, configs[c], runs[c].back());
        progress.finished(result.solved());
      }
    }
    const double duration = secondsSince(t0);
    progress.endScenario();
    csv.flush();
    if (!csv) throw OutputError(csv_path + ": cannot write the run table");

    writeOmplLog({sc, options, configs, runs, started, duration}, (out_dir / (sc.key + ".log")).string());
    std::vector<SuccessCurve> curves;
    for (std::size_t c = 0; c < configs.size(); ++c) {
      SuccessCurve curve{configs[c].label, {}, static_cast<int>(runs[c].size())};
      for (const auto& r : runs[c])
        if (r.solved()) curve.solve_times.push_back(r.time_s);
      curves.push_back(std::move(curve));
    }
    SuccessGraphOptions graph;
    graph.title = sc.key + ": success over time (" + std::to_string(options.runs) + " runs per planner)";
    graph.max_time_s = options.time_limit_s;
    writeSuccessGraph(curves, graph, (out_dir / (sc.key + "-success.svg")).string());
    if (options.view) writeBestViews(sc, configs, best, best_seed, out_dir);
    printTable(sc, options, configs, runs, duration);
  }
  return 0;
}

}  // namespace fibtree::cli
