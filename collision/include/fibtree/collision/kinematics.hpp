#pragma once
// Position kinematics of one frame of a robot (its tool centre point, TCP): forward kinematics,
// the analytic 3 x n positional Jacobian over the robot's state coordinates, and position-only
// inverse kinematics by damped least squares with random restarts inside the joint limits.
//
// Threading: immutable after construction; every member is const and may be called from any
// thread at once (scratch lives on the caller's stack).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "fibtree/collision/interrupt.hpp"
#include "fibtree/collision/robot.hpp"
#include "fibtree/spaces/rng.hpp"
#include "fibtree/spaces/space.hpp"

namespace fibtree::collision {

/// Damped least squares IK (the update dq = J^T (J J^T + damping^2 I)^-1 e). Defaults: DART's
/// numbers where they carry over (damping, clamps, iterations), the authors' restart count.
struct IkSettings {
  int restarts = 10;          ///< random seeds per lift
  int max_iterations = 500;   ///< DLS steps per restart
  double damping = 0.05;
  double error_clamp = 1.0;   ///< |e|_2 is clamped to this (m) before each step
  double step_clamp = 0.2;    ///< per coordinate, per step
  double tolerance = 1e-6;    ///< success: |e|_inf <= tolerance (m)
};

/// What lifts cost; summed by callers over many lifts.
struct IkStats {
  std::uint64_t lifts = 0, failures = 0, restarts = 0, iterations = 0;
};

class FrameKinematics {
 public:
  /// `space` is the robot's own space (its bounds are the joint limits IK keeps to). Throws
  /// std::invalid_argument when the robot has no frame `frame_name` (the message lists those it
  /// has) or a base joint the Jacobian does not cover (SE(3) and car bases).
  FrameKinematics(std::shared_ptr<const RobotModel> model, spaces::Space space, const std::string& frame_name);

  int coordinates() const { return space_.storageSize(); }
  const spaces::Space& space() const { return space_; }
  const RobotModel& model() const { return *model_; }
  const std::string& frameName() const { return frame_name_; }

  /// World position of the frame's origin for a robot state.
  Eigen::Vector3d position(const double* q) const;
  /// Position and d position / d q_i for every state coordinate i (columns of `jacobian`, which
  /// is resized to 3 x coordinates()).
  Eigen::Vector3d jacobian(const double* q, Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian) const;
  /// The same, and (where not null) the frame's world rotation and its angular Jacobian: column
  /// i is the world axis coordinate i turns the frame about (zero for translations).
  Eigen::Vector3d jacobians(const double* q, Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian,
                            Eigen::Matrix<double, 3, Eigen::Dynamic>* angular, Eigen::Matrix3d* rotation) const;

  /// DLS from the state in `q` (in place): true when the frame ends within the tolerance of
  /// `target`. `iterations` (optional) receives the steps taken.
  bool solveFrom(const Eigen::Vector3d& target, double* q, const IkSettings& settings, int* iterations = nullptr) const;
  /// Random restarts (seeds uniform in the space) until one converges; false when none does
  /// (then `q` holds the last restart's end). Adds to `stats` when given. `interrupt` is polled
  /// before every restart after the first: an interrupted lift is a failed one (ten restarts of
  /// a target out of reach are 5,000 DLS steps, which a stopping solve should not wait for).
  bool solve(const Eigen::Vector3d& target, spaces::Rng& rng, double* q, const IkSettings& settings,
             IkStats* stats = nullptr, const Interrupt& interrupt = {}) const;

 private:
  std::shared_ptr<const RobotModel> model_;
  spaces::Space space_;
  std::string frame_name_;
  int frame_ = 0;
  std::vector<int> chain_;  ///< joints from the robot frame down to the frame, in order
};

}  // namespace fibtree::collision
