#pragma once
// Internal: the rest-pose hint for a fiber that completes robots whose base is planned below
// (issue 13, forest; docs/DESIGN.md "Search tails", "Fiber near its rest pose").
//
// Below a projection like Projection_SE2RN_R2 the node below plans the robot as its base disk,
// and the node itself adds the yaw and arm joints as its fiber. The base path fits the disk; the
// lifted robot fits along it only where its arm stays near the pose it has at the start and the
// goal (upright, inside the disk's column): a uniformly sampled arm swings up to a metre out,
// into the pillars and the other robots the base path passes close to. So with probability
// `bias` such fiber coordinates are drawn near a random point of the straight segment from the
// node's start to its goal (uniform in a box of half-width `radius` around it), else uniformly as
// in Alg. 5, which keeps restriction sampling probabilistically complete.
//
// Threading: immutable after construction; apply() is called concurrently by the workers.
#include <algorithm>
#include <array>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/spaces/rng.hpp"

namespace fibtree::engine::detail {

class FiberRestHint {
 public:
  /// The fiber coordinates of `node` that complete a mobile manipulator over its planar base: a
  /// robot whose position (two coordinates) a child covers and whose fiber includes real (joint)
  /// coordinates. A car's yaw over its position has no rest pose to stay near; a robot the fiber
  /// adds whole (a prioritization's ProjectionSubspace) plans its own path; a drone's tilt over
  /// its R^3 position is left out until measured (drones-in-pipe's leaves are tuned apart).
  static std::vector<int> restAxes(const FibrationTree& tree, int node) {
    const FibrationNode& n = tree.node(node);
    const std::vector<int>& fiber = tree.fiberAxes(node);
    auto inFiber = [&](int a) { return std::find(fiber.begin(), fiber.end(), a) != fiber.end(); };
    std::vector<int> axes;
    for (std::size_t r = 0; r < n.robots.size(); ++r) {
      const int first = n.state_offsets[r], size = n.robots[r].space.storageSize();
      std::vector<int> free;
      int covered = 0;
      bool joint = false;
      for (int a = first; a < first + size; ++a) {
        if (!inFiber(a)) {
          ++covered;
          continue;
        }
        free.push_back(a);
        for (const spaces::Component& c : n.robots[r].space.components())
          if (c.kind == spaces::ComponentKind::Real && !c.time && a - first >= c.offset && a - first < c.offset + c.size)
            joint = true;
      }
      if (covered == 2 && joint) axes.insert(axes.end(), free.begin(), free.end());
    }
    return axes;
  }

  FiberRestHint(const FibrationTree& tree, int node, std::vector<double> start, std::vector<double> goal, double bias,
                double radius)
      : space_(tree.node(node).space), axes_(restAxes(tree, node)), start_(std::move(start)), goal_(std::move(goal)),
        bias_(bias), radius_(radius) {}

  bool active() const { return bias_ > 0.0 && !axes_.empty(); }
  const std::vector<int>& axes() const { return axes_; }

  /// Overwrites the rest axes of the node state `out` with the hint, with probability `bias`.
  void apply(spaces::Rng& rng, double* out) const {
    if (!active() || !(rng.uniform01() < bias_)) return;
    constexpr std::size_t kStack = 256;
    const std::size_t n = static_cast<std::size_t>(space_.storageSize());
    std::array<double, kStack> stack;
    std::vector<double> heap(n > kStack ? n : 0);
    double* q = heap.empty() ? stack.data() : heap.data();
    space_.interpolate(start_.data(), goal_.data(), rng.uniform01(), q);
    space_.sampleUniformNear(rng, q, radius_, q);
    for (int a : axes_) out[a] = q[a];
  }

 private:
  const spaces::Space& space_;
  std::vector<int> axes_;
  std::vector<double> start_, goal_;
  double bias_, radius_;
};

}  // namespace fibtree::engine::detail
