#include "partial_section.hpp"

#include "task_steering.hpp"

#include <algorithm>
#include <cmath>

namespace fibtree::engine::detail {

bool PartialSectionSearch::run() {
  if (planner.solved()) return true;
  const PathSnapshot* base = child.solution();
  const PartialMap* map = tree.node(node).children.size() == 1 ? tree.partialMap(tree.node(node).children[0]) : nullptr;
  const Steering* steering = planner.setup().steering.get();
  // The section follows the TCP path with the tool axis held (task_steering.hpp).
  std::shared_ptr<const TaskSteering> holding;
  if (const auto* task = dynamic_cast<const TaskSteering*>(steering); task && settings.steer_tool_axis) {
    PropagationSettings propagation = task->settings();
    propagation.steer_tool_axis = true;
    holding = task->withSettings(propagation);
    steering = holding.get();
  }
  if (!base || !map || !steering || base->states.size() < 2) return false;
  const spaces::Space& space = planner.space();
  const spaces::Space& base_space = child.space();
  const std::size_t n = static_cast<std::size_t>(space.storageSize());
  std::vector<double> goal(n);
  {
    spaces::Rng fixed(0);
    planner.setup().goal->sampleGoal(fixed, goal.data());
  }
  // Waypoints at most waypoint_spacing apart along the child's path: a long segment's lift lies
  // far from the open state, and the null-space pull towards it turns the arm on the way.
  std::vector<std::vector<double>> dense{base->states.front()};
  for (std::size_t k = 1; k < base->states.size(); ++k) {
    const double length = base_space.distance(base->states[k - 1].data(), base->states[k].data());
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / settings.waypoint_spacing)));
    for (int p = 1; p <= pieces; ++p) {
      std::vector<double> point(base->states[k].size());
      base_space.interpolate(base->states[k - 1].data(), base->states[k].data(), static_cast<double>(p) / pieces, point.data());
      dense.push_back(std::move(point));
    }
  }
  // The child's path ends within the child's goal threshold of the node's TCP target, wider than
  // the node's own: the search goes on to the target itself.
  {
    std::vector<double> target(base_space.storageSize());
    if (map->project(goal.data(), target.data())) {
      const double length = base_space.distance(dense.back().data(), target.data());
      const int pieces = static_cast<int>(std::ceil(length / settings.waypoint_spacing));
      const std::vector<double> end = dense.back();
      for (int p = 1; p <= pieces; ++p) {
        std::vector<double> point(target.size());
        base_space.interpolate(end.data(), target.data(), static_cast<double>(p) / pieces, point.data());
        dense.push_back(std::move(point));
      }
    }
  }
  const std::size_t waypoints = dense.size();
  struct Open {
    VertexId vertex;
    std::size_t next;  ///< the waypoint to reach next
    double distance;   ///< of the vertex's projection to its previous waypoint
    int attempts = 0;  ///< attempts already spent from this state towards `next`
  };
  std::vector<Open> open{{0, 1, 0.0, 0}};
  // Depth first along the base path: the highest waypoint index first, then the nearer state.
  auto before = [](const Open& a, const Open& b) { return a.next != b.next ? a.next < b.next : a.distance > b.distance; };
  std::vector<double> lifted(n), projected(base_space.storageSize());
  std::vector<double> chain;
  const std::size_t budget = waypoints * static_cast<std::size_t>(settings.max_expansions_per_waypoint);
  for (std::size_t pops = 0; !open.empty() && pops < budget; ++pops) {
    if (stop && stop->stopRequested()) return false;
    std::pop_heap(open.begin(), open.end(), before);
    const Open at = open.back();
    open.pop_back();
    const double* from = planner.store().state(at.vertex);
    const double* waypoint = dense[at.next].data();
    const bool last_waypoint = at.next + 1 == waypoints;
    for (int attempt = at.attempts; attempt < settings.propagation_attempts; ++attempt) {
      // The first attempt lifts from the open state (the nearest IK solution), the others from
      // random seeds; a lift in collision is drawn again (up to lift_tries times): the tool axis
      // of a valid lift is one the arm can hold at that waypoint.
      bool lifted_ok = false;
      for (int tries = 0; tries < settings.lift_tries && !lifted_ok; ++tries) {
        std::copy(from, from + n, lifted.begin());
        if (last_waypoint && attempt == 0 && tries == 0) {
          std::copy(goal.begin(), goal.end(), lifted.begin());  // the node's goal projects onto it
        } else if (!(attempt == 0 && tries == 0 ? map->liftNear(waypoint, rng, lifted.data())
                                                : map->lift(waypoint, rng, lifted.data()))) {
          continue;
        }
        lifted_ok = planner.motion().checker().isValid(lifted.data(), ctx);
      }
      if (!lifted_ok) continue;
      chain.clear();
      steering->steer(from, lifted.data(), ctx, chain);
      if (chain.empty()) continue;
      std::vector<std::vector<double>> states;
      for (std::size_t k = 0; k * n < chain.size(); ++k) states.emplace_back(chain.begin() + k * n, chain.begin() + (k + 1) * n);
      bool reached = false;
      const VertexId last = planner.addChain(at.vertex, states, ctx, &reached, nullptr, stop);
      if (reached) return true;
      if (last == at.vertex) continue;
      const double* end = planner.store().state(last);
      bool duplicate = false;
      for (const Open& o : open) duplicate = duplicate || space.distance(planner.store().state(o.vertex), end) < 1e-6;
      if (duplicate || !map->project(end, projected.data())) continue;
      const double off = base_space.distance(projected.data(), waypoint);
      if (off > settings.restriction_accuracy || last_waypoint) continue;
      open.push_back({last, at.next + 1, off, 0});
      std::push_heap(open.begin(), open.end(), before);
      // First success: the state's remaining attempts wait until the search backtracks to it.
      if (settings.first_success && attempt + 1 < settings.propagation_attempts) {
        open.push_back({at.vertex, at.next, at.distance, attempt + 1});
        std::push_heap(open.begin(), open.end(), before);
        break;
      }
    }
  }
  return planner.solved();
}

}  // namespace fibtree::engine::detail
