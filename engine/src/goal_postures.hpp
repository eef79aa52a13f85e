#pragma once
// Internal: TCP schedules towards collision-free goal postures, for a node over task-space arms
// (issue 11, fixed-on-wall; docs/DESIGN.md "Partial fibrations", "Goal-posture schedules"). Not in
// the paper's mode.
//
// Where the arms' TCP lines cross, two independent IK lifts of the goal TCPs are rarely both
// free (about 1 in 230 on the Wall), and a root tree grown from the start never reaches the few
// postures that are. An attempt here first finds one collision-free goal state (arm after arm,
// each lift checked alone by its arm node's checker, then together), then moves the TCPs on a
// schedule that avoids the crossing: one arm at a time, in every order, then all together. Each
// waypoint (at most `waypoint_spacing` apart) is lifted near the goal state's posture, so the
// null-space pull carries the moving arm's elbow into its goal configuration on the way; a held
// arm keeps its joints. Every state reached stays in the node's tree (a propagation iterate,
// checked, TCPs in their boxes), so an attempt that ends short still leaves the RRT vertices
// near the goal's postures.
//
// Threading: one attempt at a time per node (the caller serialises); uses the caller's Rng and
// collision context.
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

struct GoalPostureSettings {
  int goal_rounds = 40;         ///< rounds per attempt to find a free goal state (each arm lifted until free alone)
  int arm_lift_tries = 10;      ///< lifts of one arm's goal TCP per round until one is free alone
  double waypoint_spacing = 0.05;  ///< m, of the moving arms' TCPs (summed) between waypoints
  double accuracy = 0.01;       ///< a propagation's end must have its moving TCPs this close (summed, m)
  /// Lifts per waypoint near: the goal posture, the current one, halfway, random blends perturbed.
  int attempts_per_waypoint = 12;
  double perturbation = 0.3;    ///< rad, of the third and later attempts' seed postures
  int max_orders = 6;           ///< one-arm-at-a-time orders tried per goal state
  int detours = 8;              ///< schedules per goal state whose first arm steps aside first
  double via_radius = 0.25;     ///< m, how far (per coordinate) it may step aside
};

struct GoalPostureSchedules {
  const FibrationTree& tree;
  int node;
  NodePlanner& planner;
  /// The node's children (arm nodes, each over one TCP node): their checkers test one arm alone.
  std::vector<const NodePlanner*> children;
  /// The TCP target of each child (the problem's goal projected onto its TCP node).
  std::vector<std::vector<double>> targets;
  spaces::Rng& rng;
  collision::CollisionContext& ctx;
  const scheduler::StopToken* stop = nullptr;
  GoalPostureSettings settings = {};

  /// Whether the search applies to `node`: two or more children, each an arm node whose one
  /// child is a task-space image, and a task-space steering on the node.
  static bool applies(const FibrationTree& tree, int node, const NodePlanner& planner);

  /// One attempt (one goal state, all its schedules). True when the node reached its goal.
  /// `free_goal` reports whether a collision-free goal state was found.
  bool attempt(bool* free_goal = nullptr);

 private:
  bool findGoalState(std::vector<double>& goal);
  /// Arms that move together, each on a straight TCP line to its coordinates of `tcp`.
  struct Phase {
    std::vector<int> arms;
    std::vector<double> tcp;
  };
  bool follow(const std::vector<double>& goal, const std::vector<Phase>& phases);
  /// Whether the segment a-b is valid at 10x the planner's resolution (as checkPath checks it).
  bool clearAtTenTimesTheResolution(const double* a, const double* b) const;
};

}  // namespace fibtree::engine::detail
