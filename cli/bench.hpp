#pragma once
// `fibtree bench`: runs planners on scenarios and writes an OMPL benchmark log, a CSV of runs
// and a success graph; prints a summary table.
#include <cstdint>
#include <string>
#include <vector>

namespace fibtree::cli {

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
  bool view = false;  ///< also write DIR/<scenario>-<planner>-view.html: each planner's best run in 3-D
};

/// Returns the process exit code (0 ok, 2 bad input).
int runBench(const BenchOptions& options);

}  // namespace fibtree::cli
