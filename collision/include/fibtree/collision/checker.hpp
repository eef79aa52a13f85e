#pragma once
// State validity and motion validation for a set of robots in a world.
//
// Threading: ValidityChecker and MotionValidator are immutable after construction and shared by
// all threads; every call takes the caller's CollisionContext, which holds all mutable scratch
// and counters and belongs to exactly one thread at a time.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fibtree/collision/interrupt.hpp"
#include "fibtree/collision/robot.hpp"
#include "fibtree/collision/world.hpp"
#include "fibtree/spaces/space.hpp"

namespace fibtree::collision {

/// Whether two placed shapes touch, as the checker decides it (closed forms for upright
/// cylinder-box and cylinder-cylinder pairs, FCL otherwise). For tests and tools.
bool shapesIntersect(const Shape& a, const Eigen::Isometry3d& pose_a, const Shape& b, const Eigen::Isometry3d& pose_b);
/// The same question put to FCL alone: the oracle the closed forms are tested against.
bool fclShapesIntersect(const Shape& a, const Eigen::Isometry3d& pose_a, const Shape& b, const Eigen::Isometry3d& pose_b);

/// One robot inside a (possibly multi-robot) state: its model and where its state starts.
struct RobotPlacement {
  std::shared_ptr<const RobotModel> model;
  int state_offset = 0;  ///< storage index of the robot's first coordinate
};

/// Per-thread scratch and counters. Create one per worker; never share it between threads.
class CollisionContext {
 public:
  CollisionContext();
  ~CollisionContext();
  CollisionContext(CollisionContext&&) noexcept;
  CollisionContext& operator=(CollisionContext&&) noexcept;

  std::uint64_t state_checks = 0;   ///< validity checks performed
  std::uint64_t motion_checks = 0;  ///< segments checked
  /// Robot links those checks covered (a state check adds the links of the robots it checks): a
  /// work measure comparable between a one-robot node and the whole team (the engine budgets
  /// shortcutting with it).
  std::uint64_t link_checks = 0;
  /// When it fires, checkMotion reports the segment invalid and validFraction stops where it got
  /// to: an interrupted check never passes a state it has not checked.
  Interrupt interrupt;

 private:
  friend class ValidityChecker;
  friend class MotionValidator;
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;  ///< FCL request/result and pose buffers, sized on first use
};

class ValidityChecker {
 public:
  /// `space` is the state space the states live in; robot r's coordinates start at its offset.
  /// A robot whose group in `space` has a time coordinate also checks the world's moving
  /// obstacles, placed at that time; the others see the static obstacles only. The moving
  /// obstacles are grown to cover their motion over `moving_obstacle_step` seconds (half of it
  /// each way, as inflateForResolution grows robots), 0 for their true shapes.
  ValidityChecker(spaces::Space space, std::shared_ptr<const World> world, std::vector<RobotPlacement> robots,
                  bool check_robot_pairs = true, double moving_obstacle_step = 0.0);

  /// Bounds, finite values, each robot against every obstacle (moving ones at the robot's time),
  /// and every pair of robots.
  bool isValid(const double* state, CollisionContext& ctx) const;
  /// The first reason a state is invalid, for messages ("robot 1 hits obstacle Wall3").
  std::string explainInvalid(const double* state) const;
  /// isValid for a state on a segment from a valid state along which only the robots flagged in
  /// `moving` (one flag per robot, see movingRobots) change: the others are where they were in
  /// that valid state, so only the flagged robots meet the world, and only pairs with one of them.
  bool isValidMoving(const double* state, const std::vector<char>& moving, CollisionContext& ctx) const;
  /// Flags the robots whose coordinates (those of their group, time included) differ between a and b.
  void movingRobots(const double* a, const double* b, std::vector<char>& moving) const;

  const spaces::Space& space() const { return space_; }
  const World& world() const { return *world_; }
  const std::vector<RobotPlacement>& robots() const { return robots_; }
  /// Links of all robots: what one isValid() call adds to CollisionContext::link_checks.
  std::size_t linkCount() const { return link_count_; }

