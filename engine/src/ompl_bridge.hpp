#pragma once
// Internal: OMPL's planners on a fibtree Problem (implemented in ompl_bridge.cpp).
#include <chrono>
#include <cstdint>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

/// Runs OMPL's planner `settings.planner` (ompl-rrt, -prrt, -est, -fmt, -lbtrrt, -qrrt) on the problem with the same validity checker, metric,
/// motion resolution, range and goal bias as fibtree's planners; fills `result` (status, path,
/// counts). Every collision context it creates polls `stop`, so long motion checks end with it.
/// ompl-qrrt plans over the levels of the prioritization chain `settings.tree` names (the
/// scenario's chain, else fibtree's prioritization tree) and refuses a chain OMPL 1.5.2 cannot
/// express (a level that is not a storage prefix of its parent, or a rotation in a fiber).
void solveWithOmpl(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                   std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop,
                   Result& result);

}  // namespace fibtree::engine::detail

namespace fibtree::engine::detail {

/// One robot's PRM roadmap, copied out of OMPL into plain arrays. Vertex 0 is the start, vertex 1
/// the goal. Threading: a value; immutable once built.
struct Roadmap {
  int state_size = 0;
  std::vector<double> states;                          ///< vertex v at [v * state_size, ...)
  std::vector<std::vector<std::uint32_t>> neighbours;  ///< per vertex, its roadmap edges
  std::uint64_t collision_checks = 0;
  std::size_t edges = 0;

  std::size_t size() const { return neighbours.size(); }
  const double* state(std::uint32_t v) const { return states.data() + static_cast<std::size_t>(v) * state_size; }
  /// True when vertices a and b are in one connected component (breadth-first search).
  bool connects(std::uint32_t a, std::uint32_t b) const;
};

/// OMPL 1.5.2's PRM (10 nearest neighbours, the bridge's checker and samplers) on one robot's space,
/// with `start` and `goal` added first, grown until `until` or until `stop` trips.
Roadmap buildPrmRoadmap(const spaces::Space& space, std::shared_ptr<const collision::MotionValidator> motion,
                        const std::vector<double>& start, const std::vector<double>& goal, std::uint64_t seed,
                        std::chrono::steady_clock::time_point until, const scheduler::StopToken& stop);

}  // namespace fibtree::engine::detail
