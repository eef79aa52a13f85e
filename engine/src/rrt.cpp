#include "rrt.hpp"

#include "outcome.hpp"

namespace fibtree::engine::detail {

NodeSetup rootTreeSetup(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                        std::shared_ptr<const collision::MotionValidator> motion) {
  NodeSetup setup;
  setup.motion = std::move(motion);
  setup.start = problem.start;
  setup.goal = std::make_shared<ProblemGoal>(problem);
  setup.range = resolved.range;
  setup.goal_bias = resolved.goal_bias;
  setup.max_vertices = settings.max_vertices;
  setup.budget = makeBudget(settings);
  // A timed root: neighbours only among the vertices that reach the sample in time (spec A.7.6).
  setup.timed_nearest = problem.space.isTimed() && settings.timed_nearest && !settings.paper_defaults;
  return setup;
}

void growRootTree(NodePlanner& node, const Problem& problem, const PlannerSettings& settings,
                  scheduler::StopToken& stop, Result& result) {
  spaces::Rng rng(spaces::streamSeed(settings.seed, 0, 0));
  collision::CollisionContext ctx;
  ctx.interrupt = interruptOn(stop);
  ExtendScratch scratch;
  scratch.fit(node.space().storageSize());
  while (!node.solved() && !stop.stopRequested()) node.expand(settings.iterations_per_quantum, rng, ctx, scratch, stop);

  result.collision_checks = ctx.state_checks;
  result.collision_link_checks = ctx.link_checks;
  result.iterations = node.iterations();
  result.vertices = node.vertices();
  result.tree_bytes = node.treeBytes();
  if (settings.keep_search_tree_vertices > 0)
    result.search_trees.push_back(keepSearchTree(node.store(), 0, settings.keep_search_tree_vertices, node.space().storageSize()));
  if (node.solved()) {
    result.status = Status::Exact;
    result.path = node.path();
    result.goal_distance = node.pathGoalDistance();
  } else {
    finishUnsolved(node, problem, stop.reason(), result);
  }
}

void runRrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
            std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop, Result& result) {
  NodePlanner node(rootTreeSetup(problem, settings, resolved, std::move(motion)));
  growRootTree(node, problem, settings, stop, result);
}

}  // namespace fibtree::engine::detail
