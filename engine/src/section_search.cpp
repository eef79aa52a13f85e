#include "section_search.hpp"

#include <algorithm>
#include <set>

namespace fibtree::engine::detail {

bool SectionSearch::run() {
  if (children.empty() || planner.solved()) return planner.solved();
  for (const NodePlanner* c : children)
    if (!c->solution()) return false;  // a child's path is not published yet
  return children.size() == 1 ? sequential() : parallel();
}

// The node's goal as a full state: the region's sample (the projected goal for a ball).
std::vector<double> SectionSearch::goalReference() const {
  std::vector<double> goal(planner.space().storageSize());
  spaces::Rng fixed(0);
  planner.setup().goal->sampleGoal(fixed, goal.data());
  return goal;
}

std::vector<double> SectionSearch::lift(const double* base_state, const std::vector<double>& fiber_template) const {
  std::vector<double> q = fiber_template;
  tree.insert(tree.node(node).children[0], base_state, q.data());
  return q;
}

bool SectionSearch::sequential() {
  const PathSnapshot& base = *children[0]->solution();
  const std::vector<double> start = planner.setup().start;
  const std::vector<double> goal = goalReference();
  // Fiber first: move the fiber to its goal value at the base start, then follow the base path.
  std::vector<std::vector<double>> chain;
  chain.push_back(lift(base.states.front().data(), goal));
  for (std::size_t k = 1; k < base.states.size(); ++k) chain.push_back(lift(base.states[k].data(), goal));
  chain.push_back(goal);
  bool reached = false;
  std::size_t valid = 0;
  VertexId last = planner.addChain(0, chain, ctx, &reached, &valid, stop);
  if (reached || stopped()) return reached;
  // Fiber last: follow the base path with the start's fiber, then move the fiber.
  chain.clear();
  for (std::size_t k = 1; k < base.states.size(); ++k) chain.push_back(lift(base.states[k].data(), start));
  chain.push_back(lift(base.states.back().data(), goal));
  chain.push_back(goal);
  last = planner.addChain(0, chain, ctx, &reached, &valid, stop);
  if (reached) return true;
  // Side steps from where the fiber-last section stopped: base waypoint `valid` is next.
  return sideStep(last, base.states, valid + 1, 1);
}

bool SectionSearch::sideStep(VertexId from, const std::vector<std::vector<double>>& base, std::size_t next_base,
                             int depth) {
  if (depth > settings.side_step_depth || next_base >= base.size() || stopped()) return false;
  const spaces::Space& space = planner.space();
  const std::vector<double> goal = goalReference();
  const int child = tree.node(node).children[0];
  std::vector<double> base_here(children[0]->space().storageSize());
  tree.project(child, planner.store().state(from), base_here.data());
  std::vector<double> fiber(space.storageSize());
  for (int branch = 0; branch < settings.side_step_branching; ++branch) {
    for (int attempt = 0; attempt < settings.side_step_fiber_tries && !stopped(); ++attempt) {
      // Keep the base where it is and move the fiber to a random value: a side step.
      space.sampleUniform(rng, fiber.data());
      const std::vector<double> step = lift(base_here.data(), fiber);
      bool reached = false;
      std::size_t valid = 0;
      const VertexId side = planner.addChain(from, {step}, ctx, &reached, &valid, stop);
      if (reached) return true;
      if (valid == 0) continue;
      // From the side step, follow the rest of the base path with the new fiber (fiber last).
      std::vector<std::vector<double>> chain;
      for (std::size_t k = next_base; k < base.size(); ++k) chain.push_back(lift(base[k].data(), fiber));
      chain.push_back(lift(base.back().data(), goal));
      chain.push_back(goal);
      const VertexId last = planner.addChain(side, chain, ctx, &reached, &valid, stop);
      if (reached) return true;
      if (sideStep(last, base, next_base + valid, depth + 1)) return true;
      break;  // this branch is spent; try the next one
    }
  }
  return false;
}

std::vector<std::vector<int>> SectionSearch::permutations(int k) {
  std::vector<int> order(k);
  for (int i = 0; i < k; ++i) order[i] = i;
  std::size_t wanted = 1;
  for (int i = 2; i <= k && wanted < static_cast<std::size_t>(settings.max_permutations); ++i) wanted *= i;
  wanted = std::min<std::size_t>(wanted, static_cast<std::size_t>(std::max(1, settings.max_permutations)));
  std::vector<std::vector<int>> out{order};
  std::set<std::vector<int>> seen{order};
  while (out.size() < wanted) {
    bool added = false;
    for (int attempt = 0; attempt < 100 && !added; ++attempt) {
      for (int i = k - 1; i > 0; --i) std::swap(order[i], order[rng.below(static_cast<std::uint64_t>(i) + 1)]);
      if (seen.insert(order).second) {
        out.push_back(order);
        added = true;
      }
    }
    if (!added) break;
  }
  return out;
}

bool SectionSearch::parallel() {
  const FibrationNode& n = tree.node(node);
  const std::vector<double> start = planner.setup().start;
  const std::vector<double> goal = goalReference();
  const std::size_t k = children.size();
  // Synchronised pass: all robots move together, their paths merged by normalised arc length.
  std::set<double> params;
  for (const NodePlanner* c : children) {
    const PathSnapshot& p = *c->solution();
    const double total = p.cumulative.back();
    for (double s : p.cumulative) params.insert(total > 0 ? s / total : 1.0);
  }
  params.erase(0.0);
  std::vector<std::vector<double>> chain;
  std::vector<double> child_state;
  for (double s : params) {
    std::vector<double> q = start;
    for (std::size_t j = 0; j < k; ++j) {
      child_state.resize(children[j]->space().storageSize());
      children[j]->solution()->at(children[j]->space(), s, child_state.data());
      tree.insert(n.children[j], child_state.data(), q.data());
    }
    chain.push_back(std::move(q));
  }
  chain.push_back(goal);
  bool reached = false;
  planner.addChain(0, chain, ctx, &reached, nullptr, stop);
  if (reached) return true;
  // One robot after another along its whole path, over bounded unique orders.
  for (const auto& order : permutations(static_cast<int>(k))) {
    if (stopped()) return false;
    chain.clear();
    std::vector<double> q = start;
    for (int j : order) {
      const PathSnapshot& p = *children[j]->solution();
      for (std::size_t w = 1; w < p.states.size(); ++w) {
        tree.insert(n.children[j], p.states[w].data(), q.data());
        chain.push_back(q);
      }
    }
    chain.push_back(goal);
    planner.addChain(0, chain, ctx, &reached, nullptr, stop);
    if (reached) return true;
  }
  return false;
}

}  // namespace fibtree::engine::detail
