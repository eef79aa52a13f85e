#include "fibtree/engine/problem.hpp"

#include <cmath>
#include <stdexcept>

namespace fibtree::engine {

std::shared_ptr<const collision::ValidityChecker> Problem::makeChecker() const {
  std::vector<collision::RobotPlacement> placements;
  placements.reserve(robots.size());
  for (const RobotInstance& r : robots) placements.push_back({r.model, r.state_offset});
  return std::make_shared<collision::ValidityChecker>(space, world, std::move(placements), true);
}

void Problem::validate() const {
  const auto n = static_cast<std::size_t>(space.storageSize());
  if (n == 0) throw std::invalid_argument("problem: the root space is empty");
  if (!world) throw std::invalid_argument("problem: no world");
  if (robots.empty()) throw std::invalid_argument("problem: no robots");
  if (start.size() != n) throw std::invalid_argument("problem: start has the wrong size");
  if (goal.size() != n) throw std::invalid_argument("problem: goal has the wrong size");
  if (!space.isFinite(start.data())) throw std::invalid_argument("problem: start is not finite");
  if (!space.isFinite(goal.data())) throw std::invalid_argument("problem: goal is not finite");
  if (!(goal_threshold >= 0.0) || !std::isfinite(goal_threshold))
    throw std::invalid_argument("problem: goal threshold must be finite and >= 0");
  for (const RobotInstance& r : robots)
    if (!r.model || r.state_offset < 0 || r.state_offset >= space.storageSize())
      throw std::invalid_argument("problem: robot " + r.name + " is not placed inside the root state");
}

}  // namespace fibtree::engine
