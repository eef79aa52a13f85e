#include "task_steering.hpp"

#include <Eigen/Cholesky>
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
  const Eigen::Vector3d x_b = kin.position(q_b);
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(q_a, n);
  Eigen::Matrix<double, 3, Eigen::Dynamic> jac(3, n);
  Eigen::Vector3d x = kin.jacobian(q.data(), jac);
  double error = (x_b - x).norm();
  if (error <= settings_.tolerance) return iterates;
  const Eigen::Vector3d x_a = x, line = (x_b - x_a) / error;
  const double length = error;
  // The TCP's displacement from its nearest point on the segment x_a - x_b.
  auto offSegment = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return p - (x_a + std::clamp((p - x_a).dot(line), 0.0, length) * line);
  };
  const Eigen::Matrix3d damping = settings_.damping * settings_.damping * Eigen::Matrix3d::Identity();
  Eigen::VectorXd f(n), pull(n), next(n);
  int non_improving = 0;
  for (int step = 0; step < settings_.max_steps; ++step) {
    // dq = J+ e + N (f_lim + (q_b - q)), with J+ = J^T (J J^T + lambda^2 I)^-1 and N = I - J+ J.
    const Eigen::Matrix<double, Eigen::Dynamic, 3> pinv = jac.transpose() * (jac * jac.transpose() + damping).inverse();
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
    const Eigen::VectorXd dq = pinv * (x_b - x) + (secondary - pinv * (jac * secondary));
    if (!dq.allFinite()) break;
    next = q + settings_.step * dq;
    bool crossed = false;  // a joint past its limit ends the edge (as the authors' FK failure does)
    for (int i = 0; i < n && !crossed; ++i)
      crossed = !wraps[static_cast<std::size_t>(i)] && (next[i] < space.lowerBound(i) || next[i] > space.upperBound(i));
    if (crossed) break;
    space.enforceBounds(next.data());  // wraps the angles
    Eigen::Vector3d x_next = kin.jacobian(next.data(), jac);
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
      x_next = kin.jacobian(next.data(), jac);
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
