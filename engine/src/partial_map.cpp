#include "fibtree/engine/partial_map.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace fibtree::engine {

TaskSpaceMap::TaskSpaceMap(std::vector<TaskArm> arms, collision::IkSettings ik) : arms_(std::move(arms)), ik_(ik) {
  if (arms_.empty()) throw std::invalid_argument("a task-space map needs at least one arm");
  for (const TaskArm& arm : arms_) {
    if (!arm.kinematics) throw std::invalid_argument("a task-space arm has no kinematics");
    for (int i = 0; i < arm.kinematics->coordinates(); ++i) parent_axes_.push_back(arm.parent_offset + i);
  }
}

bool TaskSpaceMap::project(const double* parent, double* child) const {
  for (const TaskArm& arm : arms_)
    if (!arm.kinematics->space().satisfiesBounds(parent + arm.parent_offset)) return false;
  for (std::size_t a = 0; a < arms_.size(); ++a) {
    const Eigen::Vector3d p = arms_[a].kinematics->position(parent + arms_[a].parent_offset);
    for (int k = 0; k < 3; ++k) child[3 * a + static_cast<std::size_t>(k)] = p[k];
  }
  return true;
}

bool TaskSpaceMap::lift(const double* child, spaces::Rng& rng, double* parent) const {
  bool ok = true;
  for (std::size_t a = 0; a < arms_.size() && ok; ++a) {
    const Eigen::Vector3d target(child[3 * a], child[3 * a + 1], child[3 * a + 2]);
    ok = arms_[a].kinematics->solve(target, rng, parent + arms_[a].parent_offset, ik_);
  }
  return ok;
}

bool TaskSpaceMap::liftNear(const double* child, spaces::Rng& rng, double* parent) const {
  std::vector<double> hint(parent, parent + (parent_axes_.empty() ? 0 : parent_axes_.back() + 1));
  bool ok = true;
  for (std::size_t a = 0; a < arms_.size() && ok; ++a) {
    const Eigen::Vector3d target(child[3 * a], child[3 * a + 1], child[3 * a + 2]);
    double* q = parent + arms_[a].parent_offset;
    ok = arms_[a].kinematics->solveFrom(target, q, ik_);
  }
  if (ok) return true;
  std::copy(hint.begin(), hint.end(), parent);  // the local solve moved it: start the restarts clean
  return lift(child, rng, parent);
}

std::string TaskSpaceMap::describe() const {
  std::string out = "task space of";
  for (const TaskArm& arm : arms_) out += " " + arm.kinematics->model().typeName() + "." + arm.kinematics->frameName();
  return out;
}

}  // namespace fibtree::engine