 private:
  bool check(const double* state, CollisionContext& ctx, std::string* why, const char* moving = nullptr) const;

  bool hitsMoving(std::size_t robot, double time, CollisionContext& ctx, std::string* why) const;

  spaces::Space space_;
  std::shared_ptr<const World> world_;
  std::vector<RobotPlacement> robots_;
  std::vector<std::size_t> first_link_;  ///< index of robot r's first link in the pose scratch
  std::size_t link_count_ = 0;
  bool check_robot_pairs_;
  std::vector<int> time_axis_;  ///< per robot: storage index of its time, -1 when untimed
  std::vector<std::vector<int>> robot_axes_;  ///< per robot: the storage indices of its group
  /// The world's moving obstacles, as checked (grown by moving_obstacle_step when it is > 0).
  std::vector<std::shared_ptr<const RobotModel>> moving_models_;
  std::vector<std::size_t> moving_first_link_;
  std::size_t moving_link_count_ = 0;
};

/// The longest time one checked step of a MotionValidator with `resolution_fraction` can span in
/// `space` (a time coordinate is part of its group's displacement): the step to grow moving
/// obstacles by. 0 when the space has no time.
double timeStepBound(const spaces::Space& space, double resolution_fraction);

/// Safety margins that make discrete motion checks continuous: a robot whose group moves at most
/// `resolution_fraction` x its extent between two checked states has no point that moves more than
/// that step (times 1 + its radius when it turns), so growing it by half of that at the checked
/// states covers every state in between. Paths validated with the grown robots are therefore
/// valid at any finer resolution with the true ones (mesh links keep the margin as a clearance,
/// checked with distance queries). Each link's margin follows its own lever arms
/// (RobotModel::linkSweep), so an arm's tip is grown more than its base. `scale` in [0, 1]
/// shrinks the margins.
std::vector<RobotPlacement> inflateForResolution(const spaces::Space& space, const std::vector<RobotPlacement>& robots,
                                                 double resolution_fraction, double scale = 1.0);

/// Checks straight (geodesic) segments at a fixed resolution: the segment is cut so that no
/// robot moves more than `resolution_fraction` of its own subspace's extent between two checked
/// states; the end state is checked first, then interior states in bisection order.
class MotionValidator {
 public:
  MotionValidator(std::shared_ptr<const ValidityChecker> checker, double resolution_fraction = 0.001);

  /// True when every checked state of the segment a -> b is valid; `a` is assumed valid. False
  /// as well when ctx.interrupt fires first, and when a timed robot would go back in time or
  /// faster than its speed limit (spaces::Space::reachableInTime).
  bool checkMotion(const double* a, const double* b, CollisionContext& ctx) const;
  /// checkMotion, checking only the robots that move from a to b (and pairs with one of them):
  /// the same answer for a valid `a`, cheaper when most robots wait (path shortcutting).
  bool checkChangedMotion(const double* a, const double* b, CollisionContext& ctx) const;
  /// checkMotion for the flagged robots only (and pairs with one of them), for a segment along
  /// which every other robot waits or moves exactly as on a segment already checked.
  bool checkMotionOf(const double* a, const double* b, const std::vector<char>& moving, CollisionContext& ctx) const;
  /// Walks a -> b from `a` in order and returns the largest fraction up to which every checked
  /// state is valid (1 when the whole segment is); `a` is assumed valid.
  double validFraction(const double* a, const double* b, CollisionContext& ctx) const;
  /// Number of sub-segments checkMotion cuts a -> b into.
  int segmentCount(const double* a, const double* b, CollisionContext& ctx) const;

  const ValidityChecker& checker() const { return *checker_; }
  double resolutionFraction() const { return resolution_fraction_; }

 private:
  bool checkSegment(const double* a, const double* b, CollisionContext& ctx, const std::vector<char>* moving) const;
  int segmentCountOf(const std::vector<double>& group_displacement) const;
  std::shared_ptr<const ValidityChecker> checker_;
  double resolution_fraction_;
  std::vector<double> group_resolution_;
};

}  // namespace fibtree::collision
