#include "task_steering.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace fibtree::engine::detail {
namespace {

// Per coordinate of an arm's state: true where the space wraps (SO(2)), so differences go the short way.
std::vector<bool> wrapping(const spaces::Space& space) {
  std::vector<bool> wraps(static_cast<std::size_t>(space.storageSize()), false);
  for (const auto& c : space.components())
    if (c.kind == spaces::ComponentKind::SO2) wraps[static_cast<std::size_t>(c.offset)] = true;
  return wraps;
}

double difference(double to, double from, bool wraps) {
  double d = to - from;
  if (wraps) d = std::remainder(d, 2.0 * std::numbers::pi);
  return d;
}

// True when a joint of q lies past its limit (angles of SO(2) coordinates wrap and have none).
bool crossesLimit(const spaces::Space& space, const std::vector<bool>& wraps, const Eigen::VectorXd& q) {
  for (int i = 0; i < static_cast<int>(q.size()); ++i)
    if (!wraps[static_cast<std::size_t>(i)] && (q[i] < space.lowerBound(i) || q[i] > space.upperBound(i))) return true;
  return false;
}

}  // namespace

TaskSteering::TaskSteering(std::shared_ptr<const TaskSpaceMap> map, spaces::Space tcp_boxes,
                           std::shared_ptr<const collision::MotionValidator> motion, PropagationSettings settings)
    : map_(std::move(map)), child_space_(std::move(tcp_boxes)), motion_(std::move(motion)), settings_(settings) {}

