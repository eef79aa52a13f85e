#include "partial_section.hpp"

#include <algorithm>
#include <cmath>

namespace fibtree::engine::detail {

bool PartialSectionSearch::run() {
  if (planner.solved()) return true;
  const PathSnapshot* base = child.solution();
  const PartialMap* map = tree.node(node).children.size() == 1 ? tree.partialMap(tree.node(node).children[0]) : nullptr;
  const Steering* steering = planner.setup().steering.get();
  if (!base || !map || !steering || base->states.size() < 2) return false;
  const spaces::Space& space = planner.space();
  const spaces::Space& base_space = child.space();
  const std::size_t n = static_cast<std::size_t>(space.storageSize());
  const std::size_t waypoints = base->states.size();
  std::vector<double> goal(n);
  {
    spaces::Rng fixed(0);
    planner.setup().goal->sampleGoal(fixed, goal.data());
  }
  struct Open {
    VertexId vertex;
    std::size_t next;  ///< the waypoint to reach next
    double distance;   ///< of the vertex's projection to its previous waypoint
  };
  std::vector<Open> open{{0, 1, 0.0}};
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
    const double* waypoint = base->states[at.next].data();
    const bool last_waypoint = at.next + 1 == waypoints;
    for (int attempt = 0; attempt < settings.propagation_attempts; ++attempt) {
      std::copy(from, from + n, lifted.begin());
      // The final waypoint's lift is the node's goal itself when the goal projects onto it.
      if (last_waypoint && attempt == 0) {
        std::copy(goal.begin(), goal.end(), lifted.begin());
      } else if (!(attempt == 0 ? map->liftNear(waypoint, rng, lifted.data()) : map->lift(waypoint, rng, lifted.data()))) {
        continue;  // the first attempt starts IK from the open state: the nearest solution, little null-space sweep
      }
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
      open.push_back({last, at.next + 1, off});
      std::push_heap(open.begin(), open.end(), before);
    }
  }
  return planner.solved();
}

}  // namespace fibtree::engine::detail
