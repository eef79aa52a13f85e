// Hard limits and contracts of engine::solve: the time limit is a budget, not a hint; vertex and
// memory bounds end a solve with their own status and what the tree has; every broken contract of
// PlannerSettings or Problem comes back as InvalidInput naming the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fixtures.hpp"

using namespace fibtree;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A partial path is collision-free and starts at the start: check it against its own end as goal.
engine::PathCheck checkPartialPath(engine::Problem problem, const std::vector<std::vector<double>>& path) {
  if (!path.empty()) problem.goal = path.back();
  problem.goal_threshold = 0.0;
  return engine::checkPath(problem, path, 0.001);
}

TEST(TimeLimit, AnUnsolvableSolveReturnsWithinItsLimitOverTwentyRuns) {
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in-pair");
  constexpr double kLimit = 0.25;
  constexpr int kRuns = 20;
  std::vector<double> overshoot_ms;
  for (int run = 0; run < kRuns; ++run) {
    engine::PlannerSettings settings;
    settings.time_limit_s = kLimit;
    settings.seed = static_cast<std::uint64_t>(run);
    settings.threads = 1 + run % 2;
    settings.tree = engine::TreeChoice::Decomposition;
    const auto t0 = Clock::now();
    const engine::Result r = engine::solve(problem, settings);
    const double elapsed = secondsSince(t0);
    SCOPED_TRACE("run " + std::to_string(run) + ", seed " + std::to_string(run) + ", " +
                 std::to_string(settings.threads) + " threads");
    // The goal is walled in: the time limit ends every run. Approximate is the name of a timeout
    // whose tree got closer to the goal, and then it carries that path and the distance left.
    ASSERT_TRUE(r.status == engine::Status::Timeout || r.status == engine::Status::Approximate)
        << engine::toString(r.status) << " " << r.message;
    if (r.status == engine::Status::Approximate) {
      EXPECT_GT(r.goal_distance, 0.0);
      EXPECT_TRUE(checkPartialPath(problem, r.path).valid);
    }
    EXPECT_GE(elapsed, kLimit);
    // Generous: sanitizers, and shared machines deschedule a thread for hundreds of ms (a run at
    // load 14 on 2 cores overshot by 546 ms); the printed p99 is the figure to watch.
    EXPECT_LT(elapsed, kLimit + 1.0);
    overshoot_ms.push_back((elapsed - kLimit) * 1e3);
  }
  std::sort(overshoot_ms.begin(), overshoot_ms.end());
  auto percentile = [&](double p) {  // nearest rank
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(overshoot_ms.size())));
    return overshoot_ms[std::max<std::size_t>(rank, 1) - 1];
  };
  std::printf("[ overshoot] limit %.0f ms, %d runs: p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", kLimit * 1e3, kRuns,
              percentile(0.5), percentile(0.99), overshoot_ms.back());
}

TEST(TimeLimit, AStartThatCannotMoveTimesOutWithoutAPath) {
  // The disk sits in a slot 1e-9 wider than itself, its goal walled in: no vertex is ever added,
  // so the tree gets no closer and the status is a plain timeout with no path.
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInDisk, "walled-in");
  engine::Problem wedged = problem;
  auto world = std::make_shared<collision::World>(*problem.world);
  for (double side : {-1.0, 1.0}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(-3.0 + side * (0.3 + 1e-9 + 0.5), 0, 0);
    world->add(side < 0 ? "slot-w" : "slot-e", collision::Shape::box(Eigen::Vector3d(1.0, 10.0, 1.0)), pose);
    pose.translation() = Eigen::Vector3d(-3.0, side * (0.3 + 1e-9 + 0.5), 0);
    world->add(side < 0 ? "slot-s" : "slot-n", collision::Shape::box(Eigen::Vector3d(10.0, 1.0, 1.0)), pose);
  }
  wedged.world = world;
  for (auto planner : {engine::PlannerKind::FibrationRrt, engine::PlannerKind::Rrt}) {
    engine::PlannerSettings settings;
    settings.planner = planner;
    settings.time_limit_s = 0.2;
    settings.safety_margin = false;  // the slot leaves no room for one
    settings.seed = 5;
    const engine::Result r = engine::solve(wedged, settings);
    EXPECT_EQ(r.status, engine::Status::Timeout) << engine::toString(planner) << ": " << engine::toString(r.status);
    EXPECT_TRUE(r.path.empty());
    EXPECT_EQ(r.vertices, 1u);
    EXPECT_GT(r.iterations, 0u);
  }
}

