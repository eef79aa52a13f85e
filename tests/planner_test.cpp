// Planners on the overhead scenarios: every returned path is re-checked from scratch at a 10x
// finer resolution, starts at the start and ends in the goal region.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fibtree/spaces/assert.hpp"
#include "fixtures.hpp"

using namespace fibtree;

namespace {

engine::Problem load(const std::string& name) {
  return scenarios::loadFile(std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/" + name + ".yaml");
}

struct Case {
  std::string scenario;
  engine::PlannerKind planner;
  std::uint64_t seed;
  int threads;
};

class SolvesOverheadScenario : public ::testing::TestWithParam<Case> {};

TEST_P(SolvesOverheadScenario, WithAValidPath) {
  const Case c = GetParam();
  std::printf("[ seed     ] %llu\n", static_cast<unsigned long long>(c.seed));
  const engine::Problem problem = load(c.scenario);
  engine::PlannerSettings settings;
  settings.planner = c.planner;
  settings.seed = c.seed;
  settings.threads = c.threads;
  settings.time_limit_s = 120;
  settings.use_scenario_overrides = false;  // the paper's defaults, as in its benchmarks
  const engine::Result result = engine::solve(problem, settings);
  ASSERT_EQ(result.status, engine::Status::Exact) << result.message;
  const engine::PathCheck check = engine::checkPath(problem, result.path, 0.0001);
  EXPECT_TRUE(check.valid) << check.reason;
  EXPECT_GT(result.iterations, 0u);
  EXPECT_GT(result.collision_checks, 0u);
  // The planner's path runs through tree vertices (shortcutting may add states of its own).
  EXPECT_GE(result.vertices, (result.raw_path.empty() ? result.path : result.raw_path).size());
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* s : {"disks-in-crossing", "disks-on-square", "disks-in-tee", "disks-in-maze"})
    for (auto p : {engine::PlannerKind::FibrationRrt, engine::PlannerKind::Rrt})
      for (std::uint64_t seed : {1, 2}) out.push_back({s, p, seed, 1});
  out.push_back({"disks-in-crossing", engine::PlannerKind::FibrationRrt, 3, 2});
  out.push_back({"disks-on-square", engine::PlannerKind::FibrationRrt, 3, 2});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Overhead, SolvesOverheadScenario, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string s = info.param.scenario + "_" + engine::toString(info.param.planner) + "_seed" +
                  std::to_string(info.param.seed) + "_threads" + std::to_string(info.param.threads);
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
});

TEST(Determinism, OneThreadAndAFixedSeedGiveTheIdenticalPath) {
  const engine::Problem problem = load("disks-on-square");
  for (auto planner : {engine::PlannerKind::FibrationRrt, engine::PlannerKind::Rrt}) {
    engine::PlannerSettings settings;
    settings.planner = planner;
    settings.seed = 42;
    settings.time_limit_s = 60;
    const engine::Result a = engine::solve(problem, settings);
    const engine::Result b = engine::solve(problem, settings);
    ASSERT_TRUE(a.solved());
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.collision_checks, b.collision_checks);
    settings.seed = 43;
    const engine::Result c = engine::solve(problem, settings);
    EXPECT_NE(a.path, c.path);
  }
}

TEST(Stop, ACancelFromAnotherThreadEndsTheSolve) {
  // A goal walled in: unsolvable, so only the cancel can end it.
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInDisk, "walled-in");
  for (int threads : {1, 2}) {
    engine::PlannerSettings settings;
    settings.time_limit_s = 60;
    settings.threads = threads;
    scheduler::StopToken stop;
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      stop.requestStop(scheduler::StopReason::Cancelled);
    });
    const auto t0 = std::chrono::steady_clock::now();
    const engine::Result result = engine::solve(problem, settings, &stop);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    canceller.join();
    EXPECT_EQ(result.status, engine::Status::Cancelled);
    EXPECT_LT(elapsed, 5.0);  // generous: the benchmark reports the exact figure
  }
}

TEST(Stop, TheTimeLimitEndsAnUnsolvableSolve) {
  const char* text = R"(name: WalledIn
obstacles:
  Cage: {type: cylinder, position: [3, 0, 0], size: [1.5, 1]}
robots:
  D: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5], root: True}
problem:
  start: {type: joint, config: [-3, 0]}
  goal: {type: joint, config: [4.9, 4.9]}
)";
  engine::Problem problem = scenarios::loadText(text, "timed");
  // Wall the goal corner off completely.
  auto world = std::make_shared<collision::World>(*problem.world);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(4.0, 4.6, 0);
  world->add("lid", collision::Shape::box(Eigen::Vector3d(0.4, 2, 1)), pose);
  pose.translation() = Eigen::Vector3d(4.6, 4.0, 0);
  world->add("side", collision::Shape::box(Eigen::Vector3d(2, 0.4, 1)), pose);
  problem.world = world;
  engine::PlannerSettings settings;
  settings.time_limit_s = 0.3;
  const auto t0 = std::chrono::steady_clock::now();
  const engine::Result result = engine::solve(problem, settings);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(result.solved());
  EXPECT_TRUE(result.status == engine::Status::Timeout || result.status == engine::Status::Approximate);
  EXPECT_LT(elapsed, 0.3 + 1.0);
}

