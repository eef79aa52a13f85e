#include "fibtree/collision/world.hpp"

#include "fibtree/collision/robot.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fibtree::collision {

Shape Shape::box(const Eigen::Vector3d& size) {
  Shape s;
  s.type = Type::Box;
  s.box_size = size;
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = Type::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = Type::Sphere;
  s.radius = radius;
  return s;
}

Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.type = Type::Capsule;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::mesh(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles) {
  Shape s;
  s.type = Type::Mesh;
  s.vertices = std::move(vertices);
  s.triangles = std::move(triangles);
  return s;
}

double Shape::boundingRadius() const {
  switch (type) {
    case Type::Box: return 0.5 * box_size.norm();
    case Type::Cylinder: return std::hypot(radius, 0.5 * length);
    case Type::Sphere: return radius;
    case Type::Capsule: return radius + 0.5 * length;
    case Type::Mesh: {
      double r = 0.0;
      for (const auto& v : vertices) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0.0;
}

void Shape::worldBounds(const Eigen::Isometry3d& pose, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
  if (type == Type::Mesh) {
    lo.setConstant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const auto& v : vertices) {
      const Eigen::Vector3d w = pose * v;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    return;
  }
  // Half extents of the shape's local box, rotated: |R| * h bounds the rotated box.
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (type) {
    case Type::Box: half = 0.5 * box_size; break;
    case Type::Cylinder: half = Eigen::Vector3d(radius, radius, 0.5 * length); break;
    case Type::Sphere: half = Eigen::Vector3d::Constant(radius); break;
    case Type::Capsule: half = Eigen::Vector3d(radius, radius, 0.5 * length + radius); break;
    case Type::Mesh: break;
  }
  const Eigen::Vector3d extent = pose.linear().cwiseAbs() * half;
  lo = pose.translation() - extent;
  hi = pose.translation() + extent;
}

GeometryPtr Shape::makeGeometry() const {
  switch (type) {
    case Type::Box: return std::make_shared<fcl::Boxd>(box_size.x(), box_size.y(), box_size.z());
    case Type::Cylinder: return std::make_shared<fcl::Cylinderd>(radius, length);
    case Type::Sphere: return std::make_shared<fcl::Sphered>(radius);
    case Type::Capsule: return std::make_shared<fcl::Capsuled>(radius, length);
    case Type::Mesh: {
      if (triangles.empty()) throw std::invalid_argument("mesh has no triangles");
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> tris;
      tris.reserve(triangles.size());
      for (const auto& t : triangles) tris.emplace_back(t.x(), t.y(), t.z());
      model->beginModel();
      model->addSubModel(vertices, tris);
      model->endModel();
      model->computeLocalAABB();
      return model;
    }
  }
  throw std::logic_error("unknown shape type");
}

void World::add(std::string name, Shape shape, const Eigen::Isometry3d& pose) {
  Obstacle o;
  o.name = std::move(name);
  o.geometry = shape.makeGeometry();
  shape.worldBounds(pose, o.aabb_lo, o.aabb_hi);
  o.shape = std::move(shape);
  o.pose = pose;
  obstacles_.push_back(std::move(o));
}

void World::addFloor(std::string name, double height, double width) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, height - 0.05 - 0.001);
  add(std::move(name), Shape::box(Eigen::Vector3d(width, width, 0.1)), pose);
}

void MovingObstacle::stateAt(double t, double* out) const {
  const double f = std::clamp((t - time_start) / (time_goal - time_start), 0.0, 1.0);
  for (std::size_t i = 0; i < start.size(); ++i) out[i] = start[i] + f * (goal[i] - start[i]);
}

double MovingObstacle::speed() const {
  double sq = 0.0;
  for (std::size_t i = 0; i < start.size(); ++i) sq += (goal[i] - start[i]) * (goal[i] - start[i]);
  return std::sqrt(sq) / (time_goal - time_start);
}

void World::addMoving(MovingObstacle obstacle) {
  if (!obstacle.model) throw std::invalid_argument("moving obstacle " + obstacle.name + ": no model");
  if (!(obstacle.time_goal > obstacle.time_start) || !std::isfinite(obstacle.time_goal - obstacle.time_start))
    throw std::invalid_argument("moving obstacle " + obstacle.name + ": time_goal must be after time_start");
  if (obstacle.start.size() != obstacle.goal.size() || obstacle.start.empty())
    throw std::invalid_argument("moving obstacle " + obstacle.name + ": start and goal must have the same, non-zero size");
  for (std::size_t i = 0; i < obstacle.start.size(); ++i)
    if (!std::isfinite(obstacle.start[i]) || !std::isfinite(obstacle.goal[i]))
      throw std::invalid_argument("moving obstacle " + obstacle.name + ": states must be finite");
  moving_.push_back(std::move(obstacle));
}

}  // namespace fibtree::collision
