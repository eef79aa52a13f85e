#pragma once
// Path shortcutting for multi-robot paths that keeps the robots clear of each other.
//
// Two moves, each checked segment by segment with the planner's own motion validator (the same
// checker, robot pairs and safety margin), and kept only when the path gets shorter:
//   1. random shortcuts on the root space: two random points along the path joined straight;
//   2. per-robot partial shortcuts: between two random waypoints, one robot's coordinates are
//      interpolated straight while every other robot keeps its coordinates at each waypoint,
//      i.e. its timing (a robot that waited for another still waits).
// They run in phases, big moves first: root shortcuts, then per-robot shortcuts (teams only),
// then root shortcuts again; a phase ends when its gains flatten (max_failures attempts in a row
// without gain, or a window of attempts that gained less than flatten_gain). The whole run ends at
// its work budget (max_link_checks), max_attempts, time_limit_s or `stop`, whichever comes first.
// The first and last states never change, so the path still starts at the start and ends in the
// goal region. Lengths are in the space's metric.
//
// Threading: shortcutPath() is a pure function of its arguments (and the seed); call it from any
// thread, one context per call.
#include <cstdint>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/scheduler/stop_token.hpp"

namespace fibtree::engine {

struct ShortcutSettings {
  double time_limit_s = 1.0;  ///< wall-clock budget (also ends at `stop`)
  std::uint64_t seed = 0;
  /// A phase ends after this many attempts in a row that gained nothing.
  int max_failures = 400;
  std::uint64_t max_attempts = 1u << 20;  ///< bound independent of the clock (tests use it)
  /// Work budget in link checks (collision::CollisionContext::link_checks: a state check counts
  /// the links of the robots it checks); 0: none. Polled before each segment check and every
  /// collision::Interrupt::kInterruptStride states inside one, so a run ends within
  /// max_link_checks + (kInterruptStride + 1) x the team's links; a segment cut short counts as
  /// invalid.
  std::uint64_t max_link_checks = 0;
  /// A phase ends when `flatten_window` attempts in a row shortened the path by less than
  /// `flatten_gain` x its length (0: no such end).
  int flatten_window = 100;
  double flatten_gain = 0.002;
};

struct ShortcutResult {
  std::vector<std::vector<double>> path;
  double length_before = 0.0, length_after = 0.0;
  double seconds = 0.0;
  std::uint64_t attempts = 0, accepted = 0;
  std::uint64_t state_checks = 0, link_checks = 0;  ///< the work spent (see max_link_checks)
};

/// Length of a path of states in the space's metric.
double pathLength(const spaces::Space& space, const std::vector<std::vector<double>>& path);

/// Shortens `path` (valid under `motion`); see the file comment. Paths of fewer than 3 states are
/// returned as they are.
ShortcutResult shortcutPath(const collision::MotionValidator& motion, std::vector<std::vector<double>> path,
                            const ShortcutSettings& settings, const scheduler::StopToken* stop = nullptr);

}  // namespace fibtree::engine
