#pragma once
// The static world: obstacles with FCL geometry, built once and shared read-only.
// Threading: immutable after build; any thread may read it (FCL is only called through the
// geometry + transform overload, which keeps all mutable state on the caller's stack).
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace fibtree::collision {

using Geometry = fcl::CollisionGeometry<double>;
using GeometryPtr = std::shared_ptr<const Geometry>;

/// A primitive or mesh shape in its own frame. Boxes are centred (full edge lengths); cylinders and
/// capsules run along the local z axis, centred; meshes carry their triangles (already scaled).
struct Shape {
  enum class Type { Box, Cylinder, Sphere, Capsule, Mesh };
  Type type = Type::Box;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< Box: full edge lengths
  double radius = 0.0;                                  ///< Cylinder, Sphere, Capsule
  double length = 0.0;                                  ///< Cylinder, Capsule: full length along z
  std::vector<Eigen::Vector3d> vertices;                ///< Mesh
  std::vector<Eigen::Vector3i> triangles;               ///< Mesh

  static Shape box(const Eigen::Vector3d& size);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  static Shape capsule(double radius, double length);
  static Shape mesh(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles);

  /// Radius of the smallest origin-centred ball that contains the shape.
  double boundingRadius() const;
  /// Axis-aligned bounds of the shape placed at `pose`.
  void worldBounds(const Eigen::Isometry3d& pose, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;
  /// Builds the FCL geometry (meshes become OBBRSS BVH models).
  GeometryPtr makeGeometry() const;
};

struct Obstacle {
  std::string name;
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  GeometryPtr geometry;
  Eigen::Vector3d aabb_lo, aabb_hi;  ///< world bounds, for the broadphase
};

class RobotModel;

/// A robot of the world that moves on its own (the original's obstacles of `type: robot`): its
/// state goes along the straight line from `start` to `goal` (each number linearly, angles
/// included, as the original interpolates) over [time_start, time_goal], and stays at the end
/// states outside that interval. Only robots with a time coordinate see it (at their state's time).
struct MovingObstacle {
  std::string name;
  std::shared_ptr<const RobotModel> model;
  std::vector<double> start, goal;  ///< states of `model` (its storage layout)
  double time_start = 0.0, time_goal = 0.0;
  /// The obstacle's state at time t (clamped to the interval).
  void stateAt(double t, double* out) const;
  /// Euclidean speed of its state (per second) while it moves.
  double speed() const;
};

class World {
 public:
  /// Adds an obstacle and builds its FCL geometry.
  void add(std::string name, Shape shape, const Eigen::Isometry3d& pose);
  /// The original schema's floor: a width x width x 0.1 slab whose top is 1 mm below `height`.
  void addFloor(std::string name, double height, double width);
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  /// Adds a moving obstacle; throws std::invalid_argument when the interval is empty or
  /// reversed, or the states do not fit the model.
  void addMoving(MovingObstacle obstacle);
  const std::vector<MovingObstacle>& moving() const { return moving_; }

 private:
  std::vector<Obstacle> obstacles_;
  std::vector<MovingObstacle> moving_;
};

}  // namespace fibtree::collision
