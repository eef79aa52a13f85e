#include "fibtree/engine/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fibtree::engine {

std::shared_ptr<const collision::ValidityChecker> Problem::makeChecker() const {
  std::vector<collision::RobotPlacement> placements;
  placements.reserve(robots.size());
  for (const RobotInstance& r : robots) placements.push_back({r.model, r.state_offset});
  return std::make_shared<collision::ValidityChecker>(space, world, std::move(placements), true);
}

double Problem::goalTimeExcess(const double* q) const {
  if (goal_time_axis < 0) return 0.0;
  const double t = q[goal_time_axis];
  return std::max({0.0, goal_time_min - t, t - goal_time_max});
}

bool Problem::inGoal(const double* q) const {
  return goalDistance(q) <= goal_threshold && goalTimeExcess(q) == 0.0;
}

double Problem::goalDistance(const double* q) const {
  if (goal_time_axis >= 0 && !goal_map) {
    double sq = 0.0;
    for (int g = 0; g < space.groupCount(); ++g) {
      const double d = space.configDistance(q, goal.data(), g);
      sq += d * d;
    }
    return std::sqrt(sq) + goalTimeExcess(q);
  }
  if (!goal_map) return space.distance(q, goal.data());
  std::vector<double> image(static_cast<std::size_t>(goal_map->childSize()));
  if (!goal_map->project(q, image.data())) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (std::size_t p = 0; p + 2 < image.size(); p += 3) {
    double d2 = 0.0;
    for (std::size_t k = p; k < p + 3; ++k) d2 += (image[k] - goal_task[k]) * (image[k] - goal_task[k]);
    sum += std::sqrt(d2);
  }
  return sum + goalTimeExcess(q);
}

std::vector<std::string> Problem::axisNames() const {
  std::vector<std::string> names;
  for (const RobotInstance& r : robots) {
    std::vector<std::string> base;
    switch (r.model->base()) {
      case collision::BaseJoint::Fixed: break;
      case collision::BaseJoint::Planar: base = {"x", "y"}; break;
      case collision::BaseJoint::PlanarYaw:
      case collision::BaseJoint::Car: base = {"x", "y", "yaw"}; break;
      case collision::BaseJoint::Spatial: base = {"x", "y", "z"}; break;
      case collision::BaseJoint::SpatialYaw: base = {"x", "y", "z", "yaw"}; break;
      case collision::BaseJoint::Rigid3: base = {"x", "y", "z", "yaw", "pitch", "roll"}; break;
    }
    const bool timed = r.space.timeAxis(0) >= 0;
    const int joints = r.space.dof() - static_cast<int>(base.size()) - (timed ? 1 : 0);
    std::vector<std::string> own = base;
    for (int j = 1; j <= joints; ++j) own.push_back(std::string(1, 'q').append(std::to_string(j)));
    if (timed) own.push_back("t");
    if (joints < 0) {  // a space the base does not describe: number its coordinates
      own.clear();
      for (int i = 0; i < r.space.dof(); ++i) own.push_back(std::string(1, 'c').append(std::to_string(i + 1)));
    }
    for (const std::string& n : own) names.push_back(r.name + "." + n);
  }
  return names;
}

FibrationTree Problem::rootOnlyTree() const {
  std::vector<NodeRobot> robots_of_root;
  for (const RobotInstance& r : robots) {
    NodeRobot nr{r.name, r.model, r.space, {}};
    for (int i = 0; i < r.space.storageSize(); ++i) nr.root_axes.push_back(r.state_offset + i);
    robots_of_root.push_back(std::move(nr));
  }
  FibrationTree t;
  t.addNode(name.empty() ? "root" : name, std::move(robots_of_root));
  t.finish(space.metric());
  return t;
}

