#pragma once
// Internal: Task-RRT (planner "task-rrt"), the paper's task-space baseline (the authors' RRTtask):
// an RRT on the root alone whose samples are IK lifts of TCP points drawn in each arm's box and
// whose extend step is the Jacobian propagation of task_steering.hpp. One thread, one stream.
#include <memory>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

/// Plans with `motion` (the root's grown checker); fills status, path, counts and one NodeStats
/// whose lift counters are the sampler's IK attempts and failures. Status InvalidInput when the
/// problem has no task-space arm (no ProjectionTaskSpace edge).
void runTaskRrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop, Result& result);

}  // namespace fibtree::engine::detail
