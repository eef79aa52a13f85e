#pragma once
// Internal: what solve() decides once and hands to every planner (settings resolved against the
// scenario's planner_settings and the defaults, the safety margin used, the checkers built).
#include <memory>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/settings.hpp"

namespace fibtree::engine::detail {

/// The optional settings with their values decided: caller, then scenario, then default.
struct ResolvedSettings {
  double range = 0.0;  ///< the root's range (nodes below use 0.2 x their own extent)
  double goal_bias = defaults::kGoalBias;
  GoalMode goal_mode = defaults::kGoalMode;
  scheduler::Selector selector = defaults::kSelector;
  bool section_search = defaults::kSectionSearch;
  /// The safety margin the planners check with: 1 full, 0.5 or 0.25 when the start or goal lies
  /// within the full margin, 0 for none (safety_margin off, or no smaller margin fits either).
  double margin_scale = 0.0;
};

}  // namespace fibtree::engine::detail
