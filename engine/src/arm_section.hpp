#pragma once
// Internal: the section search of a root over task-space arm nodes (a parallel fibration whose
// children are arms, each over its TCP). The generic L1/L2 sections join the children's paths by
// straight joint segments, which leave the task space; this one builds root states only from the
// arms' own published path states, so every TCP stays where its arm node put it, and every root
// segment moves each arm along one segment of its own path (checked again with the root's motion
// validator, which sees the arms' contacts). Threading: runs on one thread.
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

struct ArmSectionSettings {
  int goal_attempts = 8;  ///< propagations from a section's end towards goal samples
  int max_orders = 24;    ///< one-arm-at-a-time orders tried (all of them up to 4 arms)
};

/// Sections tried, in order: all arms together (each at the same fraction of its path), then one
/// arm at a time in each order (the others wait at their start or goal). Each is added to the
/// root's tree up to its first invalid segment; from its end the root's steering then propagates
/// towards goal samples (an arm path ends within the child goal threshold of its TCP target, wider
/// than the root's). `paths` picks each child's published path (the newest, by default).
struct ArmSectionSearch {
  const FibrationTree& tree;
  int node;
  NodePlanner& planner;
  std::vector<const NodePlanner*> children;
  spaces::Rng& rng;
  collision::CollisionContext& ctx;
  const scheduler::StopToken* stop = nullptr;
  ArmSectionSettings settings = {};

  /// True when the root reached its goal.
  bool run();
};

}  // namespace fibtree::engine::detail
