#pragma once
// The benchmark's run records: one row per run (runs.csv, also what a run's child process hands
// back), read back for merging shards, and the summary table and success graphs made from them.
// The same rows give the same summary, whichever shards they came from.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace fibtree::cli {

struct RunRow {
  std::size_t job = 0;        ///< position in the campaign's run list (orders every output)
  std::size_t jobs = 0;       ///< length of that list (so a merge can tell when shards are missing)
  std::string group;          ///< what one table and one success graph cover (campaign entry name)
  std::string scenario;       ///< scenario key (file stem)
  std::string planner;        ///< label, e.g. "ompl-qrrt (OMPL 1.5.2 QRRT, 2020)"
  int threads = 1;
  int run = 0;
  std::uint64_t seed = 0;
  double time_limit_s = 0.0;
  /// "solved" (exact and re-validated) or why not: timeout, approximate, cancelled, vertex-limit,
  /// memory-limit, roadmap-failure, invalid-path, invalid-input, exception, crash, killed.
  std::string outcome;
  std::string status;         ///< the planner's own status ("exact", "timeout", ...; "none" if it never returned)
  double time_s = 0.0;        ///< the planner's solve time (the run's end when it never returned)
  std::uint64_t iterations = 0, vertices = 0, collision_checks = 0;
  std::size_t path_states = 0;
  double path_length = 0.0, goal_distance = 0.0, range = 0.0, goal_bias = 0.0;
  double raw_path_length = 0.0;  ///< the planner's path before shortcutting (= path_length if not shortened)
  double simplify_time_s = 0.0;  ///< seconds spent shortcutting
  bool path_correct = false;  ///< the path passed the independent re-check
  std::string message;

  bool solved() const { return outcome == "solved"; }
};

/// CSV with a header line; fields with commas, quotes or newlines are quoted.
void writeRunHeader(std::ostream& out);
void writeRun(std::ostream& out, const RunRow& row);
/// Parses one record (a header line is refused); throws std::invalid_argument naming the column.
RunRow parseRun(const std::string& line);
/// Reads a runs.csv; throws std::runtime_error naming the file and line.
std::vector<RunRow> readRuns(const std::string& path);

/// Rows in job order; throws std::runtime_error when two rows claim one job (overlapping shards).
std::vector<RunRow> mergeRuns(std::vector<std::vector<RunRow>> parts, const std::vector<std::string>& sources);

/// Per group: solved/runs with a 95 % Wilson interval, median, quartiles, 90th percentile and
/// maximum over all runs (failures count as +inf), the medians of the raw and shortened path
/// lengths over the solved runs, and the failures by kind. Deterministic in the rows.
std::string summaryTable(const std::vector<RunRow>& rows);
/// summary.txt (the note first, then the table) and one <group>-success.svg per group in `dir`.
void writeSummary(const std::vector<RunRow>& rows, const std::string& note, const std::string& dir);

}  // namespace fibtree::cli
