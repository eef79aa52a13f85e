#pragma once
// Internal: Fibration-RRT (Alg. 1-6) over a fibration tree, driven by the central scheduler.
#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

/// The checker of one tree node: its robots (grown by the solve's safety margin) against the world
/// and each other.
std::shared_ptr<const collision::ValidityChecker> nodeChecker(const Problem& problem, const FibrationNode& node,
                                                              const PlannerSettings& settings, double margin_scale);

/// Plans over `tree` (node 0 = the problem's root space); fills status, path, counts and per-node stats.
void runFibrationRrt(const Problem& problem, const FibrationTree& tree, const PlannerSettings& settings,
                     const ResolvedSettings& resolved, scheduler::StopToken& stop, Result& result);

}  // namespace fibtree::engine::detail
