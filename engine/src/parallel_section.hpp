#pragma once
// The parallel fibration's section search outside the paper's mode (issue 13, drones-in-pipe):
// the same idea as Alg. 6's parallel case (follow the children's published paths through the
// node's space), run as a resumable search within a work budget.
//   1. one synchronised pass (all robots along their paths by normalised arc length), then
//   2. robot after robot, each order chosen greedily: from where the team stands, the first
//      remaining robot that can follow its whole path while the others wait goes next; a robot
//      that is blocked is tried again after the next one has moved. Then, alternating with such
//      passes, interleaved ones: robots advance waypoint by waypoint, a blocked robot waits
//      where it got to while the others move (two lanes that cross each other's starts need
//      that). Up to max_permutations passes (the first in the children's order, then shuffled).
// Segments along which one robot moves are checked for that robot alone (and its pairs):
// MotionValidator::checkChangedMotion, the same answer as a whole-team check from a valid state,
// at 1/k of the cost for k robots. Every segment that passed stays in the tree.
// Work is counted in collision link checks (CollisionContext::link_checks) and checked between
// segments, so a slice ends within its budget plus one segment; the search then continues where
// it stopped at the next slice. Once every pass failed it starts over when the children have
// published other paths (alternatives). Internal to the engine.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

/// Threading: one caller at a time (ParallelSections hands it over with acquire/release).
class ParallelSection {
 public:
  enum class State { Running, Solved, Spent };

  /// `children`: the node's children's planners in the order of tree.node(node).children.
  ParallelSection(const FibrationTree& tree, int node, std::vector<const NodePlanner*> children, int max_orders,
                  std::uint64_t seed);

  /// Continues the search on `planner` (the node's) until the node is solved, every pass failed,
  /// `stop` trips, or `budget` link checks were spent in this call (tested between segments).
  State resume(NodePlanner& planner, collision::CollisionContext& ctx, std::uint64_t budget,
               const scheduler::StopToken* stop);

  State state() const { return state_; }
  /// Link checks spent by every resume() so far.
  std::uint64_t linkChecks() const { return spent_; }
  /// Passes begun (the synchronised one included) and how often the search started over.
  int passes() const { return passes_; }
  int restarts() const { return restarts_; }
  /// Vertices it added.
  std::size_t added() const { return added_; }

 private:
  enum class Phase { Start, Sync, Greedy, Interleaved, Final };
  void begin(const NodePlanner& planner);
  void beginGreedyPass();
  /// The pass after a failed one (or Spent): robot-by-robot and interleaved passes alternate.
  bool nextPass();
  /// One step; false when this call must end (budget, stop, solved or spent).
  bool step(NodePlanner& planner, collision::CollisionContext& ctx, const scheduler::StopToken* stop);
  /// Adds `to` (checked from the current vertex) and moves there; false when the tree is full.
  bool advance(NodePlanner& planner, const std::vector<double>& to, const scheduler::StopToken* stop);
  std::size_t publishedPaths() const;

  const FibrationTree& tree_;
  int node_;
  std::vector<const NodePlanner*> children_;
  int max_orders_;
  spaces::Rng rng_;
  State state_ = State::Running;
  Phase phase_ = Phase::Start;
  std::uint64_t spent_ = 0;
  int passes_ = 0, restarts_ = 0;
  std::size_t added_ = 0;
  std::size_t paths_seen_ = 0;  ///< children's published paths when the search (re)started

  std::vector<const PathSnapshot*> paths_;  ///< the children's latest paths at the (re)start
  std::vector<double> start_, goal_;
  std::vector<std::vector<double>> sync_;  ///< the synchronised pass's chain
  std::size_t sync_next_ = 0;
  // Greedy pass: the team stands at `base_` (robots done at their goals, the rest at their
  // starts); robot remaining_[candidate_] is on its way, at waypoint next_waypoint_ - 1.
  std::vector<int> order_, remaining_;
  std::size_t candidate_ = 0, next_waypoint_ = 1;
  VertexId base_ = 0, at_ = 0;
  std::vector<double> base_q_, q_, next_;
  // Interleaved pass: robots advance waypoint by waypoint; a blocked robot waits where it is
  // and is tried again once another robot has advanced (progress_ counts the advances).
  std::vector<std::size_t> waypoint_;
  std::vector<std::uint64_t> blocked_at_;
  std::uint64_t progress_ = 0;
  std::size_t mover_ = 0;  ///< index into order_ of the robot moving now
};

/// The parallel section searches of one solve, one per parallel node, each run by one worker at
/// a time, sharing the node's work with its RRT: a search may spend `floor` link checks plus as
/// many as the node's own expand() calls have (so neither starves the other).
/// Threading: run() is called concurrently by every worker; a node's search is held by one
/// caller at a time through a busy flag, the others return at once (no lock, no wait).
class ParallelSections {
 public:
  /// `floor_team_checks`: the budget every search gets before the node's own work counts, in
  /// checks of the node's whole team.
  ParallelSections(const FibrationTree& tree, const std::vector<std::unique_ptr<NodePlanner>>& planners,
                   int max_orders, std::uint64_t floor_team_checks, std::uint64_t seed);

  /// Whether node `id` has such a search (a parallel fibration below it).
  bool covers(int id) const { return id >= 0 && static_cast<std::size_t>(id) < slots_.size() && slots_[id] != nullptr; }
  /// What a search has done when a slice ended it (for the trace).
  struct Ended {
    bool ended = false, reached = false;
    std::size_t added = 0;  ///< vertices the search added
    double seconds = 0.0;   ///< in all its slices
  };
  /// Runs node `id`'s search on `planner` for what its budget allows now; true when it solved
  /// the node. A new `planner` for the node (a restarted root) starts a new search. `ended`
  /// (may be null) reports the search once a slice solved the node or spent its passes.
  bool run(int id, NodePlanner& planner, collision::CollisionContext& ctx, const scheduler::StopToken* stop,
           Ended* ended = nullptr);
  /// Link checks node `id`'s searches have spent (0 without one).
  std::uint64_t linkChecks(int id) const;

 private:
  struct Slot {
    std::atomic<bool> busy{false};
    const NodePlanner* planner = nullptr;  // guarded by busy
    std::unique_ptr<ParallelSection> search;
    std::atomic<std::uint64_t> spent{0};
    std::uint64_t floor = 0;
    double seconds = 0.0;  // guarded by busy
  };
  const FibrationTree& tree_;
  const std::vector<std::unique_ptr<NodePlanner>>& planners_;
  int max_orders_;
  std::uint64_t seed_;
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace fibtree::engine::detail
