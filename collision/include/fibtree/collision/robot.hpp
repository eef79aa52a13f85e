#pragma once
// Robot models: rigid bodies made of shapes, placed by a base joint read from the robot's state.
// Threading: immutable after build; shared by all threads.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "fibtree/collision/world.hpp"
#include "fibtree/spaces/space.hpp"

namespace fibtree::collision {

/// How a robot's state places its body in the world.
enum class BaseJoint {
  Planar,     ///< (x, y): R^2, body at height `base_z`
  PlanarYaw,  ///< (x, y, yaw): SE(2)
  Spatial,    ///< (x, y, z): R^3
  SpatialYaw, ///< (x, y, z, yaw): R^3 x SO(2)
  Rigid3,     ///< (x, y, z, quaternion): SE(3)
  Car,        ///< (x, y, yaw) on Reeds-Shepp curves (turning radius 1)
};

struct Link {
  std::string name;
  Shape shape;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< shape frame in the robot frame
  GeometryPtr geometry;
  double bounding_radius = 0.0;  ///< about the robot frame origin, for the broadphase
};

class RobotModel {
 public:
  RobotModel(std::string type_name, BaseJoint base, double base_z = 0.0);

  void addLink(std::string name, Shape shape, const Eigen::Isometry3d& offset);

  const std::string& typeName() const { return type_name_; }
  BaseJoint base() const { return base_; }
  const std::vector<Link>& links() const { return links_; }
  /// A copy whose primitive links are grown by `margin` on every side the robot can move to:
  /// spatial robots in all directions; planar robots in the plane only (upright boxes and
  /// cylinders keep their height, tilted primitives become their grown bounding boxes).
  /// Meshes stay as they are.
  RobotModel inflated(double margin) const;
  /// True when the robot's state turns it (SE(2), SE(3), cars), so its points sweep arcs.
  bool rotates() const { return base_ != BaseJoint::Planar && base_ != BaseJoint::Spatial; }
  /// Radius of a ball about the robot frame origin that holds every link.
  double boundingRadius() const { return bounding_radius_; }

  /// The robot's own state space for the given translation bounds (2 or 3 numbers each).
  spaces::Space makeSpace(std::span<const double> lower, std::span<const double> upper, int group) const;
  /// Number of translational bounds the robot takes (2 planar, 3 spatial).
  int translationDims() const;
  /// Pose of the robot frame in the world for a state laid out as makeSpace() lays it out.
  Eigen::Isometry3d basePose(const double* state) const;
  /// The robot frame's origin (x, y, z) for a state, cheaper than basePose.
  Eigen::Vector3d basePosition(const double* state) const;

 private:
  std::string type_name_;
  BaseJoint base_;
  double base_z_;
  std::vector<Link> links_;
  double bounding_radius_ = 0.0;
};

/// The original front-end's DiskRobot: a vertical cylinder centred at z = 0 (defaults r 1.0, h 0.3).
RobotModel makeDiskRobot(double radius = 1.0, double height = 0.3);
/// SphereRobot: a sphere at (x, y, z) (default r 0.01).
RobotModel makeSphereRobot(double radius = 0.01);
/// MobileCar: the original's car (chassis, front spoiler, four wheels; primitives), driving on
/// Reeds-Shepp curves of turning radius 1; its frame sits 0.2 below the state's (x, y).
RobotModel makeMobileCar();
/// CubeRobot: an SE(2) box with its bottom at z = 0.
RobotModel makeCubeRobot(const Eigen::Vector3d& size);

}  // namespace fibtree::collision
