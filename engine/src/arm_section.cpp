#include "arm_section.hpp"

#include <algorithm>
#include <numeric>

namespace fibtree::engine::detail {

bool ArmSectionSearch::run() {
  if (planner.solved()) return true;
  const std::vector<int>& ids = tree.node(node).children;
  std::vector<const PathSnapshot*> paths;
  for (const NodePlanner* c : children) {
    const std::size_t count = c->publishedPaths();
    if (count == 0) return false;
    paths.push_back(c->publishedPath(count - 1));
  }
  const std::size_t n = static_cast<std::size_t>(planner.space().storageSize());
  const std::vector<double> start(planner.store().state(0), planner.store().state(0) + n);
  // The root state with child k at state index[k] of its path.
  auto compose = [&](const std::vector<std::size_t>& index) {
    std::vector<double> q = start;
    for (std::size_t k = 0; k < paths.size(); ++k) tree.insert(ids[k], paths[k]->states[index[k]].data(), q.data());
    return q;
  };
  // Propagations from `from` towards goal samples, each one from the last state reached.
  std::vector<double> goal(n), chain;
  auto towardsGoal = [&](VertexId from) {
    for (int a = 0; a < settings.goal_attempts && !planner.solved(); ++a) {
      if (stop && stop->stopRequested()) return;
      planner.setup().goal->sampleGoal(rng, goal.data());
      chain.clear();
      planner.setup().steering->steer(planner.store().state(from), goal.data(), ctx, chain);
      std::vector<std::vector<double>> states;
      for (std::size_t k = 0; k * n < chain.size(); ++k) states.emplace_back(chain.begin() + k * n, chain.begin() + (k + 1) * n);
      bool reached = false;
      from = planner.addChain(from, states, ctx, &reached, nullptr, stop);
    }
  };
  auto addSection = [&](const std::vector<std::vector<std::size_t>>& indices) {
    std::vector<std::vector<double>> states;
    for (const auto& index : indices) states.push_back(compose(index));
    bool reached = false;
    std::size_t valid = 0;
    const VertexId last = planner.addChain(0, states, ctx, &reached, &valid, stop);
    if (!reached && valid == states.size()) towardsGoal(last);
  };
  // All arms together: step t of T puts arm k at its fraction t / T.
  std::size_t longest = 0;
  for (const PathSnapshot* p : paths) longest = std::max(longest, p->states.size() - 1);
  {
    std::vector<std::vector<std::size_t>> indices;
    for (std::size_t t = 1; t <= longest; ++t) {
      std::vector<std::size_t> index;
      for (const PathSnapshot* p : paths) index.push_back((t * (p->states.size() - 1) + longest - 1) / longest);
      indices.push_back(std::move(index));
    }
    addSection(indices);
  }
  // One arm at a time.
  std::vector<std::size_t> order(paths.size());
  std::iota(order.begin(), order.end(), 0);
  for (int tried = 0; tried < settings.max_orders && !planner.solved(); ++tried) {
    if (stop && stop->stopRequested()) break;
    std::vector<std::vector<std::size_t>> indices;
    std::vector<std::size_t> index(paths.size(), 0);
    for (std::size_t k : order)
      for (std::size_t i = 1; i < paths[k]->states.size(); ++i) {
        index[k] = i;
        indices.push_back(index);
      }
    addSection(indices);
    if (!std::next_permutation(order.begin(), order.end())) break;
  }
  return planner.solved();
}

}  // namespace fibtree::engine::detail
