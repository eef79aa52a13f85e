#include "outcome.hpp"

#include <algorithm>

#include "fibtree/engine/planner.hpp"

namespace fibtree::engine {

Status statusOnStop(scheduler::StopReason reason) {
  switch (reason) {
    case scheduler::StopReason::Cancelled: return Status::Cancelled;
    case scheduler::StopReason::VertexLimit: return Status::VertexLimit;
    case scheduler::StopReason::MemoryLimit: return Status::MemoryLimit;
    default: return Status::Timeout;
  }
}

namespace detail {

void finishUnsolved(scheduler::StopReason reason, std::vector<std::vector<double>> path, double path_goal_distance,
                    double start_goal_distance, Result& result) {
  result.status = statusOnStop(reason);
  result.goal_distance = path.empty() ? start_goal_distance : path_goal_distance;
  if (path.size() < 2 || !(path_goal_distance < start_goal_distance)) return;
  if (result.status == Status::Timeout) result.status = Status::Approximate;
  if (result.status != Status::Cancelled) result.path = std::move(path);
}

void finishUnsolved(const NodePlanner& root, const Problem& problem, scheduler::StopReason reason, Result& result) {
  finishUnsolved(reason, root.vertices() < 2 ? std::vector<std::vector<double>>{} : root.path(),
                 root.pathGoalDistance(), root.setup().goal->distance(problem.start.data()), result);
}

std::shared_ptr<MemoryBudget> makeBudget(const PlannerSettings& settings) {
  if (!settings.max_memory_mb) return nullptr;
  return std::make_shared<MemoryBudget>(static_cast<std::size_t>(std::min(*settings.max_memory_mb, 1e12) * (1 << 20)));
}

SearchTree keepSearchTree(const TreeStore& store, int node, std::size_t max_vertices, int state_size) {
  SearchTree out;
  out.node = node;
  out.state_size = state_size;
  const std::size_t total = store.size();
  out.total_vertices = total;
  if (total == 0 || max_vertices == 0) return out;
  const std::size_t stride = (total + max_vertices - 1) / max_vertices;
  out.stride = stride;
  const std::size_t kept = (total + stride - 1) / stride;
  out.states.reserve(kept * static_cast<std::size_t>(out.state_size));
  out.parents.reserve(kept);
  for (std::size_t v = 0; v < total; v += stride) {
    const double* state = store.state(static_cast<VertexId>(v));
    out.states.insert(out.states.end(), state, state + out.state_size);
    // Parents come before their children, so the walk up reaches a kept vertex or a root.
    VertexId up = store.parent(static_cast<VertexId>(v));
    while (up != kNoVertex && up % stride != 0) up = store.parent(up);
    out.parents.push_back(up == kNoVertex ? -1 : static_cast<std::int64_t>(up / stride));
  }
  return out;
}

}  // namespace detail
}  // namespace fibtree::engine
