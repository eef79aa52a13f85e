#pragma once
// Internal: the prioritized-planning step as a sequential section search (issue 13,
// drones-in-pipe-prioritization; docs/DESIGN.md "Search tails").
//
// Alg. 6's sequential section moves the fiber straight (fiber first or last) and side-steps at
// random; where the new robot must thread a maze (a drone through five grates) every such
// section fails, and the node's RRT then finds the robot's way from scratch while every
// iteration also moves the robots below. This search keeps the robots the child planned on the
// child's path and plans the others (the "new" robots: each robot with a fiber coordinate, all
// of its coordinates) along it: an RRT over (s, q_new), where s is the arc-length fraction along
// the child's path, s never decreases along an edge (the base robots never go back; s constant
// is waiting: a vertex ahead of a sample's s extends towards its q_new at its own s), and q_new
// is free. A state lifts as the child's path at s with q_new written over
// the new robots' coordinates. With probability `hint`, q_new is drawn near the child's own
// values at s (where the child reduced the robot, e.g. to a sphere, the robot's position on the
// sphere's path) and, for coordinates the child does not have, near the node's start-goal
// segment; else uniformly. An edge is cut at the child's waypoints, so that the base robots move
// on the child's segments exactly, and only the new robots are checked along it (against the
// world and the base robots; MotionValidator::checkMotionOf): the base robots' motion among
// themselves is the child's, checked there. Every state that passed stays in the node's tree.
//
// Threading: run() on one thread with its own context; the node's tree may grow concurrently
// (NodePlanner::addCheckedState is the lock-free insert).
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/settings.hpp"
#include "node_planner.hpp"
#include "section_inputs.hpp"

namespace fibtree::engine::detail {

struct PrioritizedSectionSettings {
  std::uint64_t iterations = 2000;  ///< RRT iterations of the search (its work bound)
  double hint = 0.5;                ///< share of samples near the child's values at s
  double hint_radius = 0.1;         ///< box half-width of those samples
  double goal_bias = 0.1;           ///< share of samples at (1, the node's goal)
};

struct PrioritizedSection : SectionInputs {
  spaces::Rng& rng;
  PrioritizedSectionSettings settings = {};
  /// The child's path to follow (one of its published paths); null: its first.
  const PathSnapshot* base_path = nullptr;
  /// Where the new robots have a plan of their own that the child does not hold (a prioritized
  /// chain over a decomposition: the robot's own node), the hinted samples draw their values from
  /// it instead of the start-goal segment: called with a node state, it overwrites the new
  /// robots' coordinates (`scratch` holds a node state). Called on the search's thread.
  std::function<void(spaces::Rng&, double* state, double* scratch)> new_robot_hint = nullptr;

  /// Robots of `node` planned anew: those with a fiber coordinate, and those the child does not
  /// hold as they are (the same model on the same coordinates). One flag per robot.
  static std::vector<char> newRobots(const FibrationTree& tree, int node);
  /// Whether the search applies: a sequential (index) edge with new robots and at least one
  /// robot that follows the child's path.
  static bool applies(const FibrationTree& tree, int node);

  /// Runs the search once (the child's path must be published); true when it reached the
  /// node's goal (the node is then solved).
  bool run();

  /// Iterations the last run() spent (set by run()).
  std::uint64_t iterations_run = 0;
};

/// When a node runs the search, the one rule for the tree's own sequential nodes and the
/// prioritized chain's: in runs of a fixed budget, up to one per worker at a time (independent
/// runs; the first to reach the goal solves the node), each over the next of the child's published
/// paths, and a fresh run only while the failed ones have spent at most 4x the node's own RRT
/// work in link checks (the RRT keeps a fifth: a base path the new robots cannot follow at all is
/// left to the node's restriction sampling).
/// Threading: tryRun() from any worker at once; one object per node.
class PrioritizedRuns {
 public:
  /// One run on `inputs.planner` over the child's next published path, if the rule allows one
  /// now; whether it reached the node's goal, or nothing when no run was due.
  std::optional<bool> tryRun(const SectionInputs& inputs, spaces::Rng& rng, const PlannerSettings& settings,
                             const std::function<void(spaces::Rng&, double*, double*)>& new_robot_hint = nullptr);

 private:
  std::atomic<int> running_{0};
  std::atomic<std::uint64_t> runs_{0}, spent_{0};  ///< runs begun; link checks of the failed ones
};

}  // namespace fibtree::engine::detail