std::vector<std::vector<double>> TaskSteering::controller(std::size_t arm, const double* q_a, const double* q_b) const {
  const collision::FrameKinematics& kin = *map_->arms()[arm].kinematics;
  const spaces::Space& space = kin.space();
  const int n = kin.coordinates();
  const std::vector<bool> wraps = wrapping(space);
  std::vector<std::vector<double>> iterates;
  if (!space.satisfiesBounds(q_a) || !space.satisfiesBounds(q_b)) return iterates;
  // The TCP aims at the target's TCP clamped into the arm's box: a restriction sample perturbed
  // in joint space has its TCP centimetres off a thin task box, and the straight TCP line towards
  // it would leave the box (ending the edge) where the clamped one stays inside (the box is convex).
  Eigen::Vector3d x_b = kin.position(q_b);
  if (settings_.clamp_target_to_box)
    for (int k = 0; k < 3; ++k) {
      const int c = 3 * static_cast<int>(arm) + k;
      x_b[k] = std::clamp(x_b[k], child_space_.lowerBound(c), child_space_.upperBound(c));
    }
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(q_a, n);
  Eigen::Matrix<double, 3, Eigen::Dynamic> jac(3, n), angular(3, n);
  Eigen::Matrix3d rotation;
  Eigen::Vector3d x = kin.jacobians(q.data(), jac, &angular, &rotation);
  double error = (x_b - x).norm();
  if (error <= settings_.tolerance) return iterates;
  const Eigen::Vector3d x_a = x, line = (x_b - x_a) / error;
  // steer_tool_axis: the tool axis turns from q_a's to q_b's in step with the TCP's progress.
  const Eigen::Vector3d axis_a = rotation.col(2);
  Eigen::Vector3d axis_b = axis_a;
  if (settings_.steer_tool_axis) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> unused(3, n);
    Eigen::Matrix3d rotation_b;
    kin.jacobians(q_b, unused, nullptr, &rotation_b);
    axis_b = rotation_b.col(2);
  }
  const double turn = std::acos(std::clamp(axis_a.dot(axis_b), -1.0, 1.0));
  const Eigen::Vector3d turn_about =
      turn > 1e-9 && turn < 3.14159 ? Eigen::Vector3d(axis_a.cross(axis_b).normalized()) : Eigen::Vector3d::Zero();
  auto axisAt = [&](double progress) -> Eigen::Vector3d {
    if (turn_about.isZero()) return axis_a;
    return Eigen::AngleAxisd(std::clamp(progress, 0.0, 1.0) * turn, turn_about) * axis_a;
  };
  const double length = error;
  // The TCP's displacement from its nearest point on the segment x_a - x_b.
  auto offSegment = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return p - (x_a + std::clamp((p - x_a).dot(line), 0.0, length) * line);
  };
  const Eigen::Matrix3d damping = settings_.damping * settings_.damping * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d axis_damping = settings_.axis_damping * settings_.axis_damping * Eigen::Matrix3d::Identity();
  Eigen::VectorXd f(n), pull(n), next(n), free(n);
  // One controller step with the joints where `free` is 0 held: dq = J+ e + N (f_lim + (q_b - q)),
  // J+ = J^T (J J^T + lambda^2 I)^-1, N = I - J+ J. With steer_tool_axis, the tool axis's tilt
  // (towards its wanted direction) is a second task in N, and the pull lives in the null space of both.
  auto solveStep = [&](const Eigen::VectorXd& secondary) -> Eigen::VectorXd {
    const Eigen::Matrix<double, 3, Eigen::Dynamic> j = jac * free.asDiagonal();
    const Eigen::Matrix<double, Eigen::Dynamic, 3> pinv = j.transpose() * (j * j.transpose() + damping).inverse();
    const Eigen::VectorXd pulled = free.asDiagonal() * secondary;
    Eigen::VectorXd dq = pinv * (x_b - x);
    if (!settings_.steer_tool_axis) return dq + pulled - pinv * (j * pulled);
    // Tilt rate of the tool axis z: the angular velocity's part normal to z.
    const Eigen::Vector3d z = rotation.col(2);
    const Eigen::Matrix3d normal = Eigen::Matrix3d::Identity() - z * z.transpose();
    const Eigen::Matrix<double, 3, Eigen::Dynamic> a = normal * angular * free.asDiagonal();
    const Eigen::Matrix<double, 3, Eigen::Dynamic> a_null = a - (a * pinv) * j;  // a N
    const Eigen::Matrix<double, Eigen::Dynamic, 3> a_pinv =
        a_null.transpose() * (a_null * a_null.transpose() + axis_damping).inverse();
    // The axis wanted once this step's share of the TCP error is done.
    const Eigen::Vector3d wanted = axisAt(1.0 - (1.0 - settings_.step) * (x_b - x).norm() / length);
    dq += a_pinv * (z.cross(wanted) / settings_.step - a * dq);
    Eigen::VectorXd rest = pulled - pinv * (j * pulled);  // N pulled
    rest -= a_pinv * (a_null * rest);                     // and out of the axis task
    return dq + rest;
  };
  int non_improving = 0;
  for (int step = 0; step < settings_.max_steps; ++step) {
    for (int i = 0; i < n; ++i) {
      const double lo = space.lowerBound(i), hi = space.upperBound(i);
      f[i] = 0.0;
      if (!wraps[static_cast<std::size_t>(i)]) {
        if (q[i] < lo + settings_.limit_margin) f[i] = lo + settings_.limit_margin - q[i];
        if (q[i] > hi - settings_.limit_margin) f[i] = hi - settings_.limit_margin - q[i];
      }
      pull[i] = difference(q_b[i], q[i], wraps[static_cast<std::size_t>(i)]);
    }
    const Eigen::VectorXd secondary = f + pull;
    free.setOnes();
    Eigen::VectorXd dq = solveStep(secondary);
    if (!dq.allFinite()) break;
    next = q + settings_.step * dq;
    bool crossed = crossesLimit(space, wraps, next);
    // Saturation: a joint the step would carry past its limit is held where it is and the step
    // is solved again by the others (the authors' controller ends the edge there, which on the
    // maze's near-limit IK solutions ended most edges within a few steps).
    for (int pass = 0; pass < n && crossed && settings_.saturate_limits; ++pass) {
      for (int i = 0; i < n; ++i)
        if (!wraps[static_cast<std::size_t>(i)] && (next[i] < space.lowerBound(i) || next[i] > space.upperBound(i)))
          free[i] = 0.0;
      if (free.sum() < 1.0) break;
      dq = solveStep(secondary);
      if (!dq.allFinite()) break;
      next = q + settings_.step * dq;
      crossed = crossesLimit(space, wraps, next);
    }
    if (crossed) break;  // a joint past its limit ends the edge (as the authors' FK failure does)
    space.enforceBounds(next.data());  // wraps the angles
    Eigen::Vector3d x_next = kin.jacobians(next.data(), jac, &angular, &rotation);
    // Corrector: the null-space motion drifts the TCP off its line to second order (centimetres
    // over a long edge, past x_b too); pull it back onto the segment x_a - x_b by Newton steps.
    for (int c = 0; c < settings_.corrector_steps; ++c) {
      const Eigen::Vector3d off = offSegment(x_next);
      if (off.norm() <= settings_.tolerance) break;
      const Eigen::Matrix<double, Eigen::Dynamic, 3> p =
          jac.transpose() * (jac * jac.transpose() + damping).inverse();
      Eigen::VectorXd corrected = next - p * off;
      bool inside = true;
      for (int i = 0; i < n && inside; ++i)
        inside = wraps[static_cast<std::size_t>(i)] || (corrected[i] >= space.lowerBound(i) && corrected[i] <= space.upperBound(i));
      if (!inside || !corrected.allFinite()) break;
      space.enforceBounds(corrected.data());
      next = corrected;
      x_next = kin.jacobians(next.data(), jac, &angular, &rotation);
    }
    // Off the segment by more than the tolerance (a limit or a singular pose): the edge ends.
    if (offSegment(x_next).norm() > settings_.line_tolerance) break;
    const double next_error = (x_b - x_next).norm();
    if (next_error <= settings_.tolerance) {
      iterates.emplace_back(next.data(), next.data() + n);
      break;
    }
    if (next_error >= error) {
      if (++non_improving > settings_.max_non_improving) break;
    } else if (!settings_.cumulative_non_improving) {
      non_improving = 0;
    }
    iterates.emplace_back(next.data(), next.data() + n);
    q = next;
    x = x_next;
    error = next_error;
  }
  return iterates;
}

