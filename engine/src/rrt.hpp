#pragma once
// Internal: the bare RRT extend loop on the root space (planner "rrt"): one thread, one stream.
#include <memory>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

/// Plans with `motion` (the root's grown checker); fills status, path and counts.
void runRrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
            std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop, Result& result);

}  // namespace fibtree::engine::detail
