#pragma once
// Internal: the bare RRT extend loop on the root space (planner "rrt"): one thread, one stream;
// task-rrt grows its one tree the same way (task_rrt.cpp).
#include <memory>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "node_planner.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

/// Plans with `motion` (the root's grown checker); fills status, path and counts.
void runRrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
            std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop, Result& result);

/// What every single-tree planner on the root space sets alike: start, goal, range, goal bias, limits.
NodeSetup rootTreeSetup(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                        std::shared_ptr<const collision::MotionValidator> motion);

/// Grows `node` on one stream until it solves or `stop` trips, then fills the result: counts,
/// the kept search tree, and the path or the unsolved outcome.
void growRootTree(NodePlanner& node, const Problem& problem, const PlannerSettings& settings,
                  scheduler::StopToken& stop, Result& result);

}  // namespace fibtree::engine::detail
