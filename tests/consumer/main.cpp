// A program embedding fibtree: loads a built-in scenario, solves it with 2 threads inside its own
// TBB arena, then cancels a second solve from another thread.
// Usage: fibtree_consumer [EXPECTED_CATALOGUE_DIR]
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"

namespace {

int fail(const std::string& why) {
  std::fprintf(stderr, "consumer: FAILED: %s\n", why.c_str());
  return 1;
}

// A disk whose goal is walled in: only a stop ends a solve on it.
const char* kWalledIn = R"(name: WalledIn
obstacles:
  N: {type: box, position: [3, 1.5, 0], size: [3, 0.4, 1]}
  S: {type: box, position: [3, -1.5, 0], size: [3, 0.4, 1]}
  E: {type: box, position: [4.7, 0, 0], size: [0.4, 3.4, 1]}
  W: {type: box, position: [1.3, 0, 0], size: [0.4, 3.4, 1]}
robots:
  D: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5], root: True}
problem:
  start: {type: joint, config: [-3, 0]}
  goal: {type: joint, config: [3, 0]}
)";

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace fibtree;
  const std::string catalogue = scenarios::catalogueDir();
  std::printf("catalogue: %s\n", catalogue.c_str());
  if (argc > 1 && fs::weakly_canonical(catalogue) != fs::weakly_canonical(argv[1]))
    return fail("catalogue is " + catalogue + ", expected " + argv[1]);

  // 1. A built-in scenario, 2 threads, in the caller's own arena.
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve("disks-in-crossing"));
  engine::PlannerSettings settings;
  settings.threads = 2;
  settings.use_caller_arena = true;
  settings.seed = 1;
  settings.time_limit_s = 60;
  tbb::task_arena arena(2);
  engine::Result result;
  arena.execute([&] { result = engine::solve(problem, settings); });
  if (!result.solved()) return fail(std::string("disks-in-crossing not solved: ") + engine::toString(result.status));
  if (const auto check = engine::checkPath(problem, result.path); !check.valid)
    return fail("path does not check: " + check.reason);
  std::printf("solved %s: %zu states, %.3f s\n", problem.name.c_str(), result.path.size(), result.time_s);

  // 2. A solve that cannot succeed, cancelled from another thread.
  const engine::Problem walled_in = scenarios::loadText(kWalledIn, "walled-in");
  scheduler::StopToken stop;
  engine::PlannerSettings long_solve = settings;
  long_solve.time_limit_s = 600;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop.requestStop(scheduler::StopReason::Cancelled);
  });
  engine::Result cancelled;
  arena.execute([&] { cancelled = engine::solve(walled_in, long_solve, &stop); });
  canceller.join();
  if (cancelled.status != engine::Status::Cancelled)
    return fail(std::string("cancelled solve ended ") + engine::toString(cancelled.status));
  std::printf("cancelled after %.3f s\n", cancelled.time_s);
  return 0;
}
