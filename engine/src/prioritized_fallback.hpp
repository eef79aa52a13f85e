#pragma once
// Internal: a prioritized chain that takes over part of a stalled parallel root's work (issue 13,
// docs/DESIGN.md "Search tails"). When the root of a parallel fibration (a decomposition) has not
// solved after `after_iterations` of its own iterations, every other quantum the scheduler gives
// the root goes to a chain of sequential fibrations over the root's children instead:
//   chain 0 = the root's space (all children), chain j = children 0..k-1-j, chain k-1 = child 0.
// The chain's last node *is* the decomposition's child 0 (its planner is shared, not copied), and
// each chain node's fiber (child k-1-j's robots) is drawn from that child's own tree and paths
// with probability `fiber_hint`, else uniformly: the leaves' work is shared, and the uniform draw
// keeps the chain as complete as the paper's prioritization tree. A sequential fibration lets the
// robot it adds move anywhere while the ones below follow their plan, which is what a swap (one
// robot's goal is another's start) needs and what no robot order of the parallel section search
// or restriction around the leaf paths gives. Where Alg. 6's sequential section of a chain node
// fails, the node runs the prioritized section search (the added robot planned along the chain
// below, its hinted samples drawn from its own decomposition node), as the tree's own sequential
// nodes do. The first root to solve, either one, ends the solve.
//
// Threading: quantum() is called by any worker at once (each with its own Rng and context); the
// planners are the lock-free NodePlanners, the chain's scheduler is the thread-safe Scheduler.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/quantum_sizer.hpp"
#include "fibtree/scheduler/scheduler.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "node_planner.hpp"
#include "prioritized_section.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

class PrioritizedFallback {
 public:
  /// Whether `tree` has a root the chain can stand in for: a parallel root (no partial edges)
  /// whose children together cover every root coordinate.
  static bool applies(const FibrationTree& tree);

  /// `planners` are the decomposition's (index = tree node); `root_setup` the root's setup;
  /// `t0` the solve's start (the chain nodes' first-solution times count from it).
  PrioritizedFallback(const Problem& problem, const FibrationTree& tree,
                      const std::vector<std::unique_ptr<NodePlanner>>& planners, const NodeSetup& root_setup,
                      const PlannerSettings& settings, const ResolvedSettings& resolved,
                      std::chrono::steady_clock::time_point t0);

  /// True when the root's quantum should go to the chain, once the caller found the root stalled
  /// (its iteration threshold spent, or no gain for a while): every other call, so the root keeps
  /// half its share.
  bool takeQuantum();
  /// The same for a quantum of one of the root's solved children (a count of their own).
  bool takeChildQuantum() { return child_offers_.fetch_add(1, std::memory_order_relaxed) % 2 == 1; }
  /// Runs one quantum on a chain node chosen by importance; trips `stop` with Solved when the
  /// chain's root solves.
  void quantum(spaces::Rng& rng, collision::CollisionContext& ctx, ExtendScratch& scratch, scheduler::StopToken& stop);

  bool solved() const { return owned_.front()->solved(); }
  const NodePlanner& root() const { return *owned_.front(); }
  /// The chain's own nodes (not the shared child), root first, for the result's counts.
  std::vector<NodeStats> stats() const;
  std::size_t treeBytes() const;
  int size() const { return chain_.size(); }

 private:
  NodePlanner& planner(int j) const;
  void noteSolved(int j, scheduler::StopToken& stop);
  /// A run of the prioritized section search on chain node j, if PrioritizedRuns' rule allows one.
  void prioritizedSection(int j, spaces::Rng& rng, collision::CollisionContext& ctx, scheduler::StopToken& stop);

  /// A chain node's prioritized section runs (prioritized_section.hpp): the new robot is the
  /// decomposition child the node adds, and its hinted samples come from that child's own plan.
  struct Prioritized {
    std::function<void(spaces::Rng&, double*, double*)> new_robot_hint;
    PrioritizedRuns runs;
  };

  FibrationTree chain_;
  const NodePlanner* shared_leaf_;
  std::vector<std::unique_ptr<NodePlanner>> owned_;  ///< chain nodes 0..k-2
  std::vector<std::unique_ptr<Prioritized>> prioritized_;  ///< per owned node; null where it does not apply
  std::unique_ptr<scheduler::Scheduler> sched_;
  std::unique_ptr<scheduler::QuantumSizer> sizer_;
  const PlannerSettings& settings_;
  bool section_search_;
  std::atomic<std::uint64_t> offers_{0};
  std::atomic<std::uint64_t> child_offers_{0};
  std::unique_ptr<std::atomic<std::uint64_t>[]> quanta_;
  std::unique_ptr<std::atomic<bool>[]> started_;
  std::unique_ptr<std::atomic<double>[]> solved_at_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace fibtree::engine::detail
