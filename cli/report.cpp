#include "report.hpp"
#include "output_error.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace fibtree::cli {

nlohmann::json resultToJson(const engine::Problem& problem, const engine::Result& result, const RunInfo& info) {
  nlohmann::json j;
  j["planner"] = result.planner;
  j["scenario"] = info.scenario;
  j["seed"] = info.seed;
  j["threads"] = info.threads;
  j["solved"] = result.solved();
  j["status"] = engine::toString(result.status);
  j["time_s"] = result.time_s;
  j["iterations"] = result.iterations;
  j["vertices"] = result.vertices;
  j["collision_checks"] = result.collision_checks;
  j["tree_bytes"] = result.tree_bytes;
  j["goal_distance"] = result.goal_distance;
  j["range"] = result.range;
  j["goal_bias"] = result.goal_bias;
  j["goal_mode"] = engine::toString(result.goal_mode);
  j["selector"] = engine::toString(result.selector);
  j["section_search"] = result.section_search;
  j["margin_scale"] = result.margin_scale;
  if (!result.message.empty()) j["message"] = result.message;
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& r : problem.robots) robots.push_back({{"name", r.name}, {"type", r.model->typeName()}});
  j["robots"] = robots;
  nlohmann::json path = nlohmann::json::array();
  double length = 0.0;
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    path.push_back(problem.space.toConfig(result.path[i].data()));
    if (i) length += problem.space.distance(result.path[i - 1].data(), result.path[i].data());
  }
  j["path"] = path;
  j["path_length"] = length;
  // Before shortcutting (equal to path_length when nothing was shortened), and its time.
  j["raw_path_length"] = result.raw_path.empty() ? length : result.raw_path_length;
  j["simplify_time_s"] = result.simplify_time_s;
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : result.nodes)
    nodes.push_back({{"dimension", n.dimension}, {"vertices", n.vertices}, {"iterations", n.iterations},
                     {"first_solution_s", n.first_solution_s}});
  j["nodes"] = nodes;
  return j;
}

void writeJson(const nlohmann::json& json, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw OutputError(path + ": cannot write the result file");
  out << json.dump(2) << "\n";
}

}  // namespace fibtree::cli
