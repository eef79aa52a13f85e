#include "fibtree/engine/path_check.hpp"

#include <cmath>

namespace fibtree::engine {

namespace {

// A timed robot's segment must go forwards in time and within its speed limit; names the robot.
std::string timeViolation(const spaces::Space& space, const Problem& problem, const double* a, const double* b) {
  for (std::size_t r = 0; r < problem.robots.size(); ++r) {
    const int g = static_cast<int>(r);
    const int axis = space.timeAxis(g);
    if (axis < 0) continue;
    const double dt = b[axis] - a[axis];
    const double move = space.configDistance(a, b, g);
    const double v_max = space.maxVelocity(g);
    if (!(dt >= 0.0)) return "robot " + problem.robots[r].name + " goes back in time (dt = " + std::to_string(dt) + " s)";
    if (move > v_max * dt * (1.0 + 1e-9) + 1e-12)
      return "robot " + problem.robots[r].name + " moves " + std::to_string(move) + " in " + std::to_string(dt) +
             " s, faster than its max_velocity " + std::to_string(v_max);
  }
  return {};
}

// Each TCP of the scenario's task-space edges inside its TCP robot's box, widened by the
// propagation's tolerance (5 mm) twice over: the planners hold it at their iterates.
std::string taskViolation(const Problem& problem, const double* q) {
  constexpr double kTcpTolerance = 0.01;
  for (int i = 1; i < problem.tree.size(); ++i) {
    if (!problem.tree.partialMap(i)) continue;
    const std::vector<double> tcp = problem.tree.projectFromRoot(i, q);
    const spaces::Space& box = problem.tree.node(i).space;
    for (int k = 0; k < box.storageSize(); ++k) {
      const double x = tcp[static_cast<std::size_t>(k)];
      if (!(x >= box.lowerBound(k) - kTcpTolerance && x <= box.upperBound(k) + kTcpTolerance))
        return "the TCP of " + problem.tree.node(i).name + " leaves its box (coordinate " + std::to_string(k) + " = " +
               std::to_string(x) + ", box [" + std::to_string(box.lowerBound(k)) + ", " + std::to_string(box.upperBound(k)) +
               "] +- " + std::to_string(kTcpTolerance) + ")";
    }
  }
  return {};
}

}  // namespace

PathCheck checkPath(const Problem& problem, const std::vector<std::vector<double>>& path, double resolution_fraction) {
  PathCheck out;
  const auto n = static_cast<std::size_t>(problem.space.storageSize());
  if (path.empty()) {
    out.reason = "the path is empty";
    return out;
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != n) {
      out.reason = "state " + std::to_string(i) + " has " + std::to_string(path[i].size()) + " values, expected " +
                   std::to_string(n);
      return out;
    }
  }
  const spaces::Space& space = problem.space;
  constexpr double kSameState = 1e-9;
  if (space.distance(path.front().data(), problem.start.data()) > kSameState) {
    out.reason = "the path does not start at the start";
    out.state = path.front();
    return out;
  }
  if (const double late = problem.goalTimeExcess(path.back().data()); late > kSameState) {
    out.reason = "the path ends at t = " + std::to_string(path.back()[static_cast<std::size_t>(problem.goal_time_axis)]) +
                 ", outside the goal's time window [" + std::to_string(problem.goal_time_min) + ", " +
                 std::to_string(problem.goal_time_max) + "]";
    out.state = path.back();
    return out;
  }
  const double goal_distance = problem.goalDistance(path.back().data());
  if (goal_distance > problem.goal_threshold + kSameState) {
    out.reason = "the path ends " + std::to_string(goal_distance) + " from the goal (threshold " +
                 std::to_string(problem.goal_threshold) + ")";
    out.state = path.back();
    return out;
  }
  const auto checker = problem.makeChecker();
  const collision::MotionValidator motion(checker, resolution_fraction);
  collision::CollisionContext ctx;
  std::vector<double> q(n);
  if (const std::string why = checker->explainInvalid(path.front().data()); !why.empty()) {
    out.reason = "state 0: " + why;
    out.segment = 0;
    out.state = path.front();
    return out;
  }
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const double* a = path[s].data();
    const double* b = path[s + 1].data();
    if (const std::string why = timeViolation(space, problem, a, b); !why.empty()) {
      out.segment = static_cast<int>(s);
      out.state = path[s + 1];
      out.reason = "segment " + std::to_string(s) + ": " + why;
      return out;
    }
    if (const std::string why = taskViolation(problem, b); !why.empty()) {
      out.segment = static_cast<int>(s);
      out.state = path[s + 1];
      out.reason = "state " + std::to_string(s + 1) + ": " + why;
      return out;
    }
    const int steps = motion.segmentCount(a, b, ctx);
    const spaces::Geodesic segment(space, a, b);
    for (int i = 1; i <= steps; ++i) {  // in order, so the first bad state is the earliest
      segment.point(static_cast<double>(i) / steps, q.data());
      if (!checker->isValid(q.data(), ctx)) {
        out.segment = static_cast<int>(s);
        out.state = q;
        out.reason = "segment " + std::to_string(s) + " at fraction " + std::to_string(static_cast<double>(i) / steps) +
                     ": " + checker->explainInvalid(q.data());
        return out;
      }
    }
  }
  out.valid = true;
  return out;
}

}  // namespace fibtree::engine
