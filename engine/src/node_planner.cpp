#include "node_planner.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace fibtree::engine {

NodePlanner::NodePlanner(NodeSetup setup)
    : setup_(std::move(setup)), space_(setup_.motion->checker().space()),
      store_(space_.storageSize(), setup_.max_vertices), index_(space_, store_) {
  if (static_cast<int>(setup_.start.size()) != space_.storageSize() ||
      static_cast<int>(setup_.goal.size()) != space_.storageSize())
    throw std::invalid_argument("node planner: start or goal has the wrong size");
  store_.add(setup_.start.data(), kNoVertex);
  index_.update();
  if (space_.distance(setup_.start.data(), setup_.goal.data()) <= setup_.goal_threshold) goal_vertex_.store(0);
}

void NodePlanner::expand(std::uint64_t iterations, spaces::Rng& rng, collision::CollisionContext& ctx,
                         ExtendScratch& scratch, scheduler::StopToken& stop) {
  const double* goal = setup_.goal.data();
  double* sample = scratch.sample.data();
  double* extended = scratch.extended.data();
  const int n = space_.storageSize();
  std::uint64_t done = 0;
  for (; done < iterations; ++done) {
    if (solved() || stop.stopRequested()) break;
    if (rng.uniform01() < setup_.goal_bias)
      std::copy(goal, goal + n, sample);
    else
      space_.sampleUniform(rng, sample);
    double d = 0.0;
    const VertexId near = index_.nearest(sample, &d);
    if (!(d > 0.0)) continue;  // the sample is already in the tree
    const double* near_state = store_.state(near);
    const double* target = sample;
    if (d > setup_.range) {
      space_.interpolate(near_state, sample, setup_.range / d, extended);
      target = extended;
    }
    if (!setup_.motion->checkMotion(near_state, target, ctx)) continue;
    const VertexId id = store_.add(target, near);
    if (id == kNoVertex) {
      stop.requestStop(scheduler::StopReason::VertexLimit);
      break;
    }
    index_.update();
    if (space_.distance(target, goal) <= setup_.goal_threshold) {
      VertexId none = kNoVertex;
      goal_vertex_.compare_exchange_strong(none, id, std::memory_order_acq_rel);
      ++done;
      break;
    }
  }
  iterations_.fetch_add(done, std::memory_order_relaxed);
}

VertexId NodePlanner::closestToGoal(double* distance) const {
  const std::size_t n = store_.size();
  VertexId best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = space_.distance(store_.state(static_cast<VertexId>(i)), setup_.goal.data());
    if (d < best_d) {
      best_d = d;
      best = static_cast<VertexId>(i);
    }
  }
  if (distance) *distance = best_d;
  return best;
}

std::vector<std::vector<double>> NodePlanner::path() const {
  VertexId v = goal_vertex_.load(std::memory_order_acquire);
  if (v == kNoVertex) v = closestToGoal(nullptr);
  std::vector<std::vector<double>> states;
  for (; v != kNoVertex; v = store_.parent(v)) {
    const double* s = store_.state(v);
    states.emplace_back(s, s + space_.storageSize());
  }
  std::reverse(states.begin(), states.end());
  return states;
}

double NodePlanner::pathGoalDistance() const {
  const VertexId v = goal_vertex_.load(std::memory_order_acquire);
  if (v != kNoVertex) return space_.distance(store_.state(v), setup_.goal.data());
  double d = 0.0;
  closestToGoal(&d);
  return d;
}

}  // namespace fibtree::engine
