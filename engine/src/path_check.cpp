#include "fibtree/engine/path_check.hpp"

#include <cmath>

namespace fibtree::engine {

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
    const int steps = motion.segmentCount(a, b, ctx);
    for (int i = 1; i <= steps; ++i) {  // in order, so the first bad state is the earliest
      space.interpolate(a, b, static_cast<double>(i) / steps, q.data());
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
