#include "fibtree/collision/robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fibtree::collision {
namespace {

// The original's MobileCar uses OMPL's default Reeds-Shepp turning radius.
constexpr double kCarTurningRadius = 1.0;

bool planarBase(BaseJoint base) {
  return base == BaseJoint::Planar || base == BaseJoint::PlanarYaw || base == BaseJoint::Car ||
         base == BaseJoint::Fixed;
}

bool upright(const Eigen::Isometry3d& pose) { return std::abs(pose.linear()(2, 2)) > 1.0 - 1e-12; }

Eigen::Isometry3d jointMotion(const Joint& joint, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case Joint::Type::Revolute:
    case Joint::Type::Continuous: m.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix(); break;
    case Joint::Type::Prismatic: m.translation() = q * joint.axis; break;
    case Joint::Type::Fixed: break;
  }
  return m;
}

// The mesh's box in its own frame, grown by the link's clearance.
void setMeshBound(Link& link) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& v : link.shape.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  link.bound = Shape::box((hi - lo).array() + 2.0 * link.clearance + 1e-9);
  link.bound_centre = 0.5 * (lo + hi);
  link.bound_geometry = link.bound.makeGeometry();
}

}  // namespace

RobotModel::RobotModel(std::string type_name, BaseJoint base, double base_z)
    : RobotModel(std::move(type_name), base, Eigen::Vector3d(0.0, 0.0, base_z)) {}

RobotModel::RobotModel(std::string type_name, BaseJoint base, const Eigen::Vector3d& base_offset)
    : type_name_(std::move(type_name)), base_(base), base_offset_(base_offset) {
  frame_reach_.push_back(0.0);
  frame_in_plane_.push_back(planarBase(base));
  frame_zero_.push_back(Eigen::Isometry3d::Identity());
}

int RobotModel::addJoint(Joint joint) {
  const std::string what = type_name_ + ": joint '" + joint.name + "': ";
  if (static_cast<int>(joints_.size()) >= kMaxJoints)
    throw std::invalid_argument(what + "more than " + std::to_string(kMaxJoints) + " joints");
  if (joint.parent_frame < 0 || joint.parent_frame > static_cast<int>(joints_.size()))
    throw std::invalid_argument(what + "parent frame does not exist");
  if (joint.type == Joint::Type::Fixed) joint.driven = false;
  if (joint.type == Joint::Type::Continuous) joint.angle = true;
  if (joint.type == Joint::Type::Prismatic) joint.angle = false;
  if (joint.type != Joint::Type::Fixed) {
    const double norm = joint.axis.norm();
    if (!(norm > 1e-12) || !joint.axis.allFinite()) throw std::invalid_argument(what + "axis must be a non-zero vector");
    joint.axis /= norm;
  }
  if (joint.driven && !joint.angle && !(joint.lower < joint.upper))
    throw std::invalid_argument(what + "lower limit must be below the upper limit");
  joint.coordinate = joint.driven ? baseStorage() + driven_++ : -1;

  const int parent = joint.parent_frame;
  const bool turns = joint.type == Joint::Type::Revolute || joint.type == Joint::Type::Continuous;
  const Eigen::Isometry3d zero = frame_zero_[parent] * joint.origin;
  const double axis_z = std::abs((zero.linear() * joint.axis).z());
  bool in_plane = frame_in_plane_[parent];
  if (joint.driven && turns) in_plane = in_plane && axis_z > 1.0 - 1e-9;
  if (joint.driven && joint.type == Joint::Type::Prismatic) in_plane = in_plane && axis_z < 1e-9;
  double reach = frame_reach_[parent] + joint.origin.translation().norm();
  if (joint.driven && joint.type == Joint::Type::Prismatic) reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
  frame_reach_.push_back(reach);
  frame_in_plane_.push_back(in_plane);
  frame_zero_.push_back(zero);
  joints_.push_back(std::move(joint));
  return static_cast<int>(joints_.size());
}

void RobotModel::updateLinkBounds(Link& link) const {
  link.shape_radius = link.shape.boundingRadius();
  link.bounding_radius = frame_reach_[link.frame] + link.offset.translation().norm() + link.shape_radius;
  link.moves_in_plane = frame_in_plane_[link.frame];
}

