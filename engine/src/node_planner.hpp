#pragma once
// PlanNode: the RRT of one fibration-tree node over a shared, lock-free tree. Internal to the engine.
//
// Threading: expand() may run on several threads at once (each with its own Rng, context and
// scratch); they share the tree store and the nearest-neighbour index. The first solution path
// is published once as an immutable snapshot that other nodes' samplers read without locks.
#include <array>
#include <atomic>
#include <memory>
#include <vector>

#include <tbb/cache_aligned_allocator.h>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/partial_map.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "fibtree/spaces/rng.hpp"

namespace fibtree::engine {

struct Problem;
class NodePlanner;

/// Makes long motion checks give up once `stop` trips (its deadline included); `stop` must
/// outlive every check made with the context.
inline collision::Interrupt interruptOn(const scheduler::StopToken& stop) {
  return {[](const void* token) { return static_cast<const scheduler::StopToken*>(token)->stopRequested(); }, &stop};
}

/// Per-worker buffers, allocated once so that the extend loop never touches the heap. Cache-line
/// aligned and padded: the workers write theirs on every iteration, and small heap blocks of two
/// workers allocated one after the other would otherwise share cache lines (false sharing).
struct ExtendScratch {
  using Buffer = std::vector<double, tbb::cache_aligned_allocator<double>>;
  Buffer sample, extended, child;
  std::vector<double> chain;  ///< steered extensions (Steering::steer), grown once to its largest
  std::uint64_t distance_evaluations = 0;  ///< by nearest queries: a deterministic work count
  void fit(int state_size, int child_size = 0) {
    sample.resize(state_size);
    extended.resize(state_size);
    child.resize(std::max(child_size, state_size));
  }
};

/// New vertices of one deterministic quantum, held back until the round's merge. A parent >= 0
/// is a vertex of the tree; -(k + 1) is the k-th vertex of this buffer.
struct ExpandBuffer {
  std::vector<double> states;
  std::vector<double> keys;  ///< the states' nearest-neighbour keys (NodeSetup::nearest_key)
  std::vector<std::int64_t> parents;
  std::vector<VertexId> merged_ids;
  std::size_t size() const { return parents.size(); }
  void clear() {
    states.clear();
    keys.clear();
    parents.clear();
    merged_ids.clear();
  }
};

/// Where a node's random states come from. Threading: const and called concurrently.
class NodeSampler {
 public:
  virtual ~NodeSampler() = default;
  /// Writes one state into `out`; `scratch` holds at least the largest child state.
  virtual void sample(spaces::Rng& rng, double* out, double* scratch) const = 0;
  /// The same for samplers that may reject (a failed lift through a partial edge): false means
  /// no sample this iteration.
  virtual bool sampleOrReject(spaces::Rng& rng, double* out, double* scratch) const {
    sample(rng, out, scratch);
    return true;
  }
};

/// An extend step other than the straight segment: the states a controller reaches from `from`
/// towards `to` (task-space propagation), each one valid and each segment from `from` on
/// checked. Appends them to `out` (flattened node states); appends nothing when it cannot move.
/// Threading: const and called concurrently.
class Steering {
 public:
  virtual ~Steering() = default;
  virtual void steer(const double* from, const double* to, collision::CollisionContext& ctx,
                     std::vector<double>& out) const = 0;
};

/// A node's goal region. Threading: const and called concurrently.
class GoalRegion {
 public:
  virtual ~GoalRegion() = default;
  virtual bool satisfied(const double* q) const = 0;
  /// A goal state to steer towards (the goal bias).
  virtual void sampleGoal(spaces::Rng& rng, double* out) const = 0;
  /// How far q is from the region (0 inside); used for approximate results.
  virtual double distance(const double* q) const = 0;
};

/// The ball of `threshold` around one state, in the space's metric.
class BallGoal final : public GoalRegion {
 public:
  BallGoal(const spaces::Space& space, std::vector<double> goal, double threshold)
      : space_(space), goal_(std::move(goal)), threshold_(threshold) {}
  bool satisfied(const double* q) const override { return space_.distance(q, goal_.data()) <= threshold_; }
  void sampleGoal(spaces::Rng&, double* out) const override { std::copy(goal_.begin(), goal_.end(), out); }
  double distance(const double* q) const override {
    return std::max(0.0, space_.distance(q, goal_.data()) - threshold_);
  }
  const std::vector<double>& state() const { return goal_; }

