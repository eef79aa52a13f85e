#pragma once
// Internal: the paper's task-space extend step (Jacobian propagation) and restriction sampling
// through partial edges. Threading: immutable after construction; called concurrently.
#include <atomic>
#include <memory>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/partial_map.hpp"
#include "node_planner.hpp"
#include "restriction.hpp"

namespace fibtree::engine::detail {

/// Controller constants (the authors' where they carry over; see docs/DESIGN.md).
struct PropagationSettings {
  double step = 0.05;             ///< fraction of the controller's dq taken per iteration
  double limit_margin = 0.5;      ///< joints within this of a limit are pushed back (rad or m)
  double tolerance = 1e-6;        ///< TCP error (m) at which an edge has arrived
  int max_non_improving = 10;     ///< consecutive steps that do not reduce the TCP error
  int max_steps = 2000;
  double damping = 1e-4;          ///< of the pseudo-inverse, so singular poses stay bounded
  double min_spacing = 0.05;      ///< joint-space (L2) spacing of the returned states
  double tcp_tolerance = 0.005;   ///< how far a TCP may leave its node's box (m)
  double line_tolerance = 0.002;  ///< an iterate farther than this (m) from the TCP line ends the edge
  int corrector_steps = 2;        ///< Newton steps per iterate back onto the TCP line (0: the authors' controller)
  /// The authors' bookkeeping (task-rrt --task-rrt-mode authors): non-improving steps counted
  /// over the whole edge, never reset; arms zipped by index, not by progress.
  bool cumulative_non_improving = false;
  bool zip_by_index = false;
  /// A joint a step would carry past its limit is held for that step and the others take the
  /// step; off (the authors' controller, task-rrt authors mode): the edge ends there.
  bool saturate_limits = true;
  /// Turn each arm's tool axis (its TCP frame's z axis) from its direction at the edge's first
  /// state to the target's, in step with the TCP's progress, as a task below the TCP's and above
  /// the pull towards the target's joints (whose null-space motion otherwise turns the tool at
  /// will): the partial section search follows a TCP path through a maze that only a tool held
  /// nearly square to the wall can enter (docs/DESIGN.md, vertical-maze).
  bool steer_tool_axis = false;
  /// Aim each arm's TCP at the target's clamped into its box (off in task-rrt's authors' mode).
  bool clamp_target_to_box = true;
  double axis_damping = 0.01;     ///< of the axis task's pseudo-inverse (rank 2 of 3 rows)
};

/// Propagation on a node whose only child hangs on a task-space edge: each arm's TCP moves on a
/// straight line towards the target's TCP while the null space pulls the joints towards the
/// target's and away from their limits. Returned states are >= min_spacing apart (the last valid
/// one always kept), each segment checked with the node's motion validator, each TCP inside the
/// child's box widened by tcp_tolerance. Coordinates outside the arms move linearly.
class TaskSteering final : public Steering {
 public:
  TaskSteering(std::shared_ptr<const TaskSpaceMap> map, spaces::Space tcp_boxes,
               std::shared_ptr<const collision::MotionValidator> motion, PropagationSettings settings = {});
  void steer(const double* from, const double* to, collision::CollisionContext& ctx,
             std::vector<double>& out) const override;
  /// The controller alone: every iterate of one arm from q_a towards q_b (no collision checks).
  std::vector<std::vector<double>> controller(std::size_t arm, const double* q_a, const double* q_b) const;
  const PropagationSettings& settings() const { return settings_; }
  const std::shared_ptr<const TaskSpaceMap>& map() const { return map_; }
  const spaces::Space& boxes() const { return child_space_; }
  /// The same steering with other controller settings.
  std::shared_ptr<const TaskSteering> withSettings(const PropagationSettings& settings) const {
    return std::make_shared<TaskSteering>(map_, child_space_, motion_, settings);
  }

 private:
  bool tcpInBox(const double* node_state) const;

  std::shared_ptr<const TaskSpaceMap> map_;
  spaces::Space child_space_;  ///< the TCP boxes, 3 coordinates per arm
  std::shared_ptr<const collision::MotionValidator> motion_;
  PropagationSettings settings_;
};

/// The goal of a node below the root whose child is a task-space image: the TCP target (the
/// child's projected goal) within `threshold`, summed Euclidean over the arms; a joint-space ball
/// around one lifted goal would ask for one IK solution out of a continuum.
class TaskGoal final : public GoalRegion {
 public:
  TaskGoal(std::shared_ptr<const PartialMap> map, std::vector<double> target, std::vector<double> reference,
           double threshold)
      : map_(std::move(map)), target_(std::move(target)), reference_(std::move(reference)), threshold_(threshold) {}
  bool satisfied(const double* q) const override { return tcpDistance(q) <= threshold_; }
  /// Another IK solution of the target each time (the reference state when IK fails).
  void sampleGoal(spaces::Rng& rng, double* out) const override;
  double distance(const double* q) const override { return std::max(0.0, tcpDistance(q) - threshold_); }

 private:
  double tcpDistance(const double* q) const;
  std::shared_ptr<const PartialMap> map_;
  std::vector<double> target_, reference_;
  double threshold_;
};

/// Restriction sampling for a node with partial children (Alg. 5 through the lift): each child's
/// sample comes from its tree or path as usual, then index children are inserted and partial
/// ones lifted by their map; a failed lift rejects the sample (counted here).
class PartialRestrictionSampler final : public NodeSampler {
 public:
  PartialRestrictionSampler(const FibrationTree& tree, int node, std::vector<const NodePlanner*> children,
                            const PlannerSettings& settings);
  void sample(spaces::Rng& rng, double* out, double* scratch) const override;
  bool sampleOrReject(spaces::Rng& rng, double* out, double* scratch) const override;
  std::uint64_t lifts() const { return lifts_.load(std::memory_order_relaxed); }
  std::uint64_t liftFailures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  const FibrationTree& tree_;
  int node_;
  std::vector<const NodePlanner*> children_;
  RestrictionSampler children_sampler_;  ///< its per-child draw (path or tree vertex, perturbed)
  mutable std::atomic<std::uint64_t> lifts_{0}, failures_{0};  ///< this solve's, relaxed
};

}  // namespace fibtree::engine::detail
