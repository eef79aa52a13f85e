#pragma once
// Partial fibrations (the paper's third kind): an edge whose child coordinates are a nonlinear
// function of some of the parent's (project), with a right inverse that may fail (lift). The
// task-space edge is the one built in: arms of the parent node onto the positions of a frame of
// each (their TCPs), lifted back by position-only inverse kinematics.
//
// Threading: immutable after construction; project() and lift() are const and may be called
// from any thread at once.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fibtree/collision/kinematics.hpp"
#include "fibtree/spaces/rng.hpp"

namespace fibtree::engine {

class PartialMap {
 public:
  virtual ~PartialMap() = default;
  virtual int childSize() const = 0;
  /// The parent-state coordinates the map reads (project) and writes (lift): a partial edge has
  /// no fiber over them, the lift sets all of them.
  virtual const std::vector<int>& parentAxes() const = 0;
  /// The child state of a parent state; false (child untouched) when the parent has no image.
  virtual bool project(const double* parent, double* child) const = 0;
  /// Writes one preimage of `child` into the map's coordinates of `parent` (the others are left
  /// as they are); false when no lift was found.
  virtual bool lift(const double* child, spaces::Rng& rng, double* parent) const = 0;
  /// A lift near the map's coordinates already in `parent` (the local solution first), else lift().
  virtual bool liftNear(const double* child, spaces::Rng& rng, double* parent) const { return lift(child, rng, parent); }
  virtual std::string describe() const = 0;
};

/// One arm of a task-space edge: its kinematics and where its state starts in the parent node.
struct TaskArm {
  std::shared_ptr<const collision::FrameKinematics> kinematics;
  int parent_offset = 0;
};

/// Arms onto their TCP positions, 3 child coordinates per arm in order. Project is forward
/// kinematics (no image when a joint is outside its limits); lift solves each arm's IK on its own.
class TaskSpaceMap final : public PartialMap {
 public:
  TaskSpaceMap(std::vector<TaskArm> arms, collision::IkSettings ik = {});
  int childSize() const override { return 3 * static_cast<int>(arms_.size()); }
  const std::vector<int>& parentAxes() const override { return parent_axes_; }
  bool project(const double* parent, double* child) const override;
  bool lift(const double* child, spaces::Rng& rng, double* parent) const override;
  bool liftNear(const double* child, spaces::Rng& rng, double* parent) const override;
  std::string describe() const override;
  const std::vector<TaskArm>& arms() const { return arms_; }
  const collision::IkSettings& ik() const { return ik_; }

 private:
  std::vector<TaskArm> arms_;
  collision::IkSettings ik_;
  std::vector<int> parent_axes_;
};

}  // namespace fibtree::engine
