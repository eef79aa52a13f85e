#pragma once
// Internal: whole-root task-space samples for a node over task-space arms (issue 11,
// mobile-manipulators; docs/DESIGN.md "Partial fibrations"). A share of the node's samples puts
// every arm's TCP uniformly in its task box (each arm lifted by IK, its other coordinates and the
// node's fiber uniform), as task-rrt samples; the rest are the node's restriction samples. The
// restriction samples alone keep each arm near its own path, and where those paths cross, the
// arms must leave them to let each other pass: the box samples are what does that.
// Threading: immutable after construction, called concurrently; counters relaxed.
#include <atomic>
#include <memory>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

class TcpBoxSampler final : public NodeSampler {
 public:
  /// `node`'s children must each have one partial child (an arm over its TCP box): see applies().
  TcpBoxSampler(std::shared_ptr<const NodeSampler> restriction, const FibrationTree& tree, int node, double share);
  /// True when every child of `node` is an arm node: not partial itself, with a partial child.
  static bool applies(const FibrationTree& tree, int node);
  void sample(spaces::Rng& rng, double* out, double* scratch) const override;
  bool sampleOrReject(spaces::Rng& rng, double* out, double* scratch) const override;
  std::uint64_t lifts() const { return lifts_.load(std::memory_order_relaxed); }
  std::uint64_t liftFailures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<const NodeSampler> restriction_;
  const FibrationTree& tree_;
  int node_;
  double share_;
  std::vector<int> boxes_;  ///< per child of the node: its partial child (the TCP box)
  mutable std::atomic<std::uint64_t> lifts_{0}, failures_{0};
};

}  // namespace fibtree::engine::detail
