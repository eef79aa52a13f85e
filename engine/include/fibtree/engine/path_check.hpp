#pragma once
// Independent re-validation of a path: fresh checker, nothing shared with a planner's state.
#include <string>
#include <vector>

#include "fibtree/engine/problem.hpp"

namespace fibtree::engine {

struct PathCheck {
  bool valid = false;
  int segment = -1;            ///< first failing segment (-1: none, or the failure is not a segment)
  std::vector<double> state;   ///< the first bad state (storage layout), when there is one
  std::string reason;
};

/// Checks that `path` (root states) starts at the start, ends in the goal region, and that every
/// state along every segment, cut at `resolution_fraction` of each robot's extent, is in bounds
/// and collision-free. The default is 10x finer than the planners' 0.001.
PathCheck checkPath(const Problem& problem, const std::vector<std::vector<double>>& path,
                    double resolution_fraction = 0.0001);

}  // namespace fibtree::engine
