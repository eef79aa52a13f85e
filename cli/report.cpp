#include "report.hpp"
#include "output_error.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fibtree/scenarios/loader.hpp"

namespace fibtree::cli {

nlohmann::json resultToJson(const engine::Problem& problem, const engine::Result& result, const RunInfo& info) {
  nlohmann::json j;
  j["planner"] = result.planner;
  j["scenario"] = info.scenario;
  j["scenario_name"] = problem.name;
  if (!info.tree.empty()) j["tree"] = info.tree;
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
  j["range_source"] = engine::toString(result.range_source);
  j["goal_bias_source"] = engine::toString(result.goal_bias_source);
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
  j["axes"] = problem.axisNames();  // one name per number of each path entry
  j["path_length"] = length;
  // Before shortcutting (equal to path_length when nothing was shortened), and its time.
  j["raw_path_length"] = result.raw_path.empty() ? length : result.raw_path_length;
  j["simplify_time_s"] = result.simplify_time_s;
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : result.nodes)
    nodes.push_back({{"name", n.name}, {"dimension", n.dimension}, {"vertices", n.vertices}, {"iterations", n.iterations},
                     {"first_solution_s", n.first_solution_s}, {"lift_attempts", n.lift_attempts},
                     {"lift_failures", n.lift_failures}});
  j["nodes"] = nodes;
  if (!result.search_trees.empty()) j["search_trees"] = searchTreesToJson(problem, result, info.tree);
  return j;
}

void writeJson(const nlohmann::json& json, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw OutputError(path + ": cannot write the result file");
  out << json.dump(2) << "\n";
}

nlohmann::json searchTreesToJson(const engine::Problem& problem, const engine::Result& result, const std::string& tree) {
  // Node states are written as the node's configurations, so a reader needs only the scenario
  // and the tree choice to place them (the root's for planners without a fibration tree).
  const auto choice = result.planner == "fibration-rrt" ? engine::parseTreeChoice(tree.empty() ? "scenario" : tree)
                                                         : engine::TreeChoice::None;
  const engine::FibrationTree fibration = engine::buildTree(problem, choice.value_or(engine::TreeChoice::Scenario));
  nlohmann::json out = nlohmann::json::array();
  for (const engine::SearchTree& t : result.search_trees) {
    const spaces::Space& space = fibration.node(t.node).space;
    nlohmann::json states = nlohmann::json::array();
    const std::size_t count = t.parents.size();
    for (std::size_t v = 0; v < count; ++v) states.push_back(space.toConfig(t.states.data() + v * t.state_size));
    out.push_back({{"node", t.node}, {"name", fibration.node(t.node).name}, {"total_vertices", t.total_vertices},
                   {"stride", t.stride}, {"states", states}, {"parents", t.parents}});
  }
  return out;
}

nlohmann::json readResultFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": (file): cannot open the result file");
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object()) throw InputError(path + ": (document): expected a JSON object (a result of fibtree solve)");
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": (document): not valid JSON: " + e.what());
  }
}

std::vector<std::vector<double>> resultPath(const nlohmann::json& j, const engine::Problem& problem,
                                            const std::string& file) {
  if (!j.is_object() || !j.contains("path") || !j["path"].is_array())
    throw InputError(file + ": path: missing or not a list of configurations");
  std::vector<std::vector<double>> states;
  for (std::size_t i = 0; i < j["path"].size(); ++i) {
    const auto& c = j["path"][i];
    const std::string field = "path[" + std::to_string(i) + "]";
    if (!c.is_array()) throw InputError(file + ": " + field + ": expected a list of numbers");
    std::vector<double> config;
    for (const auto& v : c) {
      if (!v.is_number()) throw InputError(file + ": " + field + ": expected a list of numbers");
      config.push_back(v.get<double>());
    }
    if (static_cast<int>(config.size()) != problem.space.dof())
      throw InputError(file + ": " + field + ": has " + std::to_string(config.size()) + " values, the scenario has " +
                       std::to_string(problem.space.dof()) + " DoF");
    states.push_back(problem.space.fromConfig(config));
  }
  return states;
}

namespace {

// True when a result's `scenario` entry (the name or file given to solve) denotes the problem's file.
bool namesProblemFile(const std::string& scenario, const engine::Problem& problem) {
  try {
    std::error_code ec;
    return std::filesystem::equivalent(scenarios::resolve(scenario), problem.source, ec) && !ec;
  } catch (const scenarios::ScenarioError&) {
    return false;
  }
}

}  // namespace

void requireSameScenario(const nlohmann::json& j, const engine::Problem& problem, const std::string& file) {
  if (j.contains("scenario_name")) {
    if (!j["scenario_name"].is_string() || j["scenario_name"].get<std::string>() != problem.name)
      throw InputError(file + ": scenario_name: the result is for '" +
                       (j["scenario_name"].is_string() ? j["scenario_name"].get<std::string>() : j["scenario_name"].dump()) +
                       "', not for " + problem.source + " ('" + problem.name + "')");
  } else if (j.contains("scenario")) {
    const auto& s = j["scenario"];
    if (!s.is_string() || (s.get<std::string>() != problem.name && !namesProblemFile(s.get<std::string>(), problem)))
      throw InputError(file + ": scenario: the result is for " + (s.is_string() ? s.get<std::string>() : s.dump()) +
                       ", not for " + problem.source);
  }
  if (j.contains("robots")) {
    const auto& robots = j["robots"];
    bool same = robots.is_array() && robots.size() == problem.robots.size();
    for (std::size_t r = 0; same && r < robots.size(); ++r)
      same = robots[r].is_object() && robots[r].contains("name") && robots[r]["name"] == problem.robots[r].name;
    if (!same) throw InputError(file + ": robots: the result's robots are not the scenario's (" + problem.source + ")");
  }
}

std::vector<std::vector<double>> evenlySpacedStates(const engine::Problem& problem,
                                                    const std::vector<std::vector<double>>& path, int count) {
  std::vector<std::vector<double>> out;
  if (count < 1) return out;
  if (path.size() < 2) {
    out.assign(static_cast<std::size_t>(count), path.empty() ? problem.start : path.front());
    return out;
  }
  // Cumulative length along the path, so states are evenly spaced in motion, not in path entries.
  std::vector<double> at_state(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    at_state[i] = at_state[i - 1] + problem.space.distance(path[i - 1].data(), path[i].data());
  const double total = at_state.back();
  std::vector<double> q = path.front();
  std::size_t i = 1;
  for (int k = 0; k < count; ++k) {
    const double s = count == 1 ? 0.0 : total * k / (count - 1);
    while (i + 1 < path.size() && at_state[i] < s) ++i;
    const double span = at_state[i] - at_state[i - 1];
    const double t = span > 0 ? std::clamp((s - at_state[i - 1]) / span, 0.0, 1.0) : 1.0;
    problem.space.interpolate(path[i - 1].data(), path[i].data(), t, q.data());
    out.push_back(q);
  }
  return out;
}

}  // namespace fibtree::cli
