#pragma once
// The result file of `fibtree solve` and the path reader `fibtree check` uses.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "fibtree/engine/planner.hpp"

namespace fibtree::cli {

struct RunInfo {
  std::string scenario;
  std::uint64_t seed = 0;
  int threads = 1;
};

/// The result as JSON: planner, scenario, seed, threads, solved, status, time_s, iterations,
/// vertices, collision_checks, path (root configurations, in the scenario's start order), ...
nlohmann::json resultToJson(const engine::Problem& problem, const engine::Result& result, const RunInfo& info);
void writeJson(const nlohmann::json& json, const std::string& path);

}  // namespace fibtree::cli
