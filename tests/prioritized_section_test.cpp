// The prioritized sequential section search (engine/src/prioritized_section.cpp; issue 13,
// drones-in-pipe-prioritization): the new robot planned along the base robots' path.
#include <gtest/gtest.h>

#include <cmath>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "node_planner.hpp"
#include "node_planner_fixture.hpp"
#include "prioritized_section.hpp"
#include "section_search.hpp"
#include "test_seed.hpp"

namespace fibtree {
namespace {

using engine::detail::PrioritizedSection;

// Two disks (radius 0.3) in a 10 x 10 room crossed by two walls with gaps at opposite ends
// (y = -1: gap x > 3.5; y = 1: gap x < -3.5). A drives along y = 3.2 from x = -4 to 4; B goes
// from (0, -3) to (0, 3), through both gaps: no straight move of B gets past either wall.
engine::Problem zigzag() {
  return scenarios::loadText(R"(name: Zigzag
obstacles:
  WallLow:  {name: WallLow, type: box, position: [-0.75, -1, 1.25], size: [8.5, 0.3, 2.5]}
  WallHigh: {name: WallHigh, type: box, position: [0.75, 1, 1.25], size: [8.5, 0.3, 2.5]}
robots:
  All: {name: MultiRobot, robots: [A, B], root: True}
  A: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5]}
  B: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5]}
problem:
  start: {type: joint, config: [-4, 3.2, 0, -3]}
  goal: {type: joint, config: [4, 3.2, 0, 3], threshold: 0.1}
)",
                             "zigzag");
}

// The prioritization tree (root {A, B} over A), A solved by its straight path in eight pieces.
struct Fixture {
  engine::Problem problem;
  engine::FibrationTree tree;
  std::vector<std::unique_ptr<engine::NodePlanner>> planners;
  Fixture() : problem(zigzag()), tree(engine::buildTree(problem, engine::TreeChoice::Prioritization)) {
    planners.resize(tree.size());
    for (int i = tree.size() - 1; i >= 0; --i)
      planners[i] = fibtree::testing::makeNodePlanner(problem, tree, i, i == 0 ? problem.goal_threshold : 0.05, i != 0);
    collision::CollisionContext ctx;
    const auto from = tree.projectFromRoot(1, problem.start.data());
    const auto to = tree.projectFromRoot(1, problem.goal.data());
    std::vector<std::vector<double>> pieces;
    for (int k = 1; k <= 8; ++k) {
      pieces.push_back(from);
      for (std::size_t d = 0; d < from.size(); ++d) pieces.back()[d] += (to[d] - from[d]) * k / 8.0;
    }
    bool reached = false;
    planners[1]->addChain(0, pieces, ctx, &reached);
    EXPECT_TRUE(reached);
  }
  engine::NodePlanner& root() { return *planners[0]; }
  const engine::NodePlanner& child() const { return *planners[1]; }
};

TEST(PrioritizedSection, PlansTheNewRobotAlongTheBasePathWhereTheStraightFiberMoveFails) {
  const std::uint64_t seed = fibtree::testing::testSeed(5);
  {
    Fixture f;
    ASSERT_EQ(f.tree.size(), 2);
    ASSERT_EQ(f.tree.kindBelow(0), engine::FibrationKind::Sequential);
    // Alg. 6: fiber first and fiber last both move B straight into a wall.
    engine::PlannerSettings settings;
    spaces::Rng rng(seed);
    collision::CollisionContext ctx;
    EXPECT_FALSE((engine::detail::SectionSearch{f.tree, 0, f.root(), {&f.child()}, settings, rng, ctx}.run()));
    EXPECT_FALSE(f.root().solved());
  }
  Fixture f;
  ASSERT_TRUE(PrioritizedSection::applies(f.tree, 0));
  EXPECT_EQ(PrioritizedSection::newRobots(f.tree, 0), (std::vector<char>{0, 1}));  // B only
  spaces::Rng rng(seed);
  collision::CollisionContext ctx;
  PrioritizedSection search{{f.tree, 0, f.root(), f.child(), ctx, nullptr}, rng};
  search.settings.iterations = 3000;
  ASSERT_TRUE(search.run()) << "after " << search.iterations_run << " iterations, " << f.root().vertices() << " vertices";
  EXPECT_LE(search.iterations_run, 3000u);
  ASSERT_TRUE(f.root().solved());
  const auto path = f.root().path();
  EXPECT_EQ(path.front(), f.problem.start);
  EXPECT_LE(f.problem.space.distance(path.back().data(), f.problem.goal.data()), f.problem.goal_threshold);
  const auto check = engine::checkPath(f.problem, path);  // every robot, pairs, at 10x the resolution
  EXPECT_TRUE(check.valid) << check.reason;
  // A follows its own path and never goes back (its x only grows, along y = 3.2), while B passes
  // both gaps: right of x = 3.5 at y = -1, left of x = -3.5 at y = 1.
  bool right_gap = false, left_gap = false;
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_NEAR(path[k][1], 3.2, 1e-9);
    if (k > 0) {
      EXPECT_GE(path[k][0], path[k - 1][0] - 1e-9) << "A went back at state " << k;
    }
    right_gap = right_gap || (path[k][3] > -1.2 && path[k][3] < -0.8 && path[k][2] > 3.5);
    left_gap = left_gap || (path[k][3] > 0.8 && path[k][3] < 1.2 && path[k][2] < -3.5);
  }
  // Segments may jump over the walls' bands; test the crossings themselves.
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (const double wall : {-1.0, 1.0}) {
      const double y0 = path[k - 1][3], y1 = path[k][3];
      if ((y0 - wall) * (y1 - wall) >= 0.0) continue;
      const double x = path[k - 1][2] + (path[k][2] - path[k - 1][2]) * (wall - y0) / (y1 - y0);
      if (wall < 0) right_gap = right_gap || x > 3.5;
      else left_gap = left_gap || x < -3.5;
      EXPECT_TRUE(wall < 0 ? x > 3.5 : x < -3.5) << "B crosses y = " << wall << " at x = " << x;
    }
  }
  EXPECT_TRUE(right_gap);
  EXPECT_TRUE(left_gap);
}

TEST(PrioritizedSection, FreesTheRobotsTheFiberCompletesAndOnlyThose) {
  const engine::Problem p = scenarios::loadFile(scenarios::resolve("drones-in-pipe-prioritization"));
  const engine::FibrationTree tree = engine::buildTree(p, engine::TreeChoice::Scenario);
  int applied = 0;
  for (int i = 0; i < tree.size(); ++i) {
    const auto& node = tree.node(i);
    const std::vector<char> fresh = PrioritizedSection::newRobots(tree, i);
    if (tree.isLeaf(i)) {
      EXPECT_FALSE(PrioritizedSection::applies(tree, i)) << node.name;
      continue;
    }
    // Team_k and Team_kSphere: the last robot (drone k over its sphere, or sphere k) is new.
    const std::size_t k = node.robots.size();
    if (k == 1) {  // Drone1 over Sphere1: nothing follows a path
      EXPECT_FALSE(PrioritizedSection::applies(tree, i)) << node.name;
      continue;
    }
    EXPECT_TRUE(PrioritizedSection::applies(tree, i)) << node.name;
    for (std::size_t r = 0; r < k; ++r) EXPECT_EQ(fresh[r], r + 1 == k ? 1 : 0) << node.name << " robot " << r;
    ++applied;
  }
  EXPECT_EQ(applied, 30);
}

}  // namespace
}  // namespace fibtree
