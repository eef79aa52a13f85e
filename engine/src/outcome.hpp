#pragma once
// Internal: the rules every planner shares for how an unsolved solve ends, the memory budget, and
// the search trees a solve hands back.
#include <memory>
#include <vector>

#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

/// Status, goal distance and path of a solve that ended unsolved for `reason`, from the path to
/// the tree's vertex nearest the goal (`path_goal_distance` from the goal; may be empty). A
/// timeout that got nearer the goal than the start is Approximate; a bound keeps its status and
/// hands back the path; a cancel returns no path (the caller asked for none).
void finishUnsolved(scheduler::StopReason reason, std::vector<std::vector<double>> path, double path_goal_distance,
                    double start_goal_distance, Result& result);
/// The same for a fibtree root planner.
void finishUnsolved(const NodePlanner& root, const Problem& problem, scheduler::StopReason reason, Result& result);

/// The budget all trees of one solve share; null when settings.max_memory_mb is unset.
std::shared_ptr<MemoryBudget> makeBudget(const PlannerSettings& settings);

/// Up to `max_vertices` vertices of `store` (every stride-th) for Result::search_trees; the store
/// must be settled (no adds running).
/// `state_size`: the states' leading doubles to keep (a keyed node stores its keys after them).
SearchTree keepSearchTree(const TreeStore& store, int node, std::size_t max_vertices, int state_size);

}  // namespace fibtree::engine::detail
