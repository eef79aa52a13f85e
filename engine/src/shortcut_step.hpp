#pragma once
// Internal: the shortcutting step of solve() (engine/shortcut.hpp does the work).
#include <chrono>

#include "fibtree/engine/planner.hpp"
#include "fibtree/engine/shortcut.hpp"

namespace fibtree::engine::detail {

/// Sets the result's path lengths; for a solved result (and settings.simplify, not the paper's
/// mode) shortens its path within its budget (settings.simplify_time_s, else 10 % of the time since
/// `started`, in [0.05, 1] s), `deadline` and the caller's deadline, keeping the planner's path in
/// raw_path. Never writes to `caller`.
void shortenSolvedPath(const PlannerSettings& settings, const collision::MotionValidator& motion,
                       std::chrono::steady_clock::time_point started, std::chrono::steady_clock::time_point deadline,
                       const scheduler::StopToken* caller, Result& result);

}  // namespace fibtree::engine::detail
