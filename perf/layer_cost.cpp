// What each embedding layer costs over the plain C++ call, on the same solve: engine::solve
// versus fibtree::ompl::FibrationRrtPlanner on a SimpleSetup (and, through perf/layer_cost.py,
// the Python module). Deterministic mode, so every layer does exactly the same search (the
// iteration counts are compared); the layers alternate run by run (by seed parity), so load
// affects them alike, after one unrecorded warm-up solve.
//
//   build/bin/fibtree_layer_cost multi-disks-decomposition --runs 20
//   /usr/bin/python3 perf/layer_cost.py --build build multi-disks-decomposition --runs 20   (adds Python)
// Output: one line per solve, "layer seed seconds iterations", then medians and ratios.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/ompl_bridge.hpp"
#include "fibtree/engine/ompl_planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "perf_options.hpp"

using namespace fibtree;
namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
using Clock = std::chrono::steady_clock;

namespace {

int usage() {
  std::fprintf(stderr, "usage: fibtree_layer_cost SCENARIO [--runs N] [--first-seed S] [--threads N] [--quiet-summary]\n");
  return 2;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string scenario = argv[1];
  int runs = 10, first_seed = 1, threads = 1;
  bool quiet_summary = false;
  const perf::Options options{{{"--runs", perf::intInto(runs)},
                               {"--first-seed", perf::intInto(first_seed)},
                               {"--threads", perf::intInto(threads)}},
                              {{"--quiet-summary", &quiet_summary}}};
  if (!perf::parseOptions(argc, argv, 2, options) || runs < 1 || threads < 1) return usage();
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);

  auto problem = std::make_shared<const engine::Problem>(scenarios::loadFile(scenarios::resolve(scenario)));
  engine::PlannerSettings settings;
  settings.threads = threads;
  settings.deterministic = true;
  settings.time_limit_s = 120;

  auto motion = std::make_shared<collision::MotionValidator>(problem->makeChecker());
  const ob::SpaceInformationPtr si = engine::makeOmplSpaceInformation(*problem, motion, 1);
  og::SimpleSetup setup(si);
  ob::ScopedState<> start(si), goal(si);
  for (int i = 0; i < problem->space.storageSize(); ++i) {
    start[static_cast<unsigned>(i)] = problem->start[static_cast<std::size_t>(i)];
    goal[static_cast<unsigned>(i)] = problem->goal[static_cast<std::size_t>(i)];
  }
  setup.setStartAndGoalStates(start, goal, problem->goal_threshold > 0 ? problem->goal_threshold : 1e-9);
  auto planner = std::make_shared<fibtree::ompl::FibrationRrtPlanner>(si, problem, settings);
  setup.setPlanner(planner);

  // One unrecorded solve first: TBB's threads and the allocator's pages are then warm for both.
  {
    engine::PlannerSettings s = settings;
    s.seed = static_cast<std::uint64_t>(first_seed) + 1000003;
    (void)engine::solve(*problem, s);
  }
  std::map<std::string, std::vector<double>> times;
  int mismatches = 0;
  for (int k = 0; k < runs; ++k) {
    const std::uint64_t seed = static_cast<std::uint64_t>(first_seed + k);
    std::uint64_t plain_iterations = 0, ompl_iterations = 0;
    auto runPlain = [&] {
      engine::PlannerSettings s = settings;
      s.seed = seed;
      const auto t0 = Clock::now();
      const engine::Result r = engine::solve(*problem, s);
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      plain_iterations = r.iterations;
      times["c++"].push_back(t);
      std::printf("c++ %llu %.6f %llu %s\n", static_cast<unsigned long long>(seed), t,
                  static_cast<unsigned long long>(r.iterations), engine::toString(r.status));
    };
    auto runOmpl = [&] {
      planner->params().setParam("seed", std::to_string(seed));
      setup.clear();
      const auto t0 = Clock::now();
      // A plain deadline condition, as the bridge uses: SimpleSetup::solve(seconds) would add
      // OMPL's own timer thread for limits of 1 s and more, a cost of OMPL's, not the wrapper's.
      const auto deadline = Clock::now() + std::chrono::duration<double>(settings.time_limit_s);
      const ob::PlannerStatus status =
          setup.solve(ob::PlannerTerminationCondition([deadline] { return Clock::now() > deadline; }));
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      ompl_iterations = planner->lastResult().iterations;
      times["ompl"].push_back(t);
      std::printf("ompl %llu %.6f %llu %s\n", static_cast<unsigned long long>(seed), t,
                  static_cast<unsigned long long>(ompl_iterations), status.asString().c_str());
    };
    if (seed % 2 == 0) {  // alternate which layer goes first
      runPlain();
      runOmpl();
    } else {
      runOmpl();
      runPlain();
    }
    if (plain_iterations != ompl_iterations) ++mismatches;
    std::fflush(stdout);
  }
  if (!quiet_summary) {
    const double base = median(times["c++"]);
    std::printf("\n%-6s %12s %8s\n", "layer", "median s", "vs c++");
    for (const char* layer : {"c++", "ompl"})
      std::printf("%-6s %12.4f %8.3f\n", layer, median(times[layer]), median(times[layer]) / base);
    std::printf("runs with differing iteration counts: %d of %d\n", mismatches, runs);
  }
  return mismatches == 0 ? 0 : 1;
}