 private:
  const spaces::Space& space_;
  std::vector<double> goal_;
  double threshold_;
};

/// The problem's own goal region (Problem::goalDistance: a ball, or a task goal tested by FK).
class ProblemGoal final : public GoalRegion {
 public:
  ProblemGoal(const Problem& problem);
  bool satisfied(const double* q) const override;
  void sampleGoal(spaces::Rng&, double* out) const override;
  double distance(const double* q) const override;

 private:
  const Problem& problem_;
};

/// A published solution: states from start to goal with cumulative lengths, for arc-length sampling.
struct PathSnapshot {
  std::vector<std::vector<double>> states;
  std::vector<double> cumulative;  ///< cumulative[i] = length from states[0] to states[i]
  /// A point uniform in arc length along the path.
  void sampleUniform(const spaces::Space& space, spaces::Rng& rng, double* out) const;
  /// The point at arc-length fraction s in [0, 1].
  void at(const spaces::Space& space, double s, double* out) const;
};

/// The trees' memory bound of one solve (PlannerSettings::max_memory_mb), shared by its node
/// planners. Threading: charge() and refund() are called concurrently by every writer.
class MemoryBudget {
 public:
  explicit MemoryBudget(std::size_t limit_bytes) : limit_(limit_bytes) {}
  /// Books `bytes`; false, and nothing booked, when they would pass the limit.
  bool charge(std::size_t bytes) {
    const std::size_t before = used_.fetch_add(bytes, std::memory_order_relaxed);
    if (before + bytes <= limit_) return true;
    used_.fetch_sub(bytes, std::memory_order_relaxed);
    return false;
  }
  /// Books what a tree holds from its start, limit or not (the next charge() then fails).
  void chargeFixed(std::size_t bytes) { used_.fetch_add(bytes, std::memory_order_relaxed); }
  void refund(std::size_t bytes) { used_.fetch_sub(bytes, std::memory_order_relaxed); }
  std::size_t used() const { return used_.load(std::memory_order_relaxed); }

 private:
  const std::size_t limit_;
  std::atomic<std::size_t> used_{0};
};

struct NodeSetup {
  std::shared_ptr<const collision::MotionValidator> motion;
  std::vector<double> start;
  std::shared_ptr<const GoalRegion> goal;
  double range = 1.0;
  double goal_bias = 0.05;
  std::size_t max_vertices = std::size_t{1} << 22;
  std::shared_ptr<MemoryBudget> budget;  ///< null: no memory bound
  std::shared_ptr<const NodeSampler> sampler;  ///< null: uniform sampling (a leaf)
  std::shared_ptr<const Steering> steering;    ///< null: straight segments of at most `range`
  /// The root stops at its first solution; nodes below keep growing so that restriction
  /// sampling over their trees eventually covers their whole spaces (completeness).
  bool stop_when_solved = true;
  /// A solved node that keeps growing publishes the path to a later goal vertex as well, each
  /// time its tree has grown by `alternative_growth` x since the last one (up to kMaxPaths), so
  /// that restriction sampling above is not held to the first path (issue 13; off in the
  /// paper's mode).
  bool publish_alternatives = false;
  double alternative_growth = 2.0;
  /// Shortcut each published path (engine/shortcut.hpp, bounded by attempts, not time, so that a
  /// seed keeps its result) before the node above sees it: a wandering RRT path crosses other
  /// robots' starts, goals and lanes, which no section search or restriction can undo (issue 13).
  bool shortcut_published = false;
  /// ... within a share of the node's own search work so far (childShortcutBudget in
  /// shortcut_step.hpp), not only within attempts: on drones-in-pipe, 600 attempts of long
  /// checked segments cost the leaves most of their time (issue 13).
  bool shortcut_within_budget = false;
  /// The nodes below (their paths are what this node's first path is lifted from): their search
  /// work counts as this node's for that budget. Must outlive this node.
  std::vector<const NodePlanner*> work_children;
  /// Parallel fibrations: with probability `block_move_probability` an iteration moves only one
  /// block of coordinates (one child's, drawn uniformly) towards the sample and keeps the others
  /// at the nearest vertex's values. With all robots moving at once, extensions of a many-robot
  /// root collide almost always once the robots must get out of each other's way (issue 13).
  std::vector<std::vector<int>> move_blocks;
  double block_move_probability = 0.0;
  /// addChain() also tests the valid prefix it keeps of a blocked segment against the goal.
  bool goal_check_partial = false;
  std::uint64_t shortcut_seed = 0;
  /// Task-space nodes (spec A.3.4): nearest neighbours by the image of a state under this map
  /// (the stacked TCP positions of its arms) in L-infinity, not by the joint metric. The key is
  /// computed once per vertex and stored after its state. Null: the node's own metric.
  std::shared_ptr<const PartialMap> nearest_key;
  /// Timed nodes (spec A.7.6): a vertex is a neighbour of a sample only if the sample is
  /// reachable from it forwards in time within the speed limit (Space::reachableInTime); the
  /// nearest such vertex under the index's metric (the key's, on keyed nodes). A sample no vertex
  /// can reach is skipped. Off in the paper's mode.
  bool timed_nearest = false;
};

class NodePlanner {
 public:
  explicit NodePlanner(NodeSetup setup);