bool TaskSteering::tcpInBox(const double* node_state) const {
  std::vector<double> tcp(static_cast<std::size_t>(map_->childSize()));
  if (!map_->project(node_state, tcp.data())) return false;
  for (int i = 0; i < map_->childSize(); ++i)
    if (tcp[static_cast<std::size_t>(i)] < child_space_.lowerBound(i) - settings_.tcp_tolerance ||
        tcp[static_cast<std::size_t>(i)] > child_space_.upperBound(i) + settings_.tcp_tolerance)
      return false;
  return true;
}

void TaskSteering::steer(const double* from, const double* to, collision::CollisionContext& ctx,
                         std::vector<double>& out) const {
  const spaces::Space& space = motion_->checker().space();
  const std::size_t n = static_cast<std::size_t>(space.storageSize());
  const auto& arms = map_->arms();
  std::vector<std::vector<std::vector<double>>> lists(arms.size());
  std::size_t longest = 0;
  for (std::size_t a = 0; a < arms.size(); ++a) {
    lists[a] = controller(a, from + arms[a].parent_offset, to + arms[a].parent_offset);
    longest = std::max(longest, lists[a].size());
  }
  if (longest == 0) return;
  // Zip the arms by normalised progress; coordinates outside the arms move linearly.
  std::vector<double> state(n), last(from, from + n), candidate;
  bool have_pending = false;
  std::vector<double> pending(n);
  for (std::size_t k = 1; k <= longest; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(longest);
    space.interpolate(from, to, s, state.data());
    for (std::size_t a = 0; a < arms.size(); ++a) {
      const auto& list = lists[a];
      const double* q = from + arms[a].parent_offset;  // an arm that cannot move holds its start
      if (!list.empty()) {
        const auto reached = settings_.zip_by_index ? k : static_cast<std::size_t>(std::ceil(s * static_cast<double>(list.size())));
        q = list[std::min(list.size(), std::max<std::size_t>(reached, 1)) - 1].data();
      }
      std::copy(q, q + arms[a].kinematics->coordinates(), state.begin() + arms[a].parent_offset);
    }
    // Thin: only states min_spacing from the last kept one are checked and kept; the last valid
    // iterate is kept whatever its spacing.
    double dist = 0.0;
    for (std::size_t i = 0; i < n; ++i) dist += (state[i] - last[i]) * (state[i] - last[i]);
    const bool final_state = k == longest;
    if (std::sqrt(dist) < settings_.min_spacing && !final_state) {
      pending = state;
      have_pending = true;
      continue;
    }
    if (!tcpInBox(state.data()) || !motion_->checkMotion(last.data(), state.data(), ctx)) {
      // Keep the last valid iterate that was skipped for spacing, when its segment is valid.
      if (have_pending && tcpInBox(pending.data()) && motion_->checkMotion(last.data(), pending.data(), ctx))
        out.insert(out.end(), pending.begin(), pending.end());
      break;
    }
    out.insert(out.end(), state.begin(), state.end());
    last = state;
    have_pending = false;
  }
}

void TaskGoal::sampleGoal(spaces::Rng& rng, double* out) const {
  std::copy(reference_.begin(), reference_.end(), out);
  if (!map_->lift(target_.data(), rng, out)) std::copy(reference_.begin(), reference_.end(), out);
}

double TaskGoal::tcpDistance(const double* q) const {
  std::vector<double> image(target_.size());
  if (!map_->project(q, image.data())) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (std::size_t p = 0; p + 2 < image.size(); p += 3) {
    double d2 = 0.0;
    for (std::size_t k = p; k < p + 3; ++k) d2 += (image[k] - target_[k]) * (image[k] - target_[k]);
    sum += std::sqrt(d2);
  }
  return sum;
}

PartialRestrictionSampler::PartialRestrictionSampler(const FibrationTree& tree, int node,
                                                     std::vector<const NodePlanner*> children,
                                                     const PlannerSettings& settings)
    : tree_(tree), node_(node), children_(children), children_sampler_(tree, node, std::move(children), settings) {}

bool PartialRestrictionSampler::sampleOrReject(spaces::Rng& rng, double* out, double* scratch) const {
  tree_.node(node_).space.sampleUniform(rng, out);
  const auto& ids = tree_.node(node_).children;
  for (std::size_t k = 0; k < children_.size(); ++k) {
    children_sampler_.sampleChild(*children_[k], rng, scratch);
    if (const PartialMap* map = tree_.partialMap(ids[k])) {
      lifts_.fetch_add(1, std::memory_order_relaxed);
      if (!map->lift(scratch, rng, out)) {
        failures_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    } else {
      tree_.insert(ids[k], scratch, out);
    }
  }
  return true;
}

void PartialRestrictionSampler::sample(spaces::Rng& rng, double* out, double* scratch) const {
  for (int attempt = 0; attempt < 8; ++attempt)
    if (sampleOrReject(rng, out, scratch)) return;
  tree_.node(node_).space.sampleUniform(rng, out);  // lifts keep failing: a plain sample
}

}  // namespace fibtree::engine::detail
