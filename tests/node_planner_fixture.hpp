#pragma once
// A NodePlanner for one node of a fibration tree, built as the engine builds one, for tests that
// drive node planners by hand (tests/fibration_test.cpp, tests/parallel_section_test.cpp).
// Needs engine/src on the include path.
#include <memory>
#include <utility>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/problem.hpp"
#include "node_planner.hpp"

namespace fibtree::testing {

/// Node `i` of `tree`: its robots against the problem's world, a ball goal of radius `threshold`
/// around the projected root goal, range 0.2 x the node space's extent.
inline std::unique_ptr<engine::NodePlanner> makeNodePlanner(const engine::Problem& p, const engine::FibrationTree& tree,
                                                           int i, double threshold, bool stop_when_solved) {
  const auto& node = tree.node(i);
  std::vector<collision::RobotPlacement> placements;
  for (std::size_t r = 0; r < node.robots.size(); ++r) placements.push_back({node.robots[r].model, node.state_offsets[r]});
  auto checker = std::make_shared<collision::ValidityChecker>(node.space, p.world, placements);
  engine::NodeSetup setup;
  setup.motion = std::make_shared<collision::MotionValidator>(checker);
  setup.start = tree.projectFromRoot(i, p.start.data());
  setup.goal = std::make_shared<engine::BallGoal>(checker->space(), tree.projectFromRoot(i, p.goal.data()), threshold);
  setup.range = 0.2 * node.space.maxExtent();
  setup.stop_when_solved = stop_when_solved;
  return std::make_unique<engine::NodePlanner>(std::move(setup));
}

}  // namespace fibtree::testing