  /// Runs up to `iterations` RRT iterations; returns early when the node is solved or stop trips.
  /// Trips `stop` with VertexLimit when the tree is full, MemoryLimit when the budget is spent.
  /// Returns the iterations run.
  std::uint64_t expand(std::uint64_t iterations, spaces::Rng& rng, collision::CollisionContext& ctx, ExtendScratch& scratch,
              scheduler::StopToken& stop);

  /// Deterministic mode: like expand(), but the tree is frozen (nobody inserts during a round);
  /// new vertices go to `out` (their nearest neighbours may be earlier vertices of `out`).
  /// Returns the iterations run.
  std::uint64_t expandBuffered(std::uint64_t iterations, spaces::Rng& rng, collision::CollisionContext& ctx,
                      ExtendScratch& scratch, scheduler::StopToken& stop, ExpandBuffer& out);
  /// Inserts a buffered quantum's vertices in order (single-threaded, between rounds).
  void merge(ExpandBuffer& buffer, scheduler::StopToken& stop);

  /// Adds the valid prefix of the chain from vertex `from` through `states` (checking each
  /// segment; of the first invalid segment, its valid part up to the last valid checked state);
  /// returns the last vertex added (`from` if none). Marks the node solved when a state lands in
  /// the goal region, and then reports true through `reached_goal`. `valid_count` counts the
  /// chain states reached in full. A tripped `stop` ends the chain between segments.
  VertexId addChain(VertexId from, const std::vector<std::vector<double>>& states, collision::CollisionContext& ctx,
                    bool* reached_goal, std::size_t* valid_count = nullptr,
                    const scheduler::StopToken* stop = nullptr);

  /// Adds q as a child of vertex `parent` without checking the segment: the caller checked it
  /// (engine/src/parallel_section.cpp checks only the robots a segment moves). Marks the node
  /// solved when q is in the goal region and then reports true through `reached_goal`.
  /// kNoVertex when the tree is full or the memory budget spent.
  VertexId addCheckedState(VertexId parent, const double* q, const scheduler::StopToken* stop, bool* reached_goal);

  bool solved() const { return goal_vertex_.load(std::memory_order_acquire) != kNoVertex; }
  std::uint64_t iterations() const { return iterations_.load(std::memory_order_relaxed); }
  /// Link checks (collision::CollisionContext::link_checks) of this node's expand() calls and
  /// of the nodes below it (NodeSetup::work_children) so far.
  std::uint64_t subtreeSearchWork() const;
  /// Link checks of this node's own expand() calls so far.
  std::uint64_t ownSearchWork() const { return search_link_checks_.load(std::memory_order_relaxed); }
  std::size_t vertices() const { return store_.size(); }
  const spaces::Space& space() const { return space_; }
  const NodeSetup& setup() const { return setup_; }
  const TreeStore& store() const { return store_; }
  const collision::MotionValidator& motion() const { return *setup_.motion; }

