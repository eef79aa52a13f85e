#pragma once
// `fibtree bench`: runs planners on scenarios (or the authors' benchmark files), each run in a child
// process, and writes runs.csv, summary.txt, an OMPL benchmark log per scenario entry and a success
// graph per group; prints the summary table. `fibtree graph` merges the runs.csv of several shards
// into the same summary and graphs.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fibtree::cli {

/// Which run is about to start (handed to BenchOptions::before_run).
struct BenchRun {
  std::string group, scenario, planner;
  int run = 0;
  std::uint64_t seed = 0;
};

struct BenchOptions {
  std::vector<std::string> scenarios;  ///< built-in names or files
  std::vector<std::string> planners = {"fibration-rrt", "rrt", "ompl-rrt"};
  int runs = 10;
  double time_limit_s = 10.0;
  std::vector<int> threads = {1};
  std::uint64_t seed = 1;  ///< run k uses seed + k
  std::string out_dir = "bench-results";
  std::string data_dir;
  bool progress = true;

  /// The authors' benchmark files (run after `scenarios`, each with its own planners and limits).
  std::vector<std::string> campaigns;
  /// Every time limit (and dRRT's roadmap times) multiplied by this, for a quick pass; said in the output.
  double time_scale = 1.0;
  /// When set, replaces every campaign entry's run_count (`--runs` given with `--campaign`).
  std::optional<int> campaign_runs;
  /// This process runs the runs whose index in the whole run list is shard_index - 1 modulo shard_count.
  int shard_index = 1, shard_count = 1;
  /// Called in each run's child process before the planner starts (instrumentation, tests).
  std::function<void(const BenchRun&)> before_run;
  bool view = false;  ///< also write DIR/<scenario>-<planner>-view.html: each planner's best run in 3-D
};

/// Parses "I/N" (1 <= I <= N) into the options; false with `error` set otherwise.
bool parseShard(const std::string& text, BenchOptions& options, std::string& error);

/// Returns the process exit code (0 ok, 2 bad input).
int runBench(const BenchOptions& options);

struct GraphOptions {
  std::vector<std::string> inputs;  ///< runs.csv files, or folders holding one
  std::string out_dir = "bench-merged";
};

/// Merges the shards' runs into runs.csv, summary.txt and success graphs in out_dir (exit code).
int runGraph(const GraphOptions& options);

}  // namespace fibtree::cli