TEST(Solve, ReportsInvalidSettingsAsInvalidInput) {
  const engine::Problem problem = load("disks-in-crossing");
  engine::PlannerSettings settings;
  settings.threads = 0;
  EXPECT_EQ(engine::solve(problem, settings).status, engine::Status::InvalidInput);
  settings = {};
  settings.range = -1.0;
  EXPECT_EQ(engine::solve(problem, settings).status, engine::Status::InvalidInput);
  settings = {};
  settings.time_limit_s = -1.0;
  EXPECT_EQ(engine::solve(problem, settings).status, engine::Status::InvalidInput);
}

}  // namespace

namespace {

TEST(Settings, CallerThenScenarioThenDefaultAndTheResultSaysWhichWasUsed) {
  const std::string text = fibtree::testing::kTwoDiskProbe +
                           "planner_settings:\n  FibrationRrt: {range: 0.7, goal_bias: 0.2, "
                           "selector_function_type: uniform, use_section_search: false, goal_mode: bottom-up}\n";
  const engine::Problem problem = scenarios::loadText(text, "probe");
  engine::PlannerSettings settings;
  settings.seed = 1;
  settings.time_limit_s = 30;
  engine::Result r = engine::solve(problem, settings);
  ASSERT_TRUE(r.solved()) << engine::toString(r.status) << " " << r.message;
  EXPECT_DOUBLE_EQ(r.range, 0.7);
  EXPECT_DOUBLE_EQ(r.goal_bias, 0.2);
  EXPECT_EQ(r.selector, scheduler::Selector::Uniform);
  EXPECT_EQ(r.goal_mode, engine::GoalMode::BottomUp);
  EXPECT_FALSE(r.section_search);

  settings.range = 0.3;
  settings.selector = scheduler::Selector::Exponential;
  settings.section_search = true;
  r = engine::solve(problem, settings);
  EXPECT_DOUBLE_EQ(r.range, 0.3) << "the caller's value wins";
  EXPECT_DOUBLE_EQ(r.goal_bias, 0.2) << "unset by the caller: the scenario's";
  EXPECT_EQ(r.selector, scheduler::Selector::Exponential);
  EXPECT_TRUE(r.section_search);

  settings = {};
  settings.seed = 1;
  settings.use_scenario_overrides = false;
  r = engine::solve(problem, settings);
  EXPECT_DOUBLE_EQ(r.range, 0.2 * problem.space.maxExtent()) << "the default";
  EXPECT_DOUBLE_EQ(r.goal_bias, 0.05);
  EXPECT_EQ(r.goal_mode, engine::GoalMode::TopDown);
  EXPECT_EQ(r.margin_scale, 1.0);

  // The flat RRT reads the original's RRT entry, not Fibration-RRT's.
  settings = {};
  settings.planner = engine::PlannerKind::Rrt;
  r = engine::solve(problem, settings);
  EXPECT_DOUBLE_EQ(r.range, 0.2 * problem.space.maxExtent());
}

TEST(Settings, AProblemBuiltInCodeWithBadOverridesIsInvalidInputNamingTheField) {
  engine::Problem problem = scenarios::loadText(fibtree::testing::kTwoDiskProbe, "probe");
  problem.planner_overrides[engine::PlannerKind::Rrt].goal_bias = 3.0;
  const engine::Result r = engine::solve(problem, {});
  EXPECT_EQ(r.status, engine::Status::InvalidInput);
  EXPECT_NE(r.message.find("planner_overrides[rrt].goal_bias"), std::string::npos) << r.message;
}

}  // namespace

namespace {

TEST(ErrorTiers, ADemandThatFailsThrowsAnInternalErrorSayingWhere) {
  try {
    FIBTREE_DEMAND(1 + 1 == 3, "arithmetic holds");
    FAIL() << "FIBTREE_DEMAND did not throw";
  } catch (const fibtree::InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arithmetic holds"), std::string::npos) << what;
    EXPECT_NE(what.find("planner_test.cpp"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(FIBTREE_DEMAND(1 + 1 == 2, "arithmetic holds"));
}

#ifndef NDEBUG
TEST(ErrorTiers, AnAssertionThatFailsAbortsInDebugBuilds) {
  EXPECT_DEATH(FIBTREE_ASSERT(false, "unreachable"), "assertion failed.*unreachable");
}
#endif

}  // namespace
