#include "campaign.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "fibtree/scenarios/loader.hpp"

namespace fibtree::cli {
namespace {

namespace fs = std::filesystem;
using scenarios::ScenarioError;

// Where a data-relative file name lives: data_dir, else the first folder above `from` holding it.
std::string findDataFile(const std::string& name, const fs::path& from, const std::string& data_dir) {
  if (fs::path(name).is_absolute()) return fs::exists(name) ? name : std::string();
  if (!data_dir.empty()) {
    const fs::path p = fs::path(data_dir) / name;
    return fs::exists(p) ? p.string() : std::string();
  }
  for (fs::path dir = fs::absolute(from); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / name)) return (dir / name).lexically_normal().string();
    if (dir == dir.root_path()) break;
  }
  return {};
}

}  // namespace

std::string fibtreePlannerFor(const std::string& name) {
  // The paper's structural baselines were OMPL's own planners with their defaults.
  if (name == "RRT") return "ompl-rrt";
  if (name == "EST") return "ompl-est";
  if (name == "LBTRRT") return "ompl-lbtrrt";
  if (name == "FMT") return "ompl-fmt";
  // The tree comes from the scenario file the entry names (_Decomposition, _Prioritization, ...).
  if (name == "FibrationRrt" || name == "FibrationRrt-Decomposition" || name == "FibrationRrt-Prioritization")
    return "fibration-rrt";
  if (name == "QRRT") return "ompl-qrrt";
  if (name == "DiscreteRRT") return "drrt:1";  // the authors' default roadmap time
  const std::string drrt = "DiscreteRRT-";
  if (name.rfind(drrt, 0) == 0) {
    const std::string t = name.substr(drrt.size());
    std::size_t used = 0;
    double seconds = 0.0;
    try {
      seconds = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || !(seconds > 0.0) || !std::isfinite(seconds))
      throw std::invalid_argument("'" + name + "': the roadmap time after 'DiscreteRRT-' must be a number of seconds > 0");
    return "drrt:" + t;
  }
  if (name == "RRTtask") return "task-rrt";  // the fair mode (spec A.8.2); --task-rrt-mode authors for the original
  throw std::invalid_argument("unknown planner '" + name +
                              "' (known: RRT, EST, LBTRRT, FMT, FibrationRrt, FibrationRrt-Decomposition, "
                              "FibrationRrt-Prioritization, QRRT, DiscreteRRT-<seconds>, RRTtask)");
}

Campaign readCampaign(const std::string& path, const std::string& data_dir) {
  if (!fs::is_regular_file(path)) throw ScenarioError(path, "(file)", "no such benchmark file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, "(file)", std::string("not valid YAML: ") + e.what());
  }
  Campaign c;
  c.file = path;
  if (!root.IsMap()) throw ScenarioError(path, "(file)", "expected a mapping with 'name' and 'scenarios'");
  try {
    c.name = root["name"] ? root["name"].as<std::string>() : fs::path(path).stem().string();
  } catch (const YAML::Exception&) {
    throw ScenarioError(path, "name", "expected a string");
  }
  const YAML::Node list = root["scenarios"];
  if (!list || !list.IsMap() || list.size() == 0)
    throw ScenarioError(path, "scenarios", "expected a mapping of one or more scenario entries");
  for (const auto& item : list) {
    CampaignEntry e;
    e.key = item.first.as<std::string>();
    const std::string field = "scenarios." + e.key;
    const YAML::Node n = item.second;
    if (!n.IsMap()) throw ScenarioError(path, field, "expected a mapping (name, filename, run_count, timeout, planners)");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (k != "name" && k != "filename" && k != "run_count" && k != "timeout" && k != "planners")
        throw ScenarioError(path, field + "." + k, "unknown field (name, filename, run_count, timeout, planners)");
    }
    auto get = [&]<class T>(const char* key, T fallback) {
      if (!n[key]) return fallback;
      try {
        return n[key].as<T>();
      } catch (const YAML::Exception&) {
        throw ScenarioError(path, field + "." + key, "has the wrong type");
      }
    };
    e.name = get.operator()<std::string>("name", e.key);
    const std::string filename = get.operator()<std::string>("filename", "");
    if (filename.empty()) throw ScenarioError(path, field + ".filename", "missing");
    e.scenario_file = findDataFile(filename, fs::path(path).parent_path(), data_dir);
    if (e.scenario_file.empty())
      throw ScenarioError(path, field + ".filename",
                          "'" + filename + "' not found (" +
                              (data_dir.empty() ? std::string("in any folder above the benchmark file") : "in " + data_dir) + ")");
    e.runs = get.operator()<int>("run_count", 1);
    if (e.runs < 1) throw ScenarioError(path, field + ".run_count", "must be >= 1");
    e.time_limit_s = get.operator()<double>("timeout", 0.01);
    if (!(e.time_limit_s > 0.0) || !std::isfinite(e.time_limit_s))
      throw ScenarioError(path, field + ".timeout", "must be a finite number of seconds > 0");
    const YAML::Node planners = n["planners"];
    if (!planners || !planners.IsSequence() || planners.size() == 0)
      throw ScenarioError(path, field + ".planners", "expected a list of one or more planner names");
    for (std::size_t i = 0; i < planners.size(); ++i) {
      const std::string pf = field + ".planners[" + std::to_string(i) + "]";
      std::string name;
      try {
        name = planners[i].as<std::string>();
      } catch (const YAML::Exception&) {
        throw ScenarioError(path, pf, "expected a planner name");
      }
      try {
        e.planners.push_back({name, fibtreePlannerFor(name)});
      } catch (const std::invalid_argument& why) {
        throw ScenarioError(path, pf, why.what());
      }
    }
    c.entries.push_back(std::move(e));
  }
  return c;
}

}  // namespace fibtree::cli
