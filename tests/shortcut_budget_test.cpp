// Shortcut budgets (issue 13): the shortcutter stops within a budget counted in work (link
// checks), the budget rules follow the search's work, and checking only the robots a segment
// moves gives the full check's answer.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/engine/shortcut.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fibtree/spaces/rng.hpp"
#include "shortcut_step.hpp"
#include "test_seed.hpp"

namespace {

using namespace fibtree;

// A built-in scenario, found as `fibtree solve NAME` finds it.
engine::Problem scenario(const std::string& name) { return scenarios::loadFile(scenarios::resolve(name)); }

// The planners' own validator: grown robots (the safety margin) at the planners' resolution.
collision::MotionValidator plannersValidator(const engine::Problem& problem, const engine::PlannerSettings& s) {
  std::vector<collision::RobotPlacement> placements;
  for (const auto& r : problem.robots) placements.push_back({r.model, r.state_offset});
  auto grown = std::make_shared<collision::ValidityChecker>(
      problem.space, problem.world,
      collision::inflateForResolution(problem.space, placements, s.motion_resolution_fraction, 1.0));
  return collision::MotionValidator(grown, s.motion_resolution_fraction);
}

// Budgets from 1 to 20,000 link checks on a wandering RRT path of three robots: every run ends
// within its budget plus one interrupt stride of team checks, spends the budget it had (the other
// ends are off), stays valid at 10x finer, and a larger budget never gives a longer path (the
// same seed makes the same draws, and every accepted move shortens).
TEST(ShortcutBudget, StopsWithinItsWorkBudget) {
  const std::uint64_t seed = fibtree::testing::testSeed(7);
  const engine::Problem problem = scenario("disks-on-square");
  engine::PlannerSettings s;
  s.planner = engine::PlannerKind::Rrt;
  s.seed = seed;
  s.simplify = false;
  const engine::Result raw = engine::solve(problem, s);
  ASSERT_TRUE(raw.solved()) << "seed " << seed;
  ASSERT_GT(raw.path.size(), 3u);
  const collision::MotionValidator motion = plannersValidator(problem, s);
  const std::uint64_t links = motion.checker().linkCount();
  const std::uint64_t slack = (collision::Interrupt::kInterruptStride + 1) * links;
  double previous = raw.path_length + 1.0;
  for (const std::uint64_t budget : {1ull, 100ull, 1000ull, 5000ull, 20000ull}) {
    engine::ShortcutSettings shortcut;
    shortcut.seed = seed;
    shortcut.time_limit_s = 1e9;
    shortcut.max_failures = 1 << 30;
    shortcut.flatten_window = 0;
    shortcut.max_link_checks = budget;
    const engine::ShortcutResult r = engine::shortcutPath(motion, raw.path, shortcut);
    std::printf("budget %llu: %llu link checks, %llu attempts, length %.3f -> %.3f\n",
                static_cast<unsigned long long>(budget), static_cast<unsigned long long>(r.link_checks),
                static_cast<unsigned long long>(r.attempts), r.length_before, r.length_after);
    EXPECT_LE(r.link_checks, budget + slack) << "budget " << budget;
    EXPECT_GE(r.link_checks, budget) << "budget " << budget << ": ended before its budget";
    EXPECT_LE(r.link_checks, r.state_checks * links);  // a state check covers at most the team
    EXPECT_TRUE(engine::checkPath(problem, r.path, 0.0001).valid) << "budget " << budget;
    EXPECT_LE(r.length_after, r.length_before + 1e-12);
    EXPECT_LE(r.length_after, previous + 1e-12) << "budget " << budget << ": a larger budget gave a longer path";
    EXPECT_EQ(r.path.front(), raw.path.front());
    EXPECT_EQ(r.path.back(), raw.path.back());
    previous = r.length_after;
  }
  EXPECT_LT(previous, raw.path_length);  // 20,000 link checks shorten a wandering path
}

// The default rules: the result gets 5 % of the search's link checks, at least the floor of
// team checks (planners that count no link checks count the whole team per check); a child
// path gets twice its subtree's search work, clamped to [floor, cap] checks of its links.
TEST(ShortcutBudget, BudgetRulesFollowTheSearchWork) {
  using namespace engine::detail;
  engine::Result r;
  r.collision_link_checks = 10'000'000;
  EXPECT_EQ(resultShortcutBudget(r, 8, 0), 500'000u);
  EXPECT_EQ(resultShortcutBudget(r, 8, 700'000), 700'000u);  // one pass over the path
  r.collision_link_checks = 100;
  EXPECT_EQ(resultShortcutBudget(r, 8, 0), kResultShortcutFloorStateChecks * 8);
  r.collision_link_checks = 0;
  r.collision_checks = 1'000'000;
  EXPECT_EQ(resultShortcutBudget(r, 4, 0), 200'000u);
  EXPECT_EQ(childShortcutBudget(0, 1), kChildShortcutFloorStateChecks);
  EXPECT_EQ(childShortcutBudget(10'000, 2), 20'000u);
  EXPECT_EQ(childShortcutBudget(1'000'000'000, 1), kChildShortcutCapStateChecks);
}

// A solve's counted search work: RRT checks the whole team every time; a decomposition's leaves
// check one disk each, so the count is below the team's links x checks.
TEST(ShortcutBudget, SolvesCountRobotChecks) {
  const engine::Problem problem = scenario("disks-on-square");
  engine::PlannerSettings s;
  s.planner = engine::PlannerKind::Rrt;
  s.seed = 3;
  s.threads = 1;
  s.time_limit_s = 300;  // the default 10 s is a clock: under ASan on a loaded machine it ran out
  const engine::Result rrt = engine::solve(problem, s);
  ASSERT_TRUE(rrt.solved());
  EXPECT_EQ(rrt.collision_link_checks, rrt.collision_checks * problem.robots.size());  // one link a disk
  const engine::Problem multi = scenario("multi-disks-decomposition");
  s.planner = engine::PlannerKind::FibrationRrt;
  const engine::Result fib = engine::solve(multi, s);
  ASSERT_TRUE(fib.solved());
  EXPECT_GT(fib.collision_link_checks, fib.collision_checks);
  EXPECT_LT(fib.collision_link_checks, fib.collision_checks * multi.robots.size());  // the leaves check one disk
}

// Brute force: on segments from a valid state of eight disks where a random subset of the disks
// moves, checking only the moving disks (and pairs with one of them) agrees with the full check.
TEST(ShortcutBudget, ChangedMotionCheckAgreesWithTheFullCheck) {
  const std::uint64_t seed = fibtree::testing::testSeed(11);
  const engine::Problem problem = scenario("multi-disks");
  const engine::PlannerSettings s;
  const collision::MotionValidator motion = plannersValidator(problem, s);
  const collision::ValidityChecker& checker = motion.checker();
  const spaces::Space& space = checker.space();
  spaces::Rng rng(seed);
  collision::CollisionContext full_ctx, changed_ctx;
  std::vector<double> a(space.storageSize()), far(space.storageSize()), b(space.storageSize());
  int agree_valid = 0, agree_invalid = 0, compared = 0;
  std::uint64_t full_checks = 0, changed_checks = 0;
  while (compared < 2000) {
    space.sampleUniform(rng, a.data());
    if (!checker.isValid(a.data(), full_ctx)) continue;
    space.sampleUniform(rng, far.data());
    space.interpolate(a.data(), far.data(), rng.uniform(0.02, 0.3), b.data());
    for (const auto& robot : problem.robots) {
      if (rng.uniform01() < 0.4) continue;  // this disk moves
      int group = -1;
      for (const auto& c : space.components())
        if (robot.state_offset >= c.offset && robot.state_offset < c.offset + c.size) group = c.group;
      for (const auto& c : space.components())
        if (c.group == group)
          for (int i = 0; i < c.size; ++i) b[static_cast<std::size_t>(c.offset + i)] = a[static_cast<std::size_t>(c.offset + i)];
    }
    const std::uint64_t f0 = full_ctx.link_checks, c0 = changed_ctx.link_checks;
    const bool full = motion.checkMotion(a.data(), b.data(), full_ctx);
    const bool changed = motion.checkChangedMotion(a.data(), b.data(), changed_ctx);
    full_checks += full_ctx.link_checks - f0;
    changed_checks += changed_ctx.link_checks - c0;
    ASSERT_EQ(full, changed) << "seed " << seed << ", pair " << compared;
    (full ? agree_valid : agree_invalid) += 1;
    ++compared;
  }
  std::printf("2000 segments: %d valid, %d invalid; link checks %llu full, %llu changed only\n", agree_valid,
              agree_invalid, static_cast<unsigned long long>(full_checks), static_cast<unsigned long long>(changed_checks));
  EXPECT_GT(agree_valid, 100);
  EXPECT_GT(agree_invalid, 100);
  EXPECT_LT(changed_checks, full_checks);
}

}  // namespace
