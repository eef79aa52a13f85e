#pragma once
// The paper's success graph as a self-contained SVG: success % over log time, one step curve per
// planner with its 95 % Wilson band (final interval in the legend). Implemented in svg.cpp, next
// to the scene picture whose SVG helpers it shares.
#include <string>
#include <vector>

namespace fibtree::cli {

struct SuccessCurve {
  std::string label;               ///< legend entry, e.g. "fibration-rrt (2 threads)"
  std::vector<double> solve_times; ///< times of the solved runs only, seconds
  int runs = 0;                    ///< all runs, the denominator of the success rate
};

struct SuccessGraphOptions {
  std::string title;
  double min_time_s = 0.0;  ///< <= 0: a decade at or below the fastest solve (1 ms if none solved)
  double max_time_s = 10.0; ///< the time limit of the runs
};

/// success(t) = 100 x #{solved runs with time < t} / #runs. Throws std::runtime_error naming the
/// file when it cannot be written.
void writeSuccessGraph(const std::vector<SuccessCurve>& curves, const SuccessGraphOptions& options,
                       const std::string& path);

}  // namespace fibtree::cli