// Fibration-RRT (one and two threads, free and deterministic), the bare RRT and OMPL's RRT grow
// the root tree; Fibration-RRT on the decomposition grows only the robots' trees (A's never
// solves, so the root never starts) and then has no root path to hand back.
struct BoundCase {
  const char* name;
  engine::PlannerSettings settings;
  bool root_grows = true;
};

std::vector<BoundCase> boundCases() {
  std::vector<BoundCase> out;
  engine::PlannerSettings s;
  s.time_limit_s = 60;
  s.seed = 3;
  s.tree = engine::TreeChoice::None;
  out.push_back({"fibration-rrt", s});
  s.threads = 2;
  out.push_back({"fibration-rrt-2-threads", s});
  s.deterministic = true;
  out.push_back({"fibration-rrt-deterministic", s});
  s.tree = engine::TreeChoice::Decomposition;
  out.push_back({"fibration-rrt-decomposition-deterministic", s, false});
  s.deterministic = false;
  out.push_back({"fibration-rrt-decomposition-2-threads", s, false});
  s.threads = 1;
  s.planner = engine::PlannerKind::Rrt;
  out.push_back({"rrt", s});
  s.planner = engine::PlannerKind::OmplRrt;
  out.push_back({"ompl-rrt", s});
  return out;
}

// What a bound hands back: the root's path to its vertex nearest the goal, or nothing.
void expectWhatTheTreeHas(const engine::Problem& problem, const BoundCase& c, const engine::Result& r) {
  if (!c.root_grows) {
    ASSERT_EQ(r.nodes.size(), 3u);
    EXPECT_EQ(r.nodes[0].vertices, 1u);
    EXPECT_TRUE(r.path.empty());
    return;
  }
  ASSERT_FALSE(r.path.empty());
  EXPECT_GT(r.goal_distance, 0.0);
  EXPECT_LT(r.goal_distance, problem.space.distance(problem.start.data(), problem.goal.data()));
  const engine::PathCheck check = checkPartialPath(problem, r.path);
  EXPECT_TRUE(check.valid) << check.reason;
}

TEST(MemoryLimit, EndsTheSolveWithItsStatusAndWhatTheTreeHas) {
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in-pair");
  constexpr double kLimitMb = 2.0;
  constexpr double kLimitBytes = kLimitMb * (1 << 20);
  for (BoundCase c : boundCases()) {
    SCOPED_TRACE(c.name);
    c.settings.max_memory_mb = kLimitMb;
    const auto t0 = Clock::now();
    const engine::Result r = engine::solve(problem, c.settings);
    ASSERT_EQ(r.status, engine::Status::MemoryLimit) << engine::toString(r.status) << " " << r.message;
    EXPECT_LT(secondsSince(t0), 30.0);  // the bound, not the 60 s limit, ended it
    EXPECT_LE(static_cast<double>(r.tree_bytes), kLimitBytes);
    EXPECT_GT(static_cast<double>(r.tree_bytes), 0.95 * kLimitBytes);  // ... and only once it was nearly spent
    expectWhatTheTreeHas(problem, c, r);
  }
}

