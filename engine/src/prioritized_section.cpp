#include "prioritized_section.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fibtree::engine::detail {

std::vector<char> PrioritizedSection::newRobots(const FibrationTree& tree, int node) {
  const FibrationNode& n = tree.node(node);
  std::vector<char> fresh(n.robots.size(), 0);
  if (n.children.size() != 1) return fresh;
  const FibrationNode& child = tree.node(n.children[0]);
  const std::vector<int>& fiber = tree.fiberAxes(node);
  for (std::size_t r = 0; r < n.robots.size(); ++r) {
    const int first = n.state_offsets[r], size = n.robots[r].space.storageSize();
    bool in_fiber = false;
    for (int a = first; a < first + size && !in_fiber; ++a)
      in_fiber = std::find(fiber.begin(), fiber.end(), a) != fiber.end();
    // A robot the child holds under another model (a reduction) is checked anew as well.
    bool held = false;
    for (const NodeRobot& c : child.robots)
      held = held || (c.model == n.robots[r].model && c.root_axes == n.robots[r].root_axes);
    fresh[r] = in_fiber || !held;
  }
  return fresh;
}

bool PrioritizedSection::applies(const FibrationTree& tree, int node) {
  if (tree.kindBelow(node) != FibrationKind::Sequential || tree.fiberAxes(node).empty()) return false;
  const std::vector<char> fresh = newRobots(tree, node);
  const auto count = std::count(fresh.begin(), fresh.end(), 1);
  return count > 0 && count < static_cast<std::ptrdiff_t>(fresh.size());
}

