#pragma once
// Internal: the partial path-section search (spec A.5): follow the child's (TCP) solution path
// by lifting its waypoints and propagating towards the lifts, depth first along the path.
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/planner.hpp"
#include "node_planner.hpp"
#include "section_inputs.hpp"

namespace fibtree::engine::detail {

struct PartialSectionSettings {
  int propagation_attempts = 5;        ///< lifts tried per open state and waypoint
  double restriction_accuracy = 0.1;   ///< a propagated state must project this close to its waypoint
  int max_expansions_per_waypoint = 20;  ///< bounds the depth-first search (pops per waypoint)
  bool steer_tool_axis = true;         ///< propagate with the tool axis steered (task_steering.hpp)
  int lift_tries = 10;                 ///< lifts drawn per attempt until one is collision-free
  double waypoint_spacing = 0.05;      ///< the child's path is followed in steps of at most this (child metric)
  /// Move on at the first attempt that reaches the next waypoint; the state's other attempts
  /// are kept for when the search backtracks to it (off: all attempts at once, 5x the states).
  bool first_success = true;
};

struct PartialSectionSearch : SectionInputs {
  spaces::Rng& rng;  ///< for the lifts (IK restarts) and goal samples
  PartialSectionSettings settings = {};

  /// Runs once when the node starts; true when it reached the node's goal. Every state it
  /// reaches stays in the node's tree.
  bool run();
};

}  // namespace fibtree::engine::detail
