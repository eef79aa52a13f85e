// Fibration-RRT next to OMPL's RRT in OMPL's own benchmark tool (ompl::tools::Benchmark), on the
// SpaceInformation the bridge builds for one scenario. Writes OMPL's benchmark log, which
// ompl_benchmark_statistics turns into a database (Planner Arena reads it).
//
//   build/bin/fibtree_ompl_benchmark multi-disks --runs 10 --time-limit 10 --out multi-disks.log
#include <cstdio>
#include <memory>
#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/ompl_bridge.hpp"
#include "fibtree/engine/ompl_planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "perf_options.hpp"

using namespace fibtree;
namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: fibtree_ompl_benchmark SCENARIO [--runs N] [--time-limit S] [--threads N]\n"
               "                              [--tree scenario|none|decomposition|prioritization] [--out FILE]\n");
  return 2;
}

ob::ScopedState<> stateOf(const ob::SpaceInformationPtr& si, const std::vector<double>& q) {
  ob::ScopedState<> s(si);
  for (std::size_t i = 0; i < q.size(); ++i) s[static_cast<unsigned>(i)] = q[i];
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string scenario = argv[1];
  int runs = 10, threads = 1;
  double time_limit_s = 10;
  engine::TreeChoice tree = engine::TreeChoice::Decomposition;
  std::string out = scenario + ".log";
  const perf::Options options{{{"--runs", perf::intInto(runs)},
                               {"--threads", perf::intInto(threads)},
                               {"--time-limit", perf::doubleInto(time_limit_s)},
                               {"--tree", perf::treeInto(tree)},
                               {"--out", [&out](const char* v) { out = v; return *v != '\0'; }}},
                              {}};
  if (!perf::parseOptions(argc, argv, 2, options) || runs < 1 || threads < 1 || !(time_limit_s > 0)) return usage();
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);

  auto problem = std::make_shared<const engine::Problem>(scenarios::loadFile(scenarios::resolve(scenario)));
  auto motion = std::make_shared<collision::MotionValidator>(problem->makeChecker());
  const ob::SpaceInformationPtr si = engine::makeOmplSpaceInformation(*problem, motion, 1);
  og::SimpleSetup setup(si);
  setup.setStartAndGoalStates(stateOf(si, problem->start), stateOf(si, problem->goal),
                              problem->goal_threshold > 0 ? problem->goal_threshold : 1e-9);

  engine::PlannerSettings settings;
  settings.tree = tree;
  settings.threads = threads;
  auto fibration = std::make_shared<fibtree::ompl::FibrationRrtPlanner>(si, problem, settings);
  // One name per tree choice, so that logs of several trees merge into one database.
  std::string tree_name = engine::toString(tree);
  tree_name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(tree_name[0])));
  fibration->setName("FibrationRrt-" + tree_name);
  ::ompl::tools::Benchmark benchmark(setup, "fibtree " + scenario);
  benchmark.addPlanner(fibration);
  benchmark.addPlanner(std::make_shared<og::RRT>(si));
  // Run k uses seed k for Fibration-RRT (OMPL's RRT draws from the bridge's seeded samplers).
  int run = 0;
  benchmark.setPreRunEvent([&run](const ob::PlannerPtr& planner) {
    if (planner->params().hasParam("seed")) planner->params().setParam("seed", std::to_string(++run));
  });
  ::ompl::tools::Benchmark::Request request(time_limit_s, 4096.0, static_cast<unsigned>(runs), 0.05, true, true, false);
  benchmark.benchmark(request);
  benchmark.saveResultsToFile(out.c_str());

  std::printf("\n%-30s %8s %12s\n", "planner", "solved", "mean time s");
  for (const auto& p : benchmark.getRecordedExperimentData().planners) {
    int solved = 0;
    double time = 0;
    for (const auto& r : p.runs) {
      if (r.count("solved BOOLEAN") && r.at("solved BOOLEAN") == "1") ++solved;
      if (r.count("time REAL")) time += std::stod(r.at("time REAL"));
    }
    std::printf("%-30s %5d/%-2zu %12.3f\n", p.name.c_str(), solved, p.runs.size(), p.runs.empty() ? 0.0 : time / static_cast<double>(p.runs.size()));
  }
  std::printf("log: %s (ompl_benchmark_statistics %s)\n", out.c_str(), out.c_str());
  return 0;
}
