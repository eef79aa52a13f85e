#pragma once
// Internal: which base paths a time fiber's section search follows next (docs/DESIGN.md, Time).
// A route is a child path seen through the child's own child when it has exactly one (for
// path-velocity decomposition: the TCP path, so routes that round the pillar on different sides
// are far apart), else through the child's coordinates; routes are compared by the mean
// distance of points at equal arc-length fractions. A route the section search has already
// tried (and that did not reach the goal) is not worth another near copy.
// Threading: RouteMemory is used by one caller at a time (ChildBranches' caller).
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

class RouteMemory {
 public:
  /// `child`: the node whose paths are compared (the time fiber's child).
  RouteMemory(const FibrationTree& tree, int child, int points = 16);
  /// The route of a path of `child`: `points` points at equal arc-length fractions of its image.
  /// `of_image`: the path is one of the image node's already (a grandchild tree's).
  std::vector<std::vector<double>> route(const std::vector<std::vector<double>>& path, bool of_image = false) const;
  /// The mean distance from `route` to the nearest route tried (infinite when none was).
  double novelty(const std::vector<std::vector<double>>& route) const;
  void tried(std::vector<std::vector<double>> route) { tried_.push_back(std::move(route)); }
  std::size_t triedCount() const { return tried_.size(); }
  /// A wall: a state of `child` where a section was blocked for the rest of the time (kept as
  /// its image point), unless it lies within `radius` of a point every route passes (keepClear):
  /// such a wall would bar every route. Returns whether it was kept.
  bool wall(const std::vector<double>& child_state, double radius);
  /// A state of `child` every route passes (the start, the goal).
  void keepClear(const std::vector<double>& child_state);
  std::size_t wallCount() const { return walls_.size(); }
  /// The least distance from a path's image (its segments) to a wall (infinite when none is known).
  double clearance(const std::vector<std::vector<double>>& path, bool of_image = false) const;

 private:
  const FibrationTree& tree_;
  int child_;
  int image_;  ///< the node routes are seen in: the child's only child, else the child
  int points_;
  std::vector<std::vector<std::vector<double>>> tried_;
  std::vector<std::vector<double>> walls_;  ///< image points
  std::vector<std::vector<double>> clear_;  ///< image points no wall may be near
  std::vector<std::vector<double>> image(const std::vector<std::vector<double>>& path, bool of_image) const;
};

/// Of `candidates` (paths of the child), the index of the one whose route is farthest from the
/// routes tried (the first on ties; 0 when none were tried). `of_image` as for route().
std::size_t mostNovel(const RouteMemory& memory, const std::vector<std::vector<std::vector<double>>>& candidates,
                      bool of_image = false);

}  // namespace fibtree::engine::detail