void Problem::validate() const {
  const auto n = static_cast<std::size_t>(space.storageSize());
  if (n == 0) throw std::invalid_argument("problem: the root space is empty");
  if (!world) throw std::invalid_argument("problem: no world");
  if (robots.empty()) throw std::invalid_argument("problem: no robots");
  for (double extent : space.groupExtents())  // each robot's extent sets its motion-check step
    if (!(extent > 0.0) || !std::isfinite(extent))
      throw std::invalid_argument("problem: every robot's extent must be finite and > 0 (it sets the check step)");
  if (!std::isfinite(space.maxExtent()))  // the default range is a share of it
    throw std::invalid_argument("problem: the space's extent must be finite and > 0");
  if (start.size() != n) throw std::invalid_argument("problem: start has the wrong size");
  if (goal.size() != n) throw std::invalid_argument("problem: goal has the wrong size");
  if (!space.isFinite(start.data())) throw std::invalid_argument("problem: start is not finite");
  if (!space.isFinite(goal.data())) throw std::invalid_argument("problem: goal is not finite");
  for (const auto* which : {&start, &goal}) {
    if (space.satisfiesBounds(which->data())) continue;
    std::string where;  // the first coordinate outside its axis bounds, when one is
    for (int i = 0; i < space.storageSize() && where.empty(); ++i)
      if (!((*which)[i] >= space.lowerBound(i) && (*which)[i] <= space.upperBound(i)))
        where = " (coordinate " + std::to_string(i) + ": " + std::to_string((*which)[i]) + " not in [" +
                std::to_string(space.lowerBound(i)) + ", " + std::to_string(space.upperBound(i)) + "])";
    throw std::invalid_argument(std::string("problem: the ") + (which == &start ? "start" : "goal") +
                                " is outside the space's bounds" + where);
  }
  if (!(goal_threshold >= 0.0) || !std::isfinite(goal_threshold))
    throw std::invalid_argument("problem: goal threshold must be finite and >= 0");
  for (const RobotInstance& r : robots)
    if (!r.model || r.state_offset < 0 || r.state_offset + r.space.storageSize() > space.storageSize())
      throw std::invalid_argument("problem: robot " + r.name + " is not placed inside the root state");
  if (goal_map) {
    if (static_cast<int>(goal_task.size()) != goal_map->childSize() || goal_map->childSize() % 3 != 0)
      throw std::invalid_argument("problem: the task goal has the wrong size for its map");
    for (int a : goal_map->parentAxes())
      if (a < 0 || a >= space.storageSize()) throw std::invalid_argument("problem: the task goal's map reads outside the root state");
    if (!inGoal(goal.data()))
      throw std::invalid_argument("problem: the lifted goal state is not in its task goal region");
  }
  if (goal_time_axis >= 0) {
    if (goal_time_axis >= space.storageSize()) throw std::invalid_argument("problem: the goal's time axis is outside the root state");
    if (!(goal_time_min <= goal_time_max) || !std::isfinite(goal_time_min) || !std::isfinite(goal_time_max))
      throw std::invalid_argument("problem: the goal's time window is empty or not finite");
    if (!inGoal(goal.data())) throw std::invalid_argument("problem: the goal state is not in its time goal region");
  }
  if (tree.size() > 0 && tree.node(0).space.storageSize() != space.storageSize())
    throw std::invalid_argument("problem: the fibration tree's root does not match the root space");
  for (const auto& [planner, o] : planner_overrides) {
    const std::string where = std::string("problem: planner_overrides[") + toString(planner) + "].";
    if (o.range && !(*o.range > 0.0 && std::isfinite(*o.range)))
      throw std::invalid_argument(where + "range must be a finite number > 0");
    if (o.goal_bias && !(*o.goal_bias >= 0.0 && *o.goal_bias <= 1.0))
      throw std::invalid_argument(where + "goal_bias must be in [0, 1]");
  }
}

FibrationTree buildTree(const Problem& problem, TreeChoice choice) {
  if (choice == TreeChoice::Scenario) return problem.tree.size() > 0 ? problem.tree : problem.rootOnlyTree();
  FibrationTree tree = problem.rootOnlyTree();
  if (choice == TreeChoice::None || problem.robots.size() < 2) return tree;
  const std::vector<NodeRobot> all = tree.node(0).robots;
  if (choice == TreeChoice::Decomposition) {
    for (const NodeRobot& r : all) tree.connect(0, tree.addNode(r.name, {r}));
  } else {
    // Robot 1 first: each node drops the last robot of its parent.
    int parent = 0;
    for (std::size_t k = all.size() - 1; k >= 1; --k) {
      std::vector<NodeRobot> prefix(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k));
      std::string name = prefix.size() == 1 ? prefix[0].name : "[" + prefix.front().name + ".." + prefix.back().name + "]";
      const int child = tree.addNode(std::move(name), std::move(prefix));
      tree.connect(parent, child);
      parent = child;
    }
  }
  tree.finish(problem.space.metric());
  return tree;
}

}  // namespace fibtree::engine
