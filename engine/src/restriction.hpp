#pragma once
// Internal: Fibration-RRT's restriction sampler (Alg. 5) and bottom-up goal regions.
// Threading: both are immutable after construction and are called concurrently by workers.
#include <algorithm>
#include <memory>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/settings.hpp"
#include "fiber_rest.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

// Alg. 5, restriction sampling: every sample of a node with children is built from its
// children's trees and solution paths; the fiber (coordinates no child covers) is uniform.
class RestrictionSampler final : public NodeSampler {
 public:
  /// `rest`: the fiber's rest-pose hint (fiber_rest.hpp), or null.
  RestrictionSampler(const FibrationTree& tree, int node, std::vector<const NodePlanner*> children,
                     const PlannerSettings& settings, std::shared_ptr<const FiberRestHint> rest = nullptr)
      : tree_(tree), node_(node), children_(std::move(children)), path_bias_(settings.path_bias),
        path_radius_(settings.path_radius), perturbation_(settings.perturbation_radius), rest_(std::move(rest)) {}

  void sample(spaces::Rng& rng, double* out, double* scratch) const override {
    tree_.node(node_).space.sampleUniform(rng, out);
    const auto& ids = tree_.node(node_).children;
    for (std::size_t k = 0; k < children_.size(); ++k) {
      sampleChild(*children_[k], rng, scratch);
      tree_.insert(ids[k], scratch, out);
    }
    if (rest_) rest_->apply(rng, out);
  }

  /// One restricted sample of a child: near its solution path with probability path_bias, else
  /// near a random vertex of its tree.
  void sampleChild(const NodePlanner& child, spaces::Rng& rng, double* out) const {
    const spaces::Space& space = child.space();
    const PathSnapshot* path = child.solution();
    if (path && rng.uniform01() < path_bias_) {
      // Alternatives exist only outside the paper's mode: its random stream stays as it was.
      if (const std::size_t paths = child.publishedPaths(); paths > 1)
        path = child.publishedPath(static_cast<std::size_t>(rng.below(paths)));
      path->sampleUniform(space, rng, out);
      space.sampleUniformNear(rng, out, path_radius_, out);
      return;
    }
    const auto vertex = static_cast<VertexId>(rng.below(child.vertices()));
    space.sampleUniformNear(rng, child.store().state(vertex), perturbation_, out);
  }

 private:
  const FibrationTree& tree_;
  int node_;
  std::vector<const NodePlanner*> children_;
  double path_bias_, path_radius_, perturbation_;
  std::shared_ptr<const FiberRestHint> rest_;
};

// Bottom-up goals ("liftable goal region"): a node reaches its goal when every child's
// projection is in that child's goal region and the fiber is near the lifted reference goal.
class LiftableGoal final : public GoalRegion {
 public:
  LiftableGoal(const FibrationTree& tree, int node, std::vector<const NodePlanner*> children,
               std::vector<double> reference, double threshold, std::shared_ptr<const GoalRegion> also)
      : tree_(tree), node_(node), children_(std::move(children)), reference_(std::move(reference)),
        threshold_(threshold), also_(std::move(also)) {}

  bool satisfied(const double* q) const override { return distance(q) <= 0.0 && (!also_ || also_->satisfied(q)); }

  void sampleGoal(spaces::Rng& rng, double* out) const override {
    std::copy(reference_.begin(), reference_.end(), out);
    const auto& ids = tree_.node(node_).children;
    for (std::size_t k = 0; k < children_.size(); ++k) {
      // Lift what the child actually reached when it has; else its own goal sample.
      if (const double* reached = children_[k]->goalState()) {
        tree_.insert(ids[k], reached, out);
      } else {
        std::vector<double> buffer(children_[k]->space().storageSize());  // until the child solves
        children_[k]->setup().goal->sampleGoal(rng, buffer.data());
        tree_.insert(ids[k], buffer.data(), out);
      }
    }
  }

  double distance(const double* q) const override {
    const FibrationNode& n = tree_.node(node_);
    double worst = 0.0;
    std::vector<double> child_state;
    for (std::size_t k = 0; k < children_.size(); ++k) {
      child_state.resize(children_[k]->space().storageSize());
      tree_.project(n.children[k], q, child_state.data());
      worst = std::max(worst, children_[k]->setup().goal->distance(child_state.data()));
    }
    const auto& fiber = tree_.fiberAxes(node_);
    if (!fiber.empty()) {
      std::vector<double> masked(q, q + n.space.storageSize());
      for (int a : fiber) masked[a] = reference_[a];
      worst = std::max(worst, n.space.distance(q, masked.data()) - threshold_);
    }
    return std::max(0.0, worst);
  }

 private:
  const FibrationTree& tree_;
  int node_;
  std::vector<const NodePlanner*> children_;
  std::vector<double> reference_;
  double threshold_;
  std::shared_ptr<const GoalRegion> also_;
};

}  // namespace fibtree::engine::detail