void RobotModel::addLink(std::string name, Shape shape, const Eigen::Isometry3d& offset, int frame) {
  if (frame < 0 || frame > static_cast<int>(joints_.size()))
    throw std::invalid_argument(type_name_ + ": link '" + name + "': frame does not exist");
  Link link;
  link.name = std::move(name);
  link.geometry = shape.makeGeometry();
  link.shape = std::move(shape);
  link.frame = frame;
  link.offset = offset;
  if (link.shape.type == Shape::Type::Mesh) setMeshBound(link);
  updateLinkBounds(link);
  bounding_radius_ = std::max(bounding_radius_, link.bounding_radius);
  links_.push_back(std::move(link));
}

RobotModel RobotModel::inflated(double margin) const {
  const std::vector<double> margins(links_.size(), margin);
  return inflated(margins);
}

RobotModel RobotModel::inflated(std::span<const double> margins) const {
  if (margins.size() != links_.size()) throw std::invalid_argument(type_name_ + ": one margin per link expected");
  RobotModel out = *this;  // joints, frames and unchanged geometry (meshes) are shared, not rebuilt
  out.bounding_radius_ = 0.0;
  for (std::size_t l = 0; l < out.links_.size(); ++l) {
    Link& link = out.links_[l];
    const double margin = margins[l];
    if (margin > 0.0 && link.shape.type == Shape::Type::Mesh) {
      link.clearance += margin;
      setMeshBound(link);
    }
    if (margin > 0.0 && link.shape.type != Shape::Type::Mesh) {
      // Links that only move in the plane need the margin in the plane only: growing them in z
      // would make wheels touch floors they clear by millimetres.
      const bool planar = link.moves_in_plane;
      if (planar && !upright(frame_zero_[link.frame] * link.offset) && upright(frame_zero_[link.frame])) {
        // A tilted primitive (a wheel): its bounding box in its upright frame, grown in x and y.
        Eigen::Vector3d lo, hi;
        link.shape.worldBounds(link.offset, lo, hi);
        link.shape = Shape::box(hi - lo + Eigen::Vector3d(2 * margin, 2 * margin, 0));
        link.offset = Eigen::Isometry3d::Identity();
        link.offset.translation() = 0.5 * (lo + hi);
      } else {
        const double grow_z = planar && upright(frame_zero_[link.frame] * link.offset) ? 0.0 : margin;
        Shape& shape = link.shape;
        switch (shape.type) {
          case Shape::Type::Box: shape.box_size += Eigen::Vector3d(2 * margin, 2 * margin, 2 * grow_z); break;
          case Shape::Type::Cylinder:
            shape.radius += margin;
            shape.length += 2.0 * grow_z;
            break;
          case Shape::Type::Capsule: shape.radius += margin; break;  // caps grow in z too: no flat ends
          case Shape::Type::Sphere: shape.radius += margin; break;
          case Shape::Type::Mesh: break;
        }
      }
      link.geometry = link.shape.makeGeometry();
      out.updateLinkBounds(link);
    }
    out.bounding_radius_ = std::max(out.bounding_radius_, link.bounding_radius);
  }
  return out;
}

bool RobotModel::rotates() const {
  if (base_ == BaseJoint::PlanarYaw || base_ == BaseJoint::SpatialYaw || base_ == BaseJoint::Rigid3 ||
      base_ == BaseJoint::Car)
    return true;
  for (const Joint& j : joints_)
    if (j.driven && j.type != Joint::Type::Prismatic) return true;
  return false;
}

double RobotModel::linkSweep(std::size_t l) const {
  const Link& link = links_.at(l);
  if (base_ == BaseJoint::Car) return 1.0 + bounding_radius_;
  // A point moves by at most sum_k |dq_k| * lever_k, which Cauchy-Schwarz bounds by |dq| x
  // sqrt(sum_k lever_k^2): translations have lever 1, a rotation the point's distance to its axis.
  double sum = base_ == BaseJoint::Fixed ? 0.0 : 1.0;
  if (base_ == BaseJoint::PlanarYaw || base_ == BaseJoint::SpatialYaw || base_ == BaseJoint::Rigid3)
    sum += link.bounding_radius * link.bounding_radius;
  const double tip = frame_reach_[link.frame] + link.offset.translation().norm() + link.shape_radius;
  for (int frame = link.frame; frame > 0;) {
    const Joint& j = joints_[frame - 1];
    if (j.driven) {
      const double lever = j.type == Joint::Type::Prismatic ? 1.0 : tip - frame_reach_[frame];
      sum += lever * lever;
    }
    frame = j.parent_frame;
  }
  return std::sqrt(sum);
}

