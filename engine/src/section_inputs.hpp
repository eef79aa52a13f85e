#pragma once
// Internal: what a section search of a node works on: the tree, the node and its planner (whose
// tree the section's states join), the child whose path it follows, a collision context and the
// solve's stop token. Shared by the section searches that follow one child (time_section.hpp,
// partial_section.hpp).
// Threading: a section search runs on one thread, with its own context.
#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/scheduler/stop_token.hpp"

namespace fibtree::engine {
class NodePlanner;
}

namespace fibtree::engine::detail {

struct SectionInputs {
  const FibrationTree& tree;
  int node;
  NodePlanner& planner;
  const NodePlanner& child;
  collision::CollisionContext& ctx;
  const scheduler::StopToken* stop = nullptr;
};

}  // namespace fibtree::engine::detail
