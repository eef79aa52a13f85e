#pragma once
// Internal: planning on nodes with a time coordinate (spec A.7). The section rule of a time fiber
// (path-velocity decomposition: follow the base path at full speed, wait where it is blocked) and
// the extend step of timed nodes (the sample's time raised into the reachable cone).
// Threading: TimedSteering is immutable and called concurrently; a TimeSectionSearch runs on one thread.
#include <memory>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/fibration_tree.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

/// Wait steps (s) and goal times tried by the time section search.
struct TimeSectionSettings {
  double wait = 0.5;      ///< the spec's wait step
  int goal_time_tries = 8; ///< goal times sampled for the last segment
  double max_piece = 0.25; ///< base path segments are cut into pieces no longer than this (base metric)
};

/// The section search of a node whose fiber is its time coordinate: the child's solution path
/// (configurations) is timed at full speed from the node's start; a segment that collides at its
/// time is retried after waiting in place for `wait` seconds, until the time runs out. The last
/// segment goes to the goal's configuration at a goal time (the region's samples), no earlier than
/// full speed allows. Every valid state it reaches stays in the node's tree.
struct TimeSectionSearch {
  const FibrationTree& tree;
  int node;
  NodePlanner& planner;
  const NodePlanner& child;
  collision::CollisionContext& ctx;
  const scheduler::StopToken* stop = nullptr;
  /// The base path to follow; null: the child's first solution.
  const PathSnapshot* path = nullptr;
  TimeSectionSettings settings = {};

  /// True when the node's goal was reached (the node is then solved).
  bool run();
};

/// True when `node`'s only fiber axis is a time coordinate (a Projection_TimeBased edge below it).
bool hasTimeFiber(const FibrationTree& tree, int node);

/// The extend step of a node with time coordinates: the target's time is raised to at least
/// `slack` x the time its configuration change takes at full speed (a sample in the past or
/// too soon becomes one the robot can reach, waiting allowed), and capped at max_time. Then the
/// inner steering runs (task-space propagation), or a straight segment of at most `range`.
class TimedSteering final : public Steering {
 public:
  TimedSteering(std::shared_ptr<const Steering> inner, std::shared_ptr<const collision::MotionValidator> motion,
                double range, double slack = 1.25);
  void steer(const double* from, const double* to, collision::CollisionContext& ctx,
             std::vector<double>& out) const override;

 private:
  std::shared_ptr<const Steering> inner_;
  std::shared_ptr<const collision::MotionValidator> motion_;
  double range_, slack_;
};

}  // namespace fibtree::engine::detail
