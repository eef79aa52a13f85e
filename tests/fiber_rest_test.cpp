// Issue 13, forest: the rest-pose hint for a fiber that completes robots planned below as their
// bases (engine/src/fiber_rest.hpp): which coordinates it covers, how often it fires, and the
// premise it rests on (a base the disk model clears is cleared by the manipulator with its arm
// near the pose it starts and ends in, far more often than with a uniform arm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fiber_rest.hpp"
#include "fibration_rrt.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "test_seed.hpp"

namespace {

using namespace fibtree;
using engine::detail::FiberRestHint;

engine::Problem scenario(const std::string& name) { return scenarios::loadFile(scenarios::resolve(name)); }

int nodeNamed(const engine::FibrationTree& tree, const std::string& name) {
  for (int i = 0; i < tree.size(); ++i)
    if (tree.node(i).name == name) return i;
  ADD_FAILURE() << "no node " << name;
  return 0;
}

// Node coordinates of robot `r` of node `i`, from its `from`-th coordinate on.
std::vector<int> robotAxes(const engine::FibrationTree& tree, int i, std::size_t r, int from) {
  std::vector<int> axes;
  const int first = tree.node(i).state_offsets[r];
  for (int a = first + from; a < first + tree.node(i).robots[r].space.storageSize(); ++a) axes.push_back(a);
  return axes;
}

TEST(FiberRest, TheHintCoversTheYawAndArmOverABaseAndNothingElse) {
  {
    const engine::Problem p = scenario("forest-decomposition");
    const engine::FibrationTree& tree = p.tree;
    EXPECT_TRUE(FiberRestHint::restAxes(tree, 0).empty()) << "the root's children cover it";
    for (int k = 1; k <= 4; ++k) {
      const int kuka = nodeNamed(tree, "Kuka" + std::to_string(k));
      EXPECT_EQ(FiberRestHint::restAxes(tree, kuka), robotAxes(tree, kuka, 0, 2)) << "yaw and seven joints";
      EXPECT_TRUE(FiberRestHint::restAxes(tree, nodeNamed(tree, "Base" + std::to_string(k))).empty());
    }
  }
  {
    const engine::Problem p = scenario("forest-prioritization");
    const engine::FibrationTree& tree = p.tree;
    // Team4 = Team3 + Kuka4 over Team4Base = Team3 + Base4: the fiber is Kuka4's yaw and arm.
    const int team4 = nodeNamed(tree, "MobileRobotForest");
    const std::size_t kuka4 = tree.node(team4).robots.size() - 1;
    EXPECT_EQ(FiberRestHint::restAxes(tree, team4), robotAxes(tree, team4, kuka4, 2));
    // A robot the fiber adds whole (ProjectionSubspace) plans its own path: no hint.
    for (const char* whole : {"Team4Base", "Team3Base", "Team2Base", "Base1"})
      EXPECT_TRUE(FiberRestHint::restAxes(tree, nodeNamed(tree, whole)).empty()) << whole;
    for (const char* lifted : {"Team3", "Team2", "Kuka1"})
      EXPECT_EQ(FiberRestHint::restAxes(tree, nodeNamed(tree, lifted)).size(), 8u) << lifted;
  }
  // Disks, cubes, cars, airships and drones have no arm over a base: the hint never fires there,
  // so their searches are the searches without it, bit for bit.
  for (const char* name : {"multi-disks-decomposition", "multi-disks-prioritization", "cube-robots-decomposition",
                           "cube-robots-prioritization", "warehouse-decomposition", "warehouse-prioritization",
                           "airship-coordination-decomposition", "airship-coordination-prioritization",
                           "drones-in-pipe-decomposition", "drones-in-pipe-prioritization",
                           "reeds-shepp-decomposition", "reeds-shepp-prioritization"}) {
    const engine::Problem p = scenario(name);
    for (int i = 0; i < p.tree.size(); ++i)
      EXPECT_TRUE(FiberRestHint::restAxes(p.tree, i).empty()) << name << " node " << p.tree.node(i).name;
  }
}

TEST(FiberRest, HintedSamplesLieNearTheStartGoalSegmentAtTheBiasRate) {
  const engine::Problem p = scenario("forest-prioritization");
  const engine::FibrationTree& tree = p.tree;
  const int node = nodeNamed(tree, "Team2");
  const std::vector<double> start = tree.projectFromRoot(node, p.start.data());
  const std::vector<double> goal = tree.projectFromRoot(node, p.goal.data());
  const double radius = 0.1;
  const FiberRestHint hint(tree, node, start, goal, 0.5, radius);
  ASSERT_TRUE(hint.active());
  const spaces::Space& space = tree.node(node).space;
  spaces::Rng rng(fibtree::testing::testSeed());
  const int draws = 20000;
  int near_rest = 0;
  std::vector<double> q(static_cast<std::size_t>(space.storageSize())), before(q.size());
  for (int d = 0; d < draws; ++d) {
    space.sampleUniform(rng, q.data());
    before = q;
    hint.apply(rng, q.data());
    bool all_near = true;
    for (std::size_t a = 0; a < q.size(); ++a) {
      const bool rest = std::find(hint.axes().begin(), hint.axes().end(), static_cast<int>(a)) != hint.axes().end();
      if (!rest) {
        ASSERT_EQ(q[a], before[a]) << "coordinate " << a << " is not the hint's";
        continue;
      }
      // The arm and yaw start and end at 0 here: a hinted value is within the radius of 0.
      if (std::abs(q[a] - start[a]) > radius + 1e-12 || std::abs(q[a] - goal[a]) > radius + 1e-12) all_near = false;
    }
    near_rest += all_near;
  }
  // Bias 0.5 (a uniform arm lands all eight coordinates within 0.1 of rest about once in 10^8).
  EXPECT_NEAR(static_cast<double>(near_rest) / draws, 0.5, 0.02);

  const FiberRestHint off(tree, node, start, goal, 0.0, radius);
  EXPECT_FALSE(off.active());
  space.sampleUniform(rng, q.data());
  before = q;
  off.apply(rng, q.data());
  EXPECT_EQ(q, before);
}

// The premise: where the base disk (the node below) is collision-free near a pillar, the mobile
// manipulator with its arm and yaw drawn by the hint collides far less often than with a uniform
// arm, which swings up to a metre out into the pillars.
TEST(FiberRest, OverAFreeBaseAHintedArmCollidesFarLessOftenThanAUniformOne) {
  const engine::Problem p = scenario("forest-decomposition");
  const engine::FibrationTree& tree = p.tree;
  const int kuka = nodeNamed(tree, "Kuka1"), base = nodeNamed(tree, "Base1");
  engine::PlannerSettings settings;
  const auto kuka_checker = engine::detail::nodeChecker(p, tree.node(kuka), settings, 1.0);
  const auto base_checker = engine::detail::nodeChecker(p, tree.node(base), settings, 1.0);
  const FiberRestHint hint(tree, kuka, tree.projectFromRoot(kuka, p.start.data()),
                           tree.projectFromRoot(kuka, p.goal.data()), 1.0, settings.fiber_rest_radius);
  const spaces::Space& kuka_space = tree.node(kuka).space;
  const spaces::Space& base_space = tree.node(base).space;
  spaces::Rng rng(fibtree::testing::testSeed(7));
  collision::CollisionContext ctx;
  std::vector<double> b(static_cast<std::size_t>(base_space.storageSize())), q(static_cast<std::size_t>(kuka_space.storageSize()));
  int bases = 0, free_uniform = 0, free_hinted = 0;
  // Bases the disk clears but that pass within 0.2 m of a pillar's side, where the base paths
  // between the pillars run.
  auto nearPillar = [&](const double* xy) {
    for (const collision::Obstacle& o : p.world->obstacles()) {
      if (o.name.rfind("Pillar", 0) != 0) continue;
      const double dx = std::abs(xy[0] - o.pose.translation().x()), dy = std::abs(xy[1] - o.pose.translation().y());
      if (std::max(dx, dy) < 0.125 + 0.25 + 0.2) return true;
    }
    return false;
  };
  while (bases < 300) {
    base_space.sampleUniform(rng, b.data());
    if (!nearPillar(b.data()) || !base_checker->isValid(b.data(), ctx)) continue;
    ++bases;
    kuka_space.sampleUniform(rng, q.data());
    tree.insert(base, b.data(), q.data());
    free_uniform += kuka_checker->isValid(q.data(), ctx);
    hint.apply(rng, q.data());
    free_hinted += kuka_checker->isValid(q.data(), ctx);
  }
  std::printf("free manipulators over 300 free bases near pillars: uniform arm %d, hinted arm %d\n", free_uniform, free_hinted);
  EXPECT_GE(free_hinted, 270) << "the arm near rest stays inside the base's column";
  // Every state of a path must be free: per state, a uniform arm collides at least 5x as often.
  EXPECT_GE(300 - free_uniform, 5 * (300 - free_hinted));
}

}  // namespace

