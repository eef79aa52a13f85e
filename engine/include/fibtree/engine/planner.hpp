#pragma once
// The planner front door: a problem and settings in, a result out.
//
//   fibtree::engine::PlannerSettings settings{.planner = PlannerKind::FibrationRrt, .seed = 7};
//   fibtree::engine::Result result = fibtree::engine::solve(problem, settings);
//
// Threading: solve() may be called from several threads at once on the same Problem (each call
// owns its trees); the caller's `stop` may be shared by any number of concurrent solves and
// tripped from any thread to cancel them all. solve() only reads it.
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"

namespace fibtree::engine {

/// The status of a solve that ended unsolved for `reason` (cancelled, vertex or memory limit, else
/// timeout). A timeout whose tree got closer to the goal is reported as Approximate instead.
Status statusOnStop(scheduler::StopReason reason);

/// Solves the problem. The solve stops when it is solved, at its time limit, at a bound, or when
/// `stop` (optional, only read) trips: then the status is Cancelled (TimeLimit if the caller's
/// token tripped by its own deadline). Never throws: bad input gives InvalidInput with a message
/// naming the field, a bug inside gives InternalError.
Result solve(const Problem& problem, const PlannerSettings& settings, const scheduler::StopToken* stop = nullptr);

}  // namespace fibtree::engine
