#pragma once
// The result file of `fibtree solve` and the path reader `fibtree check` uses.
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "fibtree/engine/planner.hpp"

namespace fibtree::cli {

struct RunInfo {
  std::string scenario;
  std::uint64_t seed = 0;
  int threads = 1;
  std::string tree;  ///< the --tree choice (fibration-rrt), so a viewer can rebuild the nodes
};

/// The result as JSON: planner, scenario, seed, threads, solved, status, time_s, iterations,
/// vertices, collision_checks, path (root configurations, in the scenario's start order), ...
nlohmann::json resultToJson(const engine::Problem& problem, const engine::Result& result, const RunInfo& info);
void writeJson(const nlohmann::json& json, const std::string& path);

}  // namespace fibtree::cli

namespace fibtree::cli {

/// Bad input found by the CLI itself (result files, options). what() reads "FILE: FIELD: message".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Result::search_trees as JSON: per node its name, total_vertices, stride, the kept states as
/// node configurations and their parents. `tree` is the --tree choice the solve used.
nlohmann::json searchTreesToJson(const engine::Problem& problem, const engine::Result& result, const std::string& tree);
/// Reads a result file as JSON; throws InputError when it cannot be opened or parsed.
nlohmann::json readResultFile(const std::string& path);
/// The result's `path` as root states; throws InputError naming `file` and the entry that does
/// not fit the problem (not numbers, wrong size).
std::vector<std::vector<double>> resultPath(const nlohmann::json& result, const engine::Problem& problem,
                                            const std::string& file);
/// Throws InputError when the result was made for another scenario: its `scenario_name` (or,
/// in older files, `scenario`) or its robots differ from the problem's.
void requireSameScenario(const nlohmann::json& result, const engine::Problem& problem, const std::string& file);
/// `count` states along `path`, evenly spaced in path length (the space's metric); the start
/// alone when the path has fewer than two states.
std::vector<std::vector<double>> evenlySpacedStates(const engine::Problem& problem,
                                                    const std::vector<std::vector<double>>& path, int count);

}  // namespace fibtree::cli