TEST(MemoryLimit, TheTreesReportTheirBytesWithoutALimit) {
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in-pair");
  engine::PlannerSettings settings;
  settings.time_limit_s = 0.2;
  settings.tree = engine::TreeChoice::Decomposition;
  const engine::Result r = engine::solve(problem, settings);
  // At least the states and parents of every vertex (4 or 2 doubles and an id each).
  EXPECT_GE(r.tree_bytes, r.vertices * (2 * sizeof(double) + sizeof(std::uint32_t)));
  EXPECT_GT(r.vertices, 100u);
}

TEST(MemoryLimit, OmplPrrtRefusesABoundItCannotKeep) {
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in-pair");
  engine::PlannerSettings settings;
  settings.planner = engine::PlannerKind::OmplPrrt;
  settings.max_memory_mb = 10;
  const engine::Result r = engine::solve(problem, settings);
  EXPECT_EQ(r.status, engine::Status::InvalidInput);
  EXPECT_NE(r.message.find("max_memory_mb"), std::string::npos) << r.message;
}

TEST(VertexLimit, EndsTheSolveWithItsStatusAndWhatTheTreeHas) {
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in-pair");
  for (BoundCase c : boundCases()) {
    SCOPED_TRACE(c.name);
    c.settings.max_vertices = 2000;
    const engine::Result r = engine::solve(problem, c.settings);
    ASSERT_EQ(r.status, engine::Status::VertexLimit) << engine::toString(r.status) << " " << r.message;
    for (const auto& n : r.nodes) EXPECT_LE(n.vertices, 2000u) << n.name << ": the bound is per tree, exact";
    expectWhatTheTreeHas(problem, c, r);
  }
}

// ---- contracts --------------------------------------------------------------------------------

struct SettingsCase {
  const char* field;  // must appear in the message
  std::function<void(engine::PlannerSettings&)> breakIt;
};

TEST(Contracts, EveryBrokenSettingIsInvalidInputNamingTheField) {
  const engine::Problem problem = scenarios::loadText(fibtree::testing::kWalledInDisk, "walled-in");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<SettingsCase> cases = {
      {"time_limit_s", [](auto& s) { s.time_limit_s = -1; }},
      {"time_limit_s", [&](auto& s) { s.time_limit_s = nan; }},
      {"threads", [](auto& s) { s.threads = 0; }},
      {"threads", [](auto& s) { s.threads = -3; }},
      {"threads", [](auto& s) { s.threads = 100000; }},
      {"range", [](auto& s) { s.range = 0.0; }},
      {"range", [](auto& s) { s.range = -1.0; }},
      {"range", [&](auto& s) { s.range = nan; }},
      {"range", [&](auto& s) { s.range = inf; }},
      {"goal_bias", [](auto& s) { s.goal_bias = -0.1; }},
      {"goal_bias", [](auto& s) { s.goal_bias = 1.5; }},
      {"goal_bias", [&](auto& s) { s.goal_bias = nan; }},
      {"motion_resolution_fraction", [](auto& s) { s.motion_resolution_fraction = 0; }},
      {"motion_resolution_fraction", [&](auto& s) { s.motion_resolution_fraction = nan; }},
      {"motion_resolution_fraction", [](auto& s) { s.motion_resolution_fraction = 2; }},
      {"motion_resolution_fraction", [](auto& s) { s.motion_resolution_fraction = 1e-9; }},
      {"max_vertices", [](auto& s) { s.max_vertices = 0; }},
      {"max_memory_mb", [](auto& s) { s.max_memory_mb = 0.0; }},
      {"max_memory_mb", [](auto& s) { s.max_memory_mb = -5.0; }},
      {"max_memory_mb", [&](auto& s) { s.max_memory_mb = nan; }},
      {"max_memory_mb", [&](auto& s) { s.max_memory_mb = inf; }},
      {"iterations_per_quantum", [](auto& s) { s.iterations_per_quantum = 0; }},
      {"quanta_per_round", [](auto& s) { s.quanta_per_round = 0; }},
      {"child_goal_threshold", [](auto& s) { s.child_goal_threshold = -0.1; }},
      {"child_goal_threshold", [&](auto& s) { s.child_goal_threshold = nan; }},
      {"path_bias", [](auto& s) { s.path_bias = 1.01; }},
      {"path_radius", [](auto& s) { s.path_radius = -1; }},
      {"perturbation_radius", [&](auto& s) { s.perturbation_radius = inf; }},
      {"side_step_depth", [](auto& s) { s.side_step_depth = -1; }},
      {"max_permutations", [](auto& s) { s.max_permutations = 0; }},
      {"arm_root_share", [](auto& s) { s.arm_root_share = 0; }},
      {"unsolved_share", [](auto& s) { s.unsolved_share = -1; }},
      {"unsolved_share", [&](auto& s) { s.unsolved_share = inf; }},
      {"prioritized_section_iterations", [](auto& s) { s.prioritized_section_iterations = 0; }},
      {"prioritized_section_hint", [](auto& s) { s.prioritized_section_hint = 1.5; }},
      {"goal_posture_share", [](auto& s) { s.goal_posture_share = -1; }},
  };
  for (const SettingsCase& c : cases) {
    engine::PlannerSettings settings;
    settings.time_limit_s = 5;
    c.breakIt(settings);
    const engine::Result r = engine::solve(problem, settings);
    EXPECT_EQ(r.status, engine::Status::InvalidInput) << c.field;
    EXPECT_NE(r.message.find(c.field), std::string::npos) << c.field << ": " << r.message;
    EXPECT_EQ(r.iterations, 0u) << c.field;
  }
}

