#pragma once
// URDF robots (urdfdom) with mesh links (assimp) as collision::RobotModel values.
//
// The state drives the URDF's first `dof` movable joints in depth-first order (as DART fills a
// configuration); the rest stay at zero. Leading prismatic x, y (z) joints and a yaw joint about z
// become the model's base joint, so those robots move as SE(2) / R^3 x SO(2) bodies.
//
// Threading: pure functions of their inputs; call them from any thread. The models they return
// are immutable and shared read-only (mesh geometry is built once per model).
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fibtree/collision/robot.hpp"

namespace fibtree::scenarios {

/// A problem with a URDF or mesh file; what() names the file (and the joint or link).
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct UrdfRobotOptions {
  std::string type_name;  ///< name of the model ("ZeppelinRobot", ...)
  int dof = 0;            ///< coordinates of the robot's state: the first `dof` movable joints
  /// Replaces the root joint's origin by this translation (the original front-end does so).
  std::optional<Eigen::Vector3d> root_translation;
  /// State coordinates that are angles on SO(2) (continuous joints always are).
  std::set<int> angle_coordinates;
  /// Bounds that replace a joint's URDF limits, by state coordinate.
  std::map<int, std::pair<double, double>> bounds;
  /// SE3Robot: the robot moves as a rigid body on an SE(3) base (x, y, z, quaternion). The URDF
  /// either starts with prismatic x, y, z then revolute yaw (z), pitch (y), roll (x) joints (the
  /// original's chain; its rotation is the quaternion's Rz Ry Rx, no joint limits on it) or has no
  /// movable joint before its first body (then the scenario gives the translation bounds).
  bool rigid_body = false;
};

struct UrdfRobot {
  std::shared_ptr<const collision::RobotModel> model;
  /// The base's translation limits from the URDF (2 numbers planar, 3 spatial, none fixed).
  std::vector<double> lower, upper;
};

/// Geometry of a URDF (mesh vertices after the URDF's scale, primitive sizes, origins) must lie
/// within this many metres of its frame: FCL's fits square and multiply coordinates, and a robot
/// or obstacle this large is a unit or scale mistake.
inline constexpr double kMaxGeometryCoordinate = 1e6;

/// Reads a URDF robot. Throws UrdfError for a missing or unreadable file or mesh, an unknown or
/// unsupported joint type, missing limits, fewer movable joints than `dof`, no collision
/// geometry at all, a primitive with a size <= 0 or not finite, a mesh scale of zero, or geometry
/// beyond kMaxGeometryCoordinate; a file urdfdom rejects carries urdfdom's reason (its console
/// output is silenced).
UrdfRobot loadUrdfRobot(const std::string& urdf_path, const UrdfRobotOptions& options);

/// A triangle mesh (STL, OBJ, DAE, ... anything assimp reads), scaled per axis.
collision::Shape loadMesh(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace fibtree::scenarios
