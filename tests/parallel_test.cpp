// The parallel engine: several workers on shared lock-free trees, deterministic rounds, and many
// solves in one process. Run under ThreadSanitizer in CI (make test-tsan).
#include <gtest/gtest.h>

#include <thread>

#include <tbb/task_arena.h>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fixtures.hpp"

using namespace fibtree;

namespace {

engine::Problem load(const std::string& name) {
  return scenarios::loadFile(std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/" + name + ".yaml");
}

TEST(Parallel, DeterministicModeGivesTheSamePathAtOneAndTwoThreads) {
  for (const char* name : {"multi-disks-decomposition", "cube-robots-prioritization", "disks-in-maze"}) {
    const engine::Problem problem = load(name);
    engine::PlannerSettings settings;
    settings.deterministic = true;
    // A seed each scenario solves in a few ten thousand iterations (multi-disks-decomposition:
    // 13,635; seed 11 took 110,235 with the tail remedies, minutes under TSan; 2026-12-15).
    settings.seed = 6;
    settings.time_limit_s = 120;
    settings.use_scenario_overrides = false;
    settings.threads = 1;
    const auto one = engine::solve(problem, settings);
    settings.threads = 2;
    const auto two = engine::solve(problem, settings);
    ASSERT_TRUE(one.solved()) << name;
    ASSERT_TRUE(two.solved()) << name;
    EXPECT_EQ(one.path, two.path) << name;
    EXPECT_EQ(one.iterations, two.iterations) << name;
    EXPECT_EQ(one.vertices, two.vertices) << name;
    EXPECT_TRUE(engine::checkPath(problem, two.path).valid) << name;
  }
}

TEST(Parallel, TwoWorkersOnSharedTreesFindValidPaths) {
  // Free running is not deterministic: scenarios whose solve times have no heavy tail.
  for (const char* name : {"disks-in-maze", "multi-disks-prioritization", "cube-robots-prioritization"}) {
    const engine::Problem problem = load(name);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      engine::PlannerSettings settings;
      settings.threads = 2;
      settings.seed = seed;
      settings.time_limit_s = 120;
      settings.use_scenario_overrides = false;
      const auto r = engine::solve(problem, settings);
      ASSERT_TRUE(r.solved()) << name << " seed " << seed;
      const auto check = engine::checkPath(problem, r.path);
      EXPECT_TRUE(check.valid) << name << " seed " << seed << ": " << check.reason;
    }
  }
}

TEST(Parallel, SoakAThousandSolvesAtTwoThreadsInOneProcess) {
  const engine::Problem problem = load("disks-on-square");
  const int solves = std::getenv("FIBTREE_SOAK_SOLVES") ? std::atoi(std::getenv("FIBTREE_SOAK_SOLVES")) : 1000;
  int invalid = 0, unsolved = 0;
  for (int k = 0; k < solves; ++k) {
    engine::PlannerSettings settings;
    settings.threads = 2;
    settings.seed = static_cast<std::uint64_t>(k);
    settings.time_limit_s = 30;
    settings.tree = k % 3 == 0 ? engine::TreeChoice::None
                               : (k % 3 == 1 ? engine::TreeChoice::Decomposition : engine::TreeChoice::Prioritization);
    const auto r = engine::solve(problem, settings);
    if (!r.solved()) {
      ++unsolved;
      continue;
    }
    if (!engine::checkPath(problem, r.path, 0.001).valid) ++invalid;
  }
  EXPECT_EQ(invalid, 0);
  EXPECT_EQ(unsolved, 0);
}

TEST(Parallel, CancelStopsATwoThreadSolveQuickly) {
  engine::PlannerSettings settings;
  // Two disks, the goal of one walled in: unsolvable, so only the cancel ends the solve.
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in");
  settings.tree = engine::TreeChoice::Decomposition;
  settings.threads = 2;
  settings.time_limit_s = 60;
  scheduler::StopToken stop;
  std::chrono::steady_clock::time_point tripped;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    tripped = std::chrono::steady_clock::now();
    stop.requestStop(scheduler::StopReason::Cancelled);
  });
  const auto r = engine::solve(problem, settings, &stop);
  const auto returned = std::chrono::steady_clock::now();
  canceller.join();
  ASSERT_FALSE(r.solved());
  EXPECT_EQ(r.status, engine::Status::Cancelled);
  // Generous (stop is polled every iteration; other processes may hold the cores): the exact
  // latency comes from perf/cancel_latency.cpp.
  EXPECT_LT(std::chrono::duration<double>(returned - tripped).count(), 1.0);
}

TEST(Parallel, RunsInTheCallersArena) {
  // An embedding program bounds its threads with its own arena; the solve joins it. Even a
  // one-slot arena completes: the second worker runs once the first one's slot frees up.
  const engine::Problem problem = load("multi-disks-prioritization");
  for (int slots : {2, 1}) {
    for (bool deterministic : {false, true}) {
      engine::PlannerSettings settings;
      settings.threads = 2;
      settings.seed = 5;
      settings.time_limit_s = 120;
      settings.use_scenario_overrides = false;
      settings.deterministic = deterministic;
      settings.use_caller_arena = true;
      tbb::task_arena caller(slots);
      engine::Result r;
      caller.execute([&] { r = engine::solve(problem, settings); });
      ASSERT_TRUE(r.solved()) << slots << " slots, deterministic " << deterministic;
      EXPECT_TRUE(engine::checkPath(problem, r.path).valid) << slots << " slots";
      if (deterministic) {
        settings.use_caller_arena = false;
        EXPECT_EQ(engine::solve(problem, settings).path, r.path) << "the arena must not change a deterministic result";
      }
    }
  }
}

}  // namespace
