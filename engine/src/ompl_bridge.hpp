#pragma once
// Internal: OMPL's planners on a fibtree Problem (implemented in ompl_bridge.cpp).
#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

/// Runs OMPL's geometric RRT on the problem with the same validity checker, metric, motion
/// resolution, range and goal bias as fibtree's planners; fills `result` (status, path, counts).
void solveWithOmplRrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                      std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop,
                      Result& result);

}  // namespace fibtree::engine::detail
