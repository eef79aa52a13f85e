#pragma once
// Robot models: rigid links placed by a base joint and, below it, an optional kinematic chain
// (URDF semantics), all driven by the robot's state.
// Threading: immutable after build; shared by all threads.
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "fibtree/collision/world.hpp"
#include "fibtree/spaces/space.hpp"

namespace fibtree::collision {

/// How the first coordinates of a robot's state place its robot frame in the world.
enum class BaseJoint {
  Fixed,      ///< no coordinates: the robot frame sits at the base offset
  Planar,     ///< (x, y): R^2, body at height `base_z`
  PlanarYaw,  ///< (x, y, yaw): SE(2)
  Spatial,    ///< (x, y, z): R^3
  SpatialYaw, ///< (x, y, z, yaw): R^3 x SO(2)
  Rigid3,     ///< (x, y, z, quaternion): SE(3)
  Car,        ///< (x, y, yaw) on Reeds-Shepp curves (turning radius 1)
};

/// A joint of the chain below the robot frame. Joint j creates frame j + 1, placed at
/// parent * origin * motion(q), as URDF does. A driven joint reads one state coordinate (in the
/// order the joints were added, after the base's); an undriven one stays at its zero position.
struct Joint {
  enum class Type { Fixed, Revolute, Continuous, Prismatic };
  std::string name;
  Type type = Type::Fixed;
  int parent_frame = 0;  ///< 0 is the robot frame
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint's frame
  double lower = 0.0, upper = 0.0;                  ///< limits: the coordinate's bounds
  bool driven = false;
  bool angle = false;   ///< the coordinate wraps on SO(2) instead of living in [lower, upper]
  int coordinate = -1;  ///< set by addJoint: index of its coordinate in the robot's state
  std::string child_link;  ///< name of the frame it creates (the URDF child link), for lookups
};

struct Link {
  std::string name;
  Shape shape;
  int frame = 0;  ///< 0 is the robot frame, j + 1 the child frame of joint j
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< shape frame in its frame
  GeometryPtr geometry;
  double shape_radius = 0.0;     ///< the shape's own bounding radius (cached: meshes are slow)
  double bounding_radius = 0.0;  ///< about the robot frame origin, at any joint values
  bool moves_in_plane = false;   ///< only x, y and rotations about z ever move it
  /// Distance the link must keep from obstacles and other robots: the safety margin of a mesh,
  /// which cannot be grown like a primitive (checked with FCL distance queries).
  double clearance = 0.0;
  /// Meshes only: a box in the shape's frame that holds the mesh grown by `clearance`; checks try
  /// it first, since missing the box means missing the mesh.
  Shape bound;
  GeometryPtr bound_geometry;
  Eigen::Vector3d bound_centre = Eigen::Vector3d::Zero();
};

class RobotModel {
 public:
  /// Chains hold at most this many joints, so that poses are computed on the stack.
  static constexpr int kMaxJoints = 48;

  RobotModel(std::string type_name, BaseJoint base, double base_z = 0.0);
  RobotModel(std::string type_name, BaseJoint base, const Eigen::Vector3d& base_offset);

  /// Adds a joint and returns the frame it creates. Throws std::invalid_argument on a bad parent,
  /// axis, limits or too many joints.
  int addJoint(Joint joint);
  void addLink(std::string name, Shape shape, const Eigen::Isometry3d& offset, int frame = 0);

  const std::string& typeName() const { return type_name_; }
  BaseJoint base() const { return base_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// A copy whose primitive links are grown by `margin` on every side the robot can move to:
  /// links that move in the plane only are grown in the plane (upright boxes and cylinders keep
  /// their height, tilted primitives become their grown bounding boxes), the others all round.
  /// Meshes keep their triangles and must keep `margin` of clearance instead (in every direction).
  RobotModel inflated(double margin) const;
  /// The same with one margin per link.
  RobotModel inflated(std::span<const double> margins) const;
  /// True when the robot's state turns some link (SE(2), SE(3), cars, revolute joints).
  bool rotates() const;
  /// Radius of a ball about the robot frame origin that holds every link at any joint values.
  double boundingRadius() const { return bounding_radius_; }
  /// For link l: the largest distance one of its points moves per unit of the robot's state
  /// displacement (Euclidean over its coordinates, angles in radians), so that motion checks can
  /// grow it to cover what happens between checked states. Cars are not covered: their
  /// displacement is a curve length (see Space::groupDisplacement).
  double linkSweep(std::size_t link) const;

  /// The robot's own state space: translation bounds (2 or 3 numbers, none for Fixed) for the
  /// base; joint coordinates take their limits (angles wrap).
  spaces::Space makeSpace(std::span<const double> lower, std::span<const double> upper, int group) const;
  /// Number of translational bounds the robot takes (0 fixed, 2 planar, 3 spatial).
  int translationDims() const;
  /// Storage length of the base's coordinates; the joints' follow.
  int baseStorage() const;
  /// Pose of the robot frame in the world for a state laid out as makeSpace() lays it out.
  Eigen::Isometry3d basePose(const double* state) const;
  /// The robot frame's origin (x, y, z) for a state, cheaper than basePose.
  Eigen::Vector3d basePosition(const double* state) const;
  /// World pose of every link (links().size() entries) for a state: forward kinematics.
  void linkPoses(const double* state, Eigen::Isometry3d* out) const;
  /// World pose of every frame (joints().size() + 1 entries) for a state.
  void framePoses(const double* state, Eigen::Isometry3d* out) const;
  /// The frame a name denotes: a joint's child link or the joint itself (its child frame), or a
  /// link (its frame); -1 when there is none.
  int frameIndex(const std::string& name) const;
  /// Every name frameIndex() knows, for messages.
  std::vector<std::string> frameNames() const;

 private:
  void updateLinkBounds(Link& link) const;

  std::string type_name_;
  BaseJoint base_;
  Eigen::Vector3d base_offset_;
  std::vector<Joint> joints_;
  std::vector<Link> links_;
  std::vector<double> frame_reach_;  ///< per frame: bound on its origin's distance from the robot frame
  std::vector<bool> frame_in_plane_;
  std::vector<Eigen::Isometry3d> frame_zero_;  ///< per frame: pose in the robot frame, joints at zero
  int driven_ = 0;
  double bounding_radius_ = 0.0;
};

/// The original front-end's DiskRobot: a vertical cylinder centred at z = 0 (defaults r 1.0, h 0.3).
RobotModel makeDiskRobot(double radius = 1.0, double height = 0.3);
/// SphereRobot: a sphere at (x, y, z) (default r 0.01).
RobotModel makeSphereRobot(double radius = 0.01);
/// MobileCar: the original's car (chassis, front spoiler, four wheels; primitives), driving on
/// Reeds-Shepp curves of turning radius 1; its frame sits 0.2 below the state's (x, y).
RobotModel makeMobileCar();
/// MobileCarDisk: the same Reeds-Shepp car with the body of the original's car_disk.urdf, a
/// cylinder of radius 0.2 and height 0.2 (z in [-0.15, 0.05]).
RobotModel makeMobileCarDisk();
/// CubeRobot: an SE(2) box with its bottom at z = 0.
RobotModel makeCubeRobot(const Eigen::Vector3d& size);

}  // namespace fibtree::collision