namespace {

// Three of forest's robots swapping round the centre pillar, each robot's arm and yaw the fiber
// over its base disk (tests/data/forest-three-robots.yaml). With the hint the prioritization
// solves within 4096 vertices per tree; without it the same seed ran 39,000 iterations in 30 s
// without solving, and ended at the vertex limit (docs/DESIGN.md, "Search tails"; the bounds
// written there as 400 and 1000 were 4096, a store's first chunk, until the bound became exact).
TEST(FiberRest, TheThreeRobotForestSwapSolvesWithinAVertexBudget) {
  scenarios::LoadOptions options;
  options.data_dir = scenarios::catalogueDir();
  const engine::Problem problem =
      scenarios::loadFile(std::string(FIBTREE_SOURCE_DIR) + "/tests/data/forest-three-robots.yaml", options);
  engine::PlannerSettings s;
  s.planner = engine::PlannerKind::FibrationRrt;
  s.threads = 1;
  s.seed = 2;
  s.time_limit_s = 600;  // the vertex budget decides, not the clock
  s.simplify = false;
  s.max_vertices = 4096;  // the bound this was measured at (a store of 400 used to hold a chunk, 4096)
  const engine::Result r = engine::solve(problem, s);
  ASSERT_TRUE(r.solved()) << engine::toString(r.status);
  EXPECT_TRUE(engine::checkPath(problem, r.path).valid);
}

}  // namespace
