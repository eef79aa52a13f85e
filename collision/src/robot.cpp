#include "fibtree/collision/robot.hpp"

#include <array>
#include <stdexcept>

namespace fibtree::collision {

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

int RobotModel::translationDims() const {
  return base_ == BaseJoint::Planar || base_ == BaseJoint::PlanarYaw ? 2 : 3;
}

spaces::Space RobotModel::makeSpace(std::span<const double> lower, std::span<const double> upper, int group) const {
  if (static_cast<int>(lower.size()) != translationDims() || static_cast<int>(upper.size()) != translationDims())
    throw spaces::SpaceError(type_name_ + " takes " + std::to_string(translationDims()) + " translation bounds");
  spaces::Space s;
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
    case BaseJoint::PlanarYaw: return {q[0], q[1], base_z_};
    default: return {q[0], q[1], q[2] + base_z_};
  }
}

Eigen::Isometry3d RobotModel::basePose(const double* q) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = basePosition(q);
  switch (base_) {
    case BaseJoint::PlanarYaw: pose.linear() = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix(); break;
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

RobotModel makeCubeRobot(const Eigen::Vector3d& size) {
  RobotModel robot("CubeRobot", BaseJoint::PlanarYaw);
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation().z() = 0.5 * size.z();  // bottom face at z = 0
  robot.addLink("cube", Shape::box(size), offset);
  return robot;
}

}  // namespace fibtree::collision
