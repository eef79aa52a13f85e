#pragma once
// Internal: the shortcutting step of solve() (engine/shortcut.hpp does the work).
#include <chrono>

#include "fibtree/engine/planner.hpp"
#include "fibtree/engine/shortcut.hpp"

namespace fibtree::engine::detail {

/// Sets the result's path lengths; for a solved result (and settings.simplify, not the paper's
/// mode) shortens its path: 1500 attempts at most (300 in a row without gain end it), within
/// settings.simplify_time_s if set, `deadline` and the caller's token; keeps the planner's path in
/// raw_path. Never writes to `caller`. Without simplify_time_s the result is a function of the
/// seed (unless the deadline cuts it).
void shortenSolvedPath(const PlannerSettings& settings, const collision::MotionValidator& motion,
                       std::chrono::steady_clock::time_point started, std::chrono::steady_clock::time_point deadline,
                       const scheduler::StopToken* caller, Result& result);

}  // namespace fibtree::engine::detail
