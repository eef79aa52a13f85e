#pragma once
// Internal: the shortcutting step of solve() (engine/shortcut.hpp does the work).
#include <chrono>
#include <cstdint>

#include "fibtree/engine/planner.hpp"
#include "fibtree/engine/shortcut.hpp"

namespace fibtree::engine::detail {

// Shortcut budgets (issue 13, docs/DESIGN.md "Shortcutting the result"), in link checks
// (collision::CollisionContext::link_checks), so that a seed keeps its result.
/// The result: this share of the search's link checks, at least the floor x the team's links
/// (that many state checks of the whole team) and one pass over the path; within kResultShortcutMaxAttempts (phases end after kResultShortcutMaxFailures
/// attempts in a row without gain).
inline constexpr double kResultShortcutShare = 0.05;
inline constexpr std::uint64_t kResultShortcutFloorStateChecks = 200;
inline constexpr std::uint64_t kResultShortcutMaxAttempts = 1500;
inline constexpr int kResultShortcutMaxFailures = 300;
/// A node below a parallel fibration shortcuts each path it publishes within this share of its
/// subtree's search link checks so far, clamped to [floor, cap] x its links (state checks).
inline constexpr double kChildShortcutShare = 2.0;
inline constexpr std::uint64_t kChildShortcutFloorStateChecks = 500;
inline constexpr std::uint64_t kChildShortcutCapStateChecks = 20000;

/// The link checks of one pass over `path` checking the robots each segment moves (as the
/// shortcutter checks its segments).
std::uint64_t pathLinkChecks(const collision::MotionValidator& motion, const std::vector<std::vector<double>>& path);
/// The result shortcut's work budget for a search that did `result`'s checks on a team of `links`
/// links, whose path takes `path_link_checks` to check once: at least that one pass.
std::uint64_t resultShortcutBudget(const Result& result, std::size_t links, std::uint64_t path_link_checks);
/// A child shortcut's work budget for a node whose search did `node_link_checks` so far.
std::uint64_t childShortcutBudget(std::uint64_t node_link_checks, std::size_t links);

/// Sets the result's path lengths; for a solved result (and settings.simplify, not the paper's
/// mode) shortens its path: within settings.simplify_time_s if set (wall clock), else within
/// resultShortcutBudget (work); always within kResultShortcutMaxAttempts, `deadline` and the
/// caller's token; keeps the planner's path in raw_path. Never writes to `caller`. Without
/// simplify_time_s the result is a function of the seed (unless the deadline cuts it).
void shortenSolvedPath(const PlannerSettings& settings, const collision::MotionValidator& motion,
                       std::chrono::steady_clock::time_point started, std::chrono::steady_clock::time_point deadline,
                       const scheduler::StopToken* caller, Result& result);

}  // namespace fibtree::engine::detail
