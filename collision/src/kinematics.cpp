#include "fibtree/collision/kinematics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <stdexcept>

namespace fibtree::collision {

FrameKinematics::FrameKinematics(std::shared_ptr<const RobotModel> model, spaces::Space space,
                                 const std::string& frame_name)
    : model_(std::move(model)), space_(std::move(space)), frame_name_(frame_name) {
  if (!model_) throw std::invalid_argument("kinematics: no robot model");
  if (model_->base() == BaseJoint::Rigid3 || model_->base() == BaseJoint::Car)
    throw std::invalid_argument("robot " + model_->typeName() +
                                ": task-space kinematics needs a fixed, planar or spatial base (not SE(3) or a car)");
  frame_ = model_->frameIndex(frame_name);
  if (frame_ < 0) {
    std::string known;
    for (const auto& n : model_->frameNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("robot " + model_->typeName() + " has no frame '" + frame_name + "' (it has: " + known + ")");
  }
  for (int f = frame_; f != 0; f = model_->joints()[static_cast<std::size_t>(f - 1)].parent_frame)
    chain_.insert(chain_.begin(), f - 1);
  int needed = model_->baseStorage();
  for (const Joint& j : model_->joints())
    if (j.driven) needed = std::max(needed, j.coordinate + 1);
  if (space_.storageSize() != needed)
    throw std::invalid_argument("robot " + model_->typeName() + ": its space has " + std::to_string(space_.storageSize()) +
                                " coordinates, the model drives " + std::to_string(needed));
}

Eigen::Vector3d FrameKinematics::position(const double* q) const {
  std::array<Eigen::Isometry3d, RobotModel::kMaxJoints + 1> frames;
  model_->framePoses(q, frames.data());
  return frames[static_cast<std::size_t>(frame_)].translation();
}

Eigen::Vector3d FrameKinematics::jacobian(const double* q, Eigen::Matrix<double, 3, Eigen::Dynamic>& jac) const {
  return jacobians(q, jac, nullptr, nullptr);
}

Eigen::Vector3d FrameKinematics::jacobians(const double* q, Eigen::Matrix<double, 3, Eigen::Dynamic>& jac,
                                           Eigen::Matrix<double, 3, Eigen::Dynamic>* angular,
                                           Eigen::Matrix3d* rotation) const {
  std::array<Eigen::Isometry3d, RobotModel::kMaxJoints + 1> frames;
  model_->framePoses(q, frames.data());
  const Eigen::Vector3d p = frames[static_cast<std::size_t>(frame_)].translation();
  if (rotation) *rotation = frames[static_cast<std::size_t>(frame_)].linear();
  jac.setZero(3, coordinates());
  if (angular) angular->setZero(3, coordinates());
  const Eigen::Vector3d base = frames[0].translation();
  const Eigen::Vector3d yaw_column = Eigen::Vector3d::UnitZ().cross(p - base);
  switch (model_->base()) {
    case BaseJoint::Planar:
    case BaseJoint::PlanarYaw:
      jac(0, 0) = 1.0;
      jac(1, 1) = 1.0;
      if (model_->base() == BaseJoint::PlanarYaw) {
        jac.col(2) = yaw_column;
        if (angular) angular->col(2) = Eigen::Vector3d::UnitZ();
      }
      break;
    case BaseJoint::Spatial:
    case BaseJoint::SpatialYaw:
      jac.leftCols<3>().setIdentity();
      if (model_->base() == BaseJoint::SpatialYaw) {
        jac.col(3) = yaw_column;
        if (angular) angular->col(3) = Eigen::Vector3d::UnitZ();
      }
      break;
    default: break;
  }
  for (int j : chain_) {
    const Joint& joint = model_->joints()[static_cast<std::size_t>(j)];
    if (!joint.driven) continue;
    const Eigen::Isometry3d& child = frames[static_cast<std::size_t>(j) + 1];
    const Eigen::Vector3d axis = child.linear() * joint.axis;
    if (joint.type == Joint::Type::Prismatic) {
      jac.col(joint.coordinate) = axis;
    } else {
      jac.col(joint.coordinate) = axis.cross(p - child.translation());
      if (angular) angular->col(joint.coordinate) = axis;
    }
  }
  return p;
}

bool FrameKinematics::solveFrom(const Eigen::Vector3d& target, double* q, const IkSettings& settings,
                                int* iterations) const {
  const int n = coordinates();
  Eigen::Matrix<double, 3, Eigen::Dynamic> jac(3, n);
  Eigen::Map<Eigen::VectorXd> state(q, n);
  const Eigen::Matrix3d damping = settings.damping * settings.damping * Eigen::Matrix3d::Identity();
  int it = 0;
  bool converged = false;
  for (;; ++it) {
    const Eigen::Vector3d p = jacobian(q, jac);
    Eigen::Vector3d e = target - p;
    if (!e.allFinite()) break;
    if (e.cwiseAbs().maxCoeff() <= settings.tolerance) {
      converged = true;
      break;
    }
    if (it >= settings.max_iterations) break;
    const double norm = e.norm();
    if (norm > settings.error_clamp) e *= settings.error_clamp / norm;
    const Eigen::Matrix3d a = jac * jac.transpose() + damping;
    Eigen::VectorXd dq = jac.transpose() * a.ldlt().solve(e);
    for (int i = 0; i < n; ++i) dq[i] = std::clamp(dq[i], -settings.step_clamp, settings.step_clamp);
    state += dq;
    space_.enforceBounds(q);
  }
  if (iterations) *iterations = it;
  return converged;
}

bool FrameKinematics::solve(const Eigen::Vector3d& target, spaces::Rng& rng, double* q, const IkSettings& settings,
                            IkStats* stats, const Interrupt& interrupt) const {
  if (stats) ++stats->lifts;
  if (target.allFinite()) {
    for (int r = 0; r < settings.restarts; ++r) {
      if (r > 0 && interrupt()) break;
      space_.sampleUniform(rng, q);
      int steps = 0;
      const bool ok = solveFrom(target, q, settings, &steps);
      if (stats) {
        ++stats->restarts;
        stats->iterations += static_cast<std::uint64_t>(steps);
      }
      if (ok) return true;
    }
  }
  if (stats) ++stats->failures;
  return false;
}

}  // namespace fibtree::collision
