#pragma once
// Internal: Fibration-RRT (Alg. 1-6) over a fibration tree, driven by the central scheduler.
#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/planner.hpp"

namespace fibtree::engine::detail {

/// Plans over `tree` (node 0 = the problem's root space); fills status, path, counts and per-node stats.
void runFibrationRrt(const Problem& problem, const FibrationTree& tree, const PlannerSettings& settings,
                     double root_range, double goal_bias, scheduler::StopToken& stop, Result& result);

}  // namespace fibtree::engine::detail
