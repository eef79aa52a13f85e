#pragma once
// A planning problem as a value: root space, robots, world, start and goal, and the planner
// settings a scenario asked for. Threading: immutable once built; shared by all threads.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/collision/robot.hpp"
#include "fibtree/collision/world.hpp"
#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/spaces/space.hpp"

namespace fibtree::engine {

struct RobotInstance {
  std::string name;  ///< the scenario's key for the robot (e.g. "Robot1")
  std::shared_ptr<const collision::RobotModel> model;
  spaces::Space space;   ///< the robot's own space (group 0)
  int state_offset = 0;  ///< where its coordinates start in the root state
  int config_offset = 0; ///< where its numbers start in a root configuration
  /// A task-space arm's TCP box from the scenario (tcp_lower_limits / tcp_upper_limits), if given.
  std::vector<double> tcp_lower, tcp_upper;
};

/// What a scenario file may set for a planner (its planner_settings): the optional fields of
/// PlannerSettings that the caller left unset take these; unset here means the default.
struct ScenarioPlannerOverrides {
  std::optional<double> range;
  std::optional<double> goal_bias;
  std::optional<GoalMode> goal_mode;
  std::optional<scheduler::Selector> selector;
  std::optional<bool> section_search;
};

struct Problem {
  std::string name;
  std::string source;  ///< file it came from, for messages
  spaces::Space space;  ///< root space; group r is robot r
  std::shared_ptr<const collision::World> world;
  std::vector<RobotInstance> robots;
  std::vector<double> start;  ///< root state (storage layout)
  std::vector<double> goal;   ///< root state (storage layout)
  double goal_threshold = 0.0;  ///< goal region: ball of this radius in the space's metric (0: exact)
  /// The scenario's own fibration tree (its `projections`; root only when there are none).
  FibrationTree tree;
  /// planner_settings of the scenario, by planner.
  std::map<PlannerKind, ScenarioPlannerOverrides> planner_overrides;

  // Task goals (`goal.type: task`): when goal_map is set, the goal region is the set of root
  // states whose image under goal_map lies within goal_threshold of goal_task (summed Euclidean
  // distance over the map's 3-D points, one per arm); `goal` is one lifted member of it.
  std::shared_ptr<const PartialMap> goal_map;
  std::vector<double> goal_task;

  // Time goals (`goal.type: time`): when goal_time_axis >= 0, the goal region is the set of
  // root states within goal_threshold of `goal` in configuration (Euclidean over every
  // coordinate but time, Space::configDistance), or of goal_task when goal_map is set (TCP
  // targets), reached at a time (the state's coordinate goal_time_axis) in
  // [goal_time_min, goal_time_max]. `goal` is one member of it.
  int goal_time_axis = -1;
  double goal_time_min = 0.0, goal_time_max = 0.0;

  /// How far a root state is from the goal: the metric distance to `goal`, for a task goal the
  /// summed TCP distance to goal_task (infinite when the state has no image), for a time goal
  /// the configuration distance plus how far its time lies outside the window.
  double goalDistance(const double* q) const;
  /// Within goal_threshold, and for a time goal inside the time window.
  bool inGoal(const double* q) const;
  /// For time goals: how far the state's time lies outside [goal_time_min, goal_time_max] (0 inside).
  double goalTimeExcess(const double* q) const;

  /// One name per number of a root configuration (the `path` entries of a result), as
  /// "<robot>.<coordinate>": x, y, z, yaw, pitch, roll for the base joint's numbers, q1, q2, ...
  /// for the chain's driven joints in order, t for time (e.g. "Arm1.q3", "Robot2.t", "Car.yaw").
  std::vector<std::string> axisNames() const;

  /// The validity checker for the root space (all robots, pairwise contacts on): exact geometry.
  std::shared_ptr<const collision::ValidityChecker> makeChecker() const;
  /// A root-only tree over the problem's robots.
  FibrationTree rootOnlyTree() const;
  /// Throws std::invalid_argument naming the first broken contract (sizes, finiteness, bounds,
  /// overrides out of range).
  void validate() const;
};

/// The tree Fibration-RRT would plan over for this problem and choice (throws TreeError).
FibrationTree buildTree(const Problem& problem, TreeChoice choice);

}  // namespace fibtree::engine
