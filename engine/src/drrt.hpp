#pragma once
// Internal: dRRT (discrete RRT over the tensor product of per-robot PRM roadmaps; Solovey, Salzman
// and Halperin 2016, as the paper's decomposition benchmark runs it) on a decomposition tree.
#include <cstdint>
#include <vector>

#include "fibtree/engine/problem.hpp"
#include "fibtree/engine/settings.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "ompl_bridge.hpp"
#include "solve_context.hpp"

namespace fibtree::engine::detail {

/// Plans over the leaves of the decomposition tree `settings.tree` names (the scenario's, else one
/// node per robot): a PRM per robot for `settings.drrt_roadmap_time_s` seconds (inside the time
/// limit), then discrete-RRT coordination over their tensor product with robot-link checks. A
/// tree that is not a root with leaf children covering it is bad input; a roadmap that does not
/// join its robot's start and goal ends the solve unsolved (message "roadmap-failure: ...").
void runDrrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
             scheduler::StopToken& stop, Result& result);

/// The direction oracle for one robot at roadmap vertex `at`: the neighbour whose direction from
/// `at` is closest to that of `target` under the authors' pseudo-angle, computed with `space`'s
/// metric; `at` itself when it has no neighbours. Exposed for the brute-force test.
std::uint32_t drrtOracle(const spaces::Space& space, const Roadmap& roadmap, std::uint32_t at, const double* target);

/// The pseudo-angle pi (1 - clamp((d(v,u) + d(v,r) - d(u,r)) / (2 min(d(v,u), d(v,r))), 0, 1)):
/// 0 when u lies on the way from v to r, pi when it points away.
double drrtPseudoAngle(double d_vu, double d_vr, double d_ur);

}  // namespace fibtree::engine::detail