bool PrioritizedSection::run() {
  iterations_run = 0;
  if (planner.solved()) return true;
  const PathSnapshot* base = base_path ? base_path : child.solution();
  if (!base || !applies(tree, node)) return false;
  const FibrationNode& n = tree.node(node);
  const int child_id = n.children[0];
  const spaces::Space& space = planner.space();
  const spaces::Space& child_space = child.space();
  const std::size_t size = static_cast<std::size_t>(space.storageSize());
  const std::vector<char> moving = newRobots(tree, node);
  // The new robots' own space (their coordinates in node order): the search measures and
  // interpolates there, not over the whole team.
  std::vector<int> free_axes;
  spaces::Space free_space;
  for (std::size_t r = 0; r < n.robots.size(); ++r) {
    if (!moving[r]) continue;
    free_space.append(n.robots[r].space, free_space.groupCount());
    for (int a = n.state_offsets[r]; a < n.state_offsets[r] + n.robots[r].space.storageSize(); ++a)
      free_axes.push_back(a);
  }
  free_space.setMetric(space.metric());
  const std::size_t fsize = free_axes.size();
  auto freeOf = [&](const double* q, double* f) {
    for (std::size_t i = 0; i < fsize; ++i) f[i] = q[free_axes[i]];
  };

  const std::vector<double>& start = planner.setup().start;
  std::vector<double> goal(size);
  spaces::Rng fixed(0);
  planner.setup().goal->sampleGoal(fixed, goal.data());
  const double total = base->cumulative.back();
  auto fractionOf = [&](std::size_t w) { return total > 0.0 ? base->cumulative[w] / total : 1.0; };
  // How far a search state is from a sample: the new robots' distance, or the base's arc length
  // ahead to the sample's s, whichever is larger (so a step of `range` moves no robot further than
  // range). A sample behind the state is reached by waiting: s only moves forwards.
  auto distance = [&](double sa, const double* fa, double sb, const double* fb, double bound) {
    const double ds = std::max(0.0, sb - sa) * total;
    if (ds > bound) return ds;
    return std::max(ds, free_space.distanceWithin(fa, fb, bound));
  };

  // The node state with the child's state `c` on the base robots and the free values `f`.
  auto compose = [&](const double* c, const double* f, double* out) {
    std::copy(start.begin(), start.end(), out);
    tree.insert(child_id, c, out);
    for (std::size_t i = 0; i < fsize; ++i) out[free_axes[i]] = f[i];
  };
  std::vector<double> child_state(static_cast<std::size_t>(child_space.storageSize()));
  auto baseAt = [&](double s) { base->at(child_space, s, child_state.data()); };

  // The search's vertices: s, the node-tree vertex and the free values of each.
  std::vector<double> progress{0.0};
  std::vector<VertexId> ids{0};
  std::vector<double> frees(fsize);
  freeOf(start.data(), frees.data());
  std::vector<double> goal_free(fsize), sample_free(fsize), to_free(fsize), step_free(fsize), from_free(fsize);
  freeOf(goal.data(), goal_free.data());
  std::vector<double> toward(size), scratch(size), hint_scratch(new_robot_hint ? size : 0);
  std::vector<std::vector<double>> chain;
  std::vector<double> chain_s;
  for (std::uint64_t it = 0; it < settings.iterations; ++it) {
    if (stop && stop->stopRequested()) break;
    ++iterations_run;
    // Sample (s, free values).
    double s = 1.0;
    if (rng.uniform01() < settings.goal_bias) {
      sample_free = goal_free;
    } else {
      s = rng.uniform01();
      if (rng.uniform01() < settings.hint) {
        // Near the child's values at s (its lift), the rest near the start-goal segment or the
        // new robots' own plan.
        baseAt(s);
        space.interpolate(start.data(), goal.data(), s, toward.data());
        tree.insert(child_id, child_state.data(), toward.data());
        if (new_robot_hint) new_robot_hint(rng, toward.data(), hint_scratch.data());
        space.sampleUniformNear(rng, toward.data(), settings.hint_radius, scratch.data());
      } else {
        space.sampleUniform(rng, scratch.data());
      }
      freeOf(scratch.data(), sample_free.data());
    }
    // Nearest vertex; one ahead of s along the base path waits there (its s stays).
    std::size_t near = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < ids.size(); ++v) {
      const double d = distance(progress[v], &frees[v * fsize], s, sample_free.data(), best);
      if (d < best) {
        best = d;
        near = v;
      }
    }
    if (!(best > 0.0) || !std::isfinite(best)) continue;
    const double s0 = progress[near];
    std::copy(frees.begin() + static_cast<std::ptrdiff_t>(near * fsize),
              frees.begin() + static_cast<std::ptrdiff_t>((near + 1) * fsize), from_free.begin());
    // Steer by at most the node's range.
    const double t = std::min(1.0, planner.setup().range / best);
    const double s1 = s0 + t * std::max(0.0, s - s0);
    free_space.interpolate(from_free.data(), sample_free.data(), t, to_free.data());
    // Cut the edge at the child's waypoints strictly between s0 and s1, so that the base robots
    // move on the child's own segments.
    chain.clear();
    chain_s.clear();
    for (std::size_t w = 1; w + 1 < base->states.size() && s1 > s0; ++w) {
      const double f = fractionOf(w);
      if (f <= s0 || f >= s1) continue;
      free_space.interpolate(from_free.data(), to_free.data(), (f - s0) / (s1 - s0), step_free.data());
      std::vector<double> q(size);
      compose(base->states[w].data(), step_free.data(), q.data());
      chain.push_back(std::move(q));
      chain_s.push_back(f);
    }
    baseAt(s1);
    chain.emplace_back(size);
    compose(child_state.data(), to_free.data(), chain.back().data());
    chain_s.push_back(s1);
    // Check the new robots along each piece (from the vertex's own state); keep what passed.
    VertexId parent = ids[near];
    const double* prev = planner.store().state(parent);
    for (std::size_t k = 0; k < chain.size(); ++k) {
      if (!planner.motion().checkMotionOf(prev, chain[k].data(), moving, ctx)) break;
      bool reached = false;
      const VertexId id = planner.addCheckedState(parent, chain[k].data(), stop, &reached);
      if (id == kNoVertex) return planner.solved();  // the tree is full or the memory spent
      if (reached) return true;
      progress.push_back(chain_s[k]);
      ids.push_back(id);
      frees.resize(frees.size() + fsize);
      freeOf(chain[k].data(), &frees[frees.size() - fsize]);
      parent = id;
      prev = chain[k].data();
    }
  }
  return planner.solved();
}

std::optional<bool> PrioritizedRuns::tryRun(const SectionInputs& inputs, spaces::Rng& rng, const PlannerSettings& settings,
                                            const std::function<void(spaces::Rng&, double*, double*)>& new_robot_hint) {
  const std::size_t paths = inputs.child.publishedPaths();
  if (inputs.planner.solved() || paths == 0 || spent_.load() > 4 * inputs.planner.ownSearchWork()) return std::nullopt;
  if (running_.fetch_add(1) >= settings.threads) {
    running_.fetch_sub(1);
    return std::nullopt;
  }
  const std::uint64_t run = runs_.fetch_add(1);
  PrioritizedSectionSettings s;
  s.iterations = settings.prioritized_section_iterations;
  s.hint = settings.prioritized_section_hint;
  PrioritizedSection search{inputs, rng, s};
  search.base_path = inputs.child.publishedPath(run % paths);
  search.new_robot_hint = new_robot_hint;
  const std::uint64_t links = inputs.ctx.link_checks;
  const bool reached = search.run();
  if (!reached) spent_.fetch_add(inputs.ctx.link_checks - links);
  running_.fetch_sub(1);
  return reached;
}

}  // namespace fibtree::engine::detail