  /// The published first solution, or null. Immutable once non-null.
  const PathSnapshot* solution() const { return solution_.load(std::memory_order_acquire); }
  static constexpr std::size_t kMaxPaths = 32;
  /// Published solution paths: the first, then alternatives (publish_alternatives). Path i of
  /// [0, publishedPaths()) is immutable and lives as long as the planner.
  std::size_t publishedPaths() const { return path_count_.load(std::memory_order_acquire); }
  const PathSnapshot* publishedPath(std::size_t i) const { return paths_[i].load(std::memory_order_acquire); }
  /// States from the start to the goal vertex (or to the vertex nearest the goal when unsolved).
  std::vector<std::vector<double>> path() const;
  /// Distance from the path's end to the goal region.
  double pathGoalDistance() const;
  /// State of a vertex of the goal region that the tree reached (null while unsolved).
  const double* goalState() const;
  /// Bytes the tree holds: the store's first chunk and chunk table, then per vertex the state and
  /// parent plus the nearest index's estimate (what the memory budget books).
  std::size_t treeBytes() const { return fixed_bytes_ + vertices() * bytes_per_vertex_; }

  ~NodePlanner();

 private:
  VertexId closestToGoal(double* distance) const;
  /// Goal sample with probability goal_bias, else the node's sampler (uniform at a leaf).
  /// False when the sampler rejected (no sample this iteration).
  bool drawSample(spaces::Rng& rng, double* sample, ExtendScratch& scratch) const;
  /// `stop` (may be null) also ends the shortcutting of the published path.
  void publishSolution(VertexId goal_vertex, const scheduler::StopToken* stop = nullptr);
  /// Block moves: with the setup's probability, copies every move block but one (drawn) from the
  /// nearest vertex into the sample and updates `d`; false when the sample then coincides with it.
  bool moveOneBlockOnly(spaces::Rng& rng, const double* near_state, double* sample, double& d) const;
  /// A later vertex in the goal region of a solved node: publishes its path when due.
  void maybePublishAlternative(VertexId goal_vertex, const scheduler::StopToken* stop);
  PathSnapshot* snapshotTo(VertexId goal_vertex, const scheduler::StopToken* stop) const;
  std::vector<std::vector<double>> pathTo(VertexId v) const;
  /// Appends a vertex (with its key, on keyed nodes); kNoVertex when the store is full.
  VertexId addVertex(const double* q, VertexId parent);
  /// Writes the key of q into `key` (FK on keyed nodes); false when q has none.
  bool keyOf(const double* q, double* key) const;
  /// The nearest vertex to q under the index's metric (the key's, on keyed nodes).
  /// Timed nearest (setup.timed_nearest): among vertices that reach q forwards in time; kNoVertex
  /// (distance infinity) when none does.
  VertexId nearestTo(const double* q, double* distance, std::uint64_t* evaluations) const;
  /// Whether vertex state `v` may be q's neighbour (always, unless timed_nearest).
  bool mayReach(const double* v, const double* q) const {
    return !setup_.timed_nearest || space_.reachableInTime(v, q);
  }
  /// Books one more vertex against the budget (true when there is none).
  bool chargeVertex() { return !setup_.budget || setup_.budget->charge(bytes_per_vertex_); }
  void refundVertex() {
    if (setup_.budget) setup_.budget->refund(bytes_per_vertex_);
  }

  NodeSetup setup_;
  const spaces::Space& space_;
  int key_size_ = 0;        ///< doubles of the key after each stored state (0: no key)
  spaces::Space key_space_;  ///< what the index measures: the node's space, or R^key_size_ in L-infinity
  TreeStore store_;
  NearestIndex index_;
  // Read on every iteration by every worker of the node: kept off the line of the counter below.
  alignas(64) std::atomic<VertexId> goal_vertex_{kNoVertex};
  std::atomic<const PathSnapshot*> solution_{nullptr};
  std::array<std::atomic<const PathSnapshot*>, kMaxPaths> paths_{};
  std::atomic<std::size_t> path_count_{0};
  std::atomic<bool> publishing_{false};            ///< one alternative publisher at a time
  std::atomic<std::size_t> next_alternative_at_{0};  ///< tree size at which the next one is due
  alignas(64) std::atomic<std::uint64_t> iterations_{0};  ///< added to once per quantum
  /// Link checks of expand() (collision::CollisionContext::link_checks), added to once per
  /// quantum and before each publish: the search work the child shortcut budget follows.
  std::atomic<std::uint64_t> search_link_checks_{0};
  std::size_t fixed_bytes_ = 0, bytes_per_vertex_ = 0;
};

}  // namespace fibtree::engine
