#pragma once
// The authors' benchmark files (FibrationTrees data/benchmarks/**), read unchanged:
//   name: 01_MultiDisks
//   scenarios:
//     Scenario1: {name: MultiDisks, filename: scenarios/01_multirobots_easy/01_MultiDisks_None.yaml,
//                 run_count: 10, timeout: 600, planners: [RRT, EST, LBTRRT, FMT]}
//   ompl_benchmark_plotter: {options: [...]}      (ignored: fibtree draws its own graphs)
// with their planner names mapped to fibtree's.
#include <string>
#include <vector>

namespace fibtree::cli {

struct CampaignPlanner {
  std::string authors;  ///< as the file names it, e.g. "DiscreteRRT-5"
  std::string fibtree;  ///< fibtree's bench name, e.g. "drrt:5"
};

struct CampaignEntry {
  std::string key;            ///< e.g. "Scenario1"
  std::string name;           ///< e.g. "MultiDisks": entries of one name share a table and a graph
  std::string scenario_file;  ///< resolved path
  int runs = 1;               ///< run_count (the authors' default 1)
  double time_limit_s = 0.01; ///< timeout (the authors' default 0.01 s)
  std::vector<CampaignPlanner> planners;
};

struct Campaign {
  std::string file;
  std::string name;
  std::vector<CampaignEntry> entries;
};

/// The fibtree planner for one of the authors' names; throws std::invalid_argument with the reason
/// for a name fibtree does not run (unknown, or a planner fibtree does not have yet).
std::string fibtreePlannerFor(const std::string& authors_name);

/// Reads a benchmark file. Scenario `filename`s resolve against `data_dir` when given, else against
/// the first folder above the file that holds them (the authors' layout: data/benchmarks/<set>/x.yaml
/// names data/scenarios/...). Throws scenarios::ScenarioError naming the file and field.
Campaign readCampaign(const std::string& path, const std::string& data_dir = "");

}  // namespace fibtree::cli
