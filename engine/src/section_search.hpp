#pragma once
// Alg. 6, the path-section search a node runs when it starts: try to follow its children's
// solution paths straight through the node's space before random sampling takes over.
//   sequential: L1 interpolation along the base path, fiber first and fiber last, with
//               recursive side steps from the last valid state;
//   parallel:   one synchronised pass along all children's paths, then robot after robot over
//               bounded, unique permutations of their order.
// Valid prefixes of failed sections stay in the tree. Internal to the engine.
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/settings.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

struct SectionSearch {
  const FibrationTree& tree;
  int node;
  NodePlanner& planner;
  std::vector<const NodePlanner*> children;  ///< in the order of tree.node(node).children
  const PlannerSettings& settings;
  spaces::Rng& rng;
  collision::CollisionContext& ctx;
  /// Checked between segments: a section search over mesh robots can take seconds.
  const scheduler::StopToken* stop = nullptr;

  /// Runs the search; returns true when it reached the node's goal (the node is then solved).
  bool run();

  // Exposed for tests.
  bool sequential();
  bool parallel();
  /// Robot orders the parallel search tries: min(k!, max_permutations), identity first, unique.
  std::vector<std::vector<int>> permutations(int k);

 private:
  bool sideStep(VertexId from, const std::vector<std::vector<double>>& base, std::size_t next_base, int depth);
  std::vector<double> lift(const double* base_state, const std::vector<double>& fiber_template) const;
  std::vector<double> goalReference() const;
  bool stopped() const { return stop && stop->stopRequested(); }
};

}  // namespace fibtree::engine::detail
