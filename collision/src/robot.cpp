#include "fibtree/collision/robot.hpp"

#include <array>
#include <numbers>
#include <stdexcept>

namespace fibtree::collision {
namespace {

// The original's MobileCar uses OMPL's default Reeds-Shepp turning radius.
constexpr double kCarTurningRadius = 1.0;

}  // namespace

RobotModel::RobotModel(std::string type_name, BaseJoint base, double base_z)
    : type_name_(std::move(type_name)), base_(base), base_z_(base_z) {}

void RobotModel::addLink(std::string name, Shape shape, const Eigen::Isometry3d& offset) {
  Link link;
  link.name = std::move(name);
  link.geometry = shape.makeGeometry();
  link.bounding_radius = offset.translation().norm() + shape.boundingRadius();
  link.shape = std::move(shape);
  link.offset = offset;
  bounding_radius_ = std::max(bounding_radius_, link.bounding_radius);
  links_.push_back(std::move(link));
}

RobotModel RobotModel::inflated(double margin) const {
  // Planar robots never move in z, so they only need the margin in the plane: growing them in z
  // would make wheels touch floors they clear by millimetres.
  const bool planar = base_ == BaseJoint::Planar || base_ == BaseJoint::PlanarYaw || base_ == BaseJoint::Car;
  RobotModel out(type_name_, base_, base_z_);
  for (const Link& link : links_) {
    Shape shape = link.shape;
    Eigen::Isometry3d offset = link.offset;
    const bool upright = std::abs(offset.linear()(2, 2)) > 1.0 - 1e-12;
    if (planar && shape.type != Shape::Type::Mesh && !upright) {
      // A tilted primitive (a wheel): its world-axis bounding box, grown in x and y only.
      Eigen::Vector3d lo, hi;
      shape.worldBounds(offset, lo, hi);
      shape = Shape::box(hi - lo + Eigen::Vector3d(2 * margin, 2 * margin, 0));
      const Eigen::Vector3d centre = 0.5 * (lo + hi);
      offset = Eigen::Isometry3d::Identity();
      offset.translation() = centre;
    } else {
      const double grow_z = planar ? 0.0 : margin;
      switch (shape.type) {
        case Shape::Type::Box: shape.box_size += Eigen::Vector3d(2 * margin, 2 * margin, 2 * grow_z); break;
        case Shape::Type::Cylinder:
          shape.radius += margin;
          shape.length += 2.0 * grow_z;
          break;
        case Shape::Type::Capsule:
          shape.radius += margin;  // grows the caps in z as well: a capsule has no flat ends
          break;
        case Shape::Type::Sphere: shape.radius += margin; break;
        case Shape::Type::Mesh: break;
      }
    }
    out.addLink(link.name, std::move(shape), offset);
  }
  return out;
}

int RobotModel::translationDims() const {
  return base_ == BaseJoint::Planar || base_ == BaseJoint::PlanarYaw || base_ == BaseJoint::Car ? 2 : 3;
}

spaces::Space RobotModel::makeSpace(std::span<const double> lower, std::span<const double> upper, int group) const {
  if (static_cast<int>(lower.size()) != translationDims() || static_cast<int>(upper.size()) != translationDims())
    throw spaces::SpaceError(type_name_ + " takes " + std::to_string(translationDims()) + " translation bounds");
  spaces::Space s;
  // The car's (x, y, yaw) is one component: its metric and geodesics couple position and heading.
  if (base_ == BaseJoint::Car) {
    s.addReedsShepp(lower, upper, kCarTurningRadius, group);
    return s;
  }
  s.addReal(lower, upper, group);
  switch (base_) {
    case BaseJoint::PlanarYaw:
    case BaseJoint::SpatialYaw: s.addSO2(group); break;
    case BaseJoint::Rigid3: s.addSO3(group); break;
    default: break;
  }
  return s;
}

Eigen::Vector3d RobotModel::basePosition(const double* q) const {
  switch (base_) {
    case BaseJoint::Planar:
    case BaseJoint::PlanarYaw:
    case BaseJoint::Car: return {q[0], q[1], base_z_};
    default: return {q[0], q[1], q[2] + base_z_};
  }
}

Eigen::Isometry3d RobotModel::basePose(const double* q) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = basePosition(q);
  switch (base_) {
    case BaseJoint::PlanarYaw:
    case BaseJoint::Car: pose.linear() = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix(); break;
    case BaseJoint::SpatialYaw: pose.linear() = Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitZ()).toRotationMatrix(); break;
    case BaseJoint::Rigid3: pose.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix(); break;
    default: break;
  }
  return pose;
}

RobotModel makeDiskRobot(double radius, double height) {
  RobotModel robot("DiskRobot", BaseJoint::Planar);
  robot.addLink("disk", Shape::cylinder(radius, height), Eigen::Isometry3d::Identity());
  return robot;
}

RobotModel makeSphereRobot(double radius) {
  RobotModel robot("SphereRobot", BaseJoint::Spatial);
  robot.addLink("sphere", Shape::sphere(radius), Eigen::Isometry3d::Identity());
  return robot;
}

RobotModel makeMobileCar() {
  // The robot frame is the state's pose (x, y, yaw) at z = -0.2: the original replaces the URDF's
  // root joint origin, its rpy included, by this pure z offset. The chassis frame is 0.05 above.
  RobotModel robot("MobileCar", BaseJoint::Car, -0.2);
  const Eigen::Vector3d chassis(0.0, 0.0, 0.05);
  auto at = [&](const Eigen::Vector3d& p) {
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.translation() = chassis + p;
    return offset;
  };
  robot.addLink("chassis", Shape::box({0.5, 0.3, 0.2}), at({0.0, 0.0, 0.1}));
  // The collision spoiler (the visual one sits at +0.2 x); upright.
  robot.addLink("front_spoiler", Shape::cylinder(0.15, 0.2), at({0.4, 0.0, 0.1}));
  // Wheels: cylinders turned onto the local y axis.
  const Eigen::Matrix3d wheel_axis = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const std::array<std::array<double, 2>, 4> wheels = {{{0.2, 0.2}, {0.2, -0.2}, {-0.2, 0.2}, {-0.2, -0.2}}};
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    Eigen::Isometry3d offset = at({wheels[i][0], wheels[i][1], 0.0});
    offset.linear() = wheel_axis;
    robot.addLink("wheel" + std::to_string(i + 1), Shape::cylinder(0.1, 0.08), offset);
  }
  return robot;
}

RobotModel makeCubeRobot(const Eigen::Vector3d& size) {
  RobotModel robot("CubeRobot", BaseJoint::PlanarYaw);
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation().z() = 0.5 * size.z();  // bottom face at z = 0
  robot.addLink("cube", Shape::box(size), offset);
  return robot;
}

}  // namespace fibtree::collision