TEST(Contracts, ASpaceRefusesBoundsWhoseExtentOverflows) {
  // Each bound is finite, their difference is not: the check step (a share of it) would be infinite.
  const std::vector<double> lower{-1e308, -5}, upper{1e308, 5};
  EXPECT_THROW(spaces::Space::realVector(lower, upper), spaces::SpaceError);
  EXPECT_THROW(spaces::Space::se2(lower, upper), spaces::SpaceError);
}

TEST(Contracts, ABrokenProblemIsInvalidInputNamingWhatIsWrong) {
  const engine::Problem valid = scenarios::loadText(fibtree::testing::kWalledInDisk, "walled-in");
  EXPECT_NO_THROW(valid.validate());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<const char*, std::function<void(engine::Problem&)>>> cases = {
      {"start has the wrong size", [](auto& p) { p.start.pop_back(); }},
      {"goal has the wrong size", [](auto& p) { p.goal.push_back(0.0); }},
      {"start is not finite", [&](auto& p) { p.start[0] = nan; }},
      {"goal is not finite", [](auto& p) { p.goal[1] = std::numeric_limits<double>::infinity(); }},
      {"start is outside the space's bounds (coordinate 0", [](auto& p) { p.start[0] = -5.5; }},
      {"goal is outside the space's bounds (coordinate 1", [](auto& p) { p.goal[1] = 7.0; }},
      {"goal threshold", [](auto& p) { p.goal_threshold = -0.5; }},
      {"goal threshold", [&](auto& p) { p.goal_threshold = nan; }},
      {"no world", [](auto& p) { p.world = nullptr; }},
      {"no robots", [](auto& p) { p.robots.clear(); }},
      {"extent must be finite and > 0", [](auto& p) {  // a degenerate space: extent 0
         const std::vector<double> zero{0.0, 0.0};
         p.space = spaces::Space{};
         p.space.addReal(zero, zero);
       }},
  };
  for (const auto& [what, breakIt] : cases) {
    engine::Problem p = valid;
    breakIt(p);
    try {
      p.validate();
      ADD_FAILURE() << what << ": validate() accepted it";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    const engine::Result r = engine::solve(p, engine::PlannerSettings{});
    EXPECT_EQ(r.status, engine::Status::InvalidInput) << what;
    EXPECT_NE(r.message.find(what), std::string::npos) << r.message;
  }
}

}  // namespace
