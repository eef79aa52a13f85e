#pragma once
// PlanNode without a base space: the RRT extend loop of one fibration-tree node over a shared,
// lock-free tree. Internal to the engine.
//
// Threading: expand() may run on several threads at once (each with its own Rng, context and
// scratch); they share the tree store and the nearest-neighbour index.
#include <atomic>
#include <memory>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "fibtree/spaces/rng.hpp"

namespace fibtree::engine {

struct NodeSetup {
  std::shared_ptr<const collision::MotionValidator> motion;
  std::vector<double> start, goal;
  double goal_threshold = 0.0;
  double range = 1.0;
  double goal_bias = 0.05;
  std::size_t max_vertices = std::size_t{1} << 22;
};

/// Per-worker buffers, allocated once so that the extend loop never touches the heap.
struct ExtendScratch {
  std::vector<double> sample, extended;
  void fit(int state_size) {
    sample.resize(state_size);
    extended.resize(state_size);
  }
};

class NodePlanner {
 public:
  explicit NodePlanner(NodeSetup setup);

  /// Runs up to `iterations` RRT iterations; returns early when the node is solved or stop trips.
  /// Trips `stop` with VertexLimit when the tree is full.
  void expand(std::uint64_t iterations, spaces::Rng& rng, collision::CollisionContext& ctx, ExtendScratch& scratch,
              scheduler::StopToken& stop);

  bool solved() const { return goal_vertex_.load(std::memory_order_acquire) != kNoVertex; }
  std::uint64_t iterations() const { return iterations_.load(std::memory_order_relaxed); }
  std::size_t vertices() const { return store_.size(); }
  const spaces::Space& space() const { return space_; }
  const NodeSetup& setup() const { return setup_; }

  /// States from the start to the goal vertex (or to the vertex nearest the goal when unsolved).
  std::vector<std::vector<double>> path() const;
  /// Distance from the path's end to the goal.
  double pathGoalDistance() const;

 private:
  VertexId closestToGoal(double* distance) const;

  NodeSetup setup_;
  const spaces::Space& space_;
  TreeStore store_;
  NearestIndex index_;
  std::atomic<VertexId> goal_vertex_{kNoVertex};
  std::atomic<std::uint64_t> iterations_{0};
};

}  // namespace fibtree::engine