int RobotModel::translationDims() const {
  switch (base_) {
    case BaseJoint::Fixed: return 0;
    case BaseJoint::Planar:
    case BaseJoint::PlanarYaw:
    case BaseJoint::Car: return 2;
    default: return 3;
  }
}

int RobotModel::baseStorage() const {
  switch (base_) {
    case BaseJoint::Fixed: return 0;
    case BaseJoint::Planar: return 2;
    case BaseJoint::PlanarYaw:
    case BaseJoint::Car:
    case BaseJoint::Spatial: return 3;
    case BaseJoint::SpatialYaw: return 4;
    case BaseJoint::Rigid3: return 7;
  }
  return 0;
}

spaces::Space RobotModel::makeSpace(std::span<const double> lower, std::span<const double> upper, int group) const {
  if (static_cast<int>(lower.size()) != translationDims() || static_cast<int>(upper.size()) != translationDims())
    throw spaces::SpaceError(type_name_ + " takes " + std::to_string(translationDims()) + " translation bounds");
  spaces::Space s;
  // The car's (x, y, yaw) is one component: its metric and geodesics couple position and heading.
  if (base_ == BaseJoint::Car) {
    s.addReedsShepp(lower, upper, kCarTurningRadius, group);
  } else {
    if (!lower.empty()) s.addReal(lower, upper, group);
    switch (base_) {
      case BaseJoint::PlanarYaw:
      case BaseJoint::SpatialYaw: s.addSO2(group); break;
      case BaseJoint::Rigid3: s.addSO3(group); break;
      default: break;
    }
  }
  // Joint coordinates in order: runs of intervals become one R^n component, angles SO(2).
  std::vector<double> lo, hi;
  auto flush = [&] {
    if (!lo.empty()) s.addReal(lo, hi, group);
    lo.clear();
    hi.clear();
  };
  for (const Joint& j : joints_) {
    if (!j.driven) continue;
    if (j.angle) {
      flush();
      s.addSO2(group);
    } else {
      lo.push_back(j.lower);
      hi.push_back(j.upper);
    }
  }
  flush();
  return s;
}

Eigen::Vector3d RobotModel::basePosition(const double* q) const {
  switch (base_) {
    case BaseJoint::Fixed: return base_offset_;
    case BaseJoint::Planar:
    case BaseJoint::PlanarYaw:
    case BaseJoint::Car: return Eigen::Vector3d(q[0], q[1], 0.0) + base_offset_;
    default: return Eigen::Vector3d(q[0], q[1], q[2]) + base_offset_;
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

void RobotModel::framePoses(const double* q, Eigen::Isometry3d* out) const {
  out[0] = basePose(q);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const Joint& joint = joints_[j];
    out[j + 1] = out[joint.parent_frame] * joint.origin * jointMotion(joint, joint.driven ? q[joint.coordinate] : 0.0);
  }
}

int RobotModel::frameIndex(const std::string& name) const {
  for (std::size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].child_link == name || joints_[j].name == name) return static_cast<int>(j) + 1;
  for (const Link& link : links_)
    if (link.name == name) return link.frame;
  return -1;
}

std::vector<std::string> RobotModel::frameNames() const {
  std::vector<std::string> names;
  for (const Joint& joint : joints_)
    if (!joint.child_link.empty()) names.push_back(joint.child_link);
  for (const Link& link : links_)
    if (std::find(names.begin(), names.end(), link.name) == names.end()) names.push_back(link.name);
  return names;
}

void RobotModel::linkPoses(const double* q, Eigen::Isometry3d* out) const {
  if (joints_.empty()) {
    const Eigen::Isometry3d base = basePose(q);
    for (std::size_t l = 0; l < links_.size(); ++l) out[l] = base * links_[l].offset;
    return;
  }
  std::array<Eigen::Isometry3d, kMaxJoints + 1> frames;
  framePoses(q, frames.data());
  for (std::size_t l = 0; l < links_.size(); ++l) out[l] = frames[links_[l].frame] * links_[l].offset;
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

RobotModel makeMobileCarDisk() {
  // car_disk.urdf: the robot frame at z = -0.2 (the replaced root origin), the y joint 0.05 above,
  // the cylinder's centre 0.1 above that. Upright, so yaw leaves it unchanged.
  RobotModel robot("MobileCarDisk", BaseJoint::Car, -0.2);
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation().z() = 0.05 + 0.1;
  robot.addLink("disk", Shape::cylinder(0.2, 0.2), offset);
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
