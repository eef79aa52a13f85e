#include "prioritized_fallback.hpp"

#include <algorithm>
#include <set>

#include "fibration_rrt.hpp"
#include "restriction.hpp"
#include "section_search.hpp"

namespace fibtree::engine::detail {

namespace {

// Restriction sampling of a sequential chain node over the chain node below it (Alg. 5: the base
// from its tree and paths, the fiber uniform), except that with probability `hint` the fiber is
// drawn from the tree and paths of the decomposition child it consists of.
class ChainSampler final : public NodeSampler {
 public:
  ChainSampler(const FibrationTree& chain, int node, const NodePlanner& base, const NodePlanner& fiber_source,
               std::vector<int> fiber_axes, const PlannerSettings& settings)
      : base_(chain, node, {&base}, settings), fiber_source_(fiber_source), fiber_axes_(std::move(fiber_axes)),
        hint_(settings.fallback_fiber_hint) {}

  void sample(spaces::Rng& rng, double* out, double* scratch) const override {
    base_.sample(rng, out, scratch);
    if (rng.uniform01() < hint_) sampleFiber(rng, out, scratch);
  }

  /// Overwrites the fiber's coordinates of `out` with a restricted sample of the fiber's own
  /// decomposition node (near its paths or its tree).
  void sampleFiber(spaces::Rng& rng, double* out, double* scratch) const {
    base_.sampleChild(fiber_source_, rng, scratch);
    for (std::size_t i = 0; i < fiber_axes_.size(); ++i) out[fiber_axes_[i]] = scratch[i];
  }

 private:
  RestrictionSampler base_;
  const NodePlanner& fiber_source_;
  std::vector<int> fiber_axes_;  ///< chain-node coordinate of each coordinate of the fiber source
  double hint_;
};

std::vector<NodeRobot> robotsOf(const FibrationTree& tree, const std::vector<int>& nodes) {
  std::vector<NodeRobot> robots;
  for (int c : nodes) robots.insert(robots.end(), tree.node(c).robots.begin(), tree.node(c).robots.end());
  return robots;
}

}  // namespace

bool PrioritizedFallback::applies(const FibrationTree& tree) {
  if (tree.size() < 3 || tree.kindBelow(0) != FibrationKind::Parallel || tree.hasPartialChild(0)) return false;
  if (!tree.fiberAxes(0).empty()) return false;  // the children together must be the root
  for (int c : tree.node(0).children)
    if (tree.node(c).partial) return false;
  return true;
}

PrioritizedFallback::PrioritizedFallback(const Problem& problem, const FibrationTree& tree,
                                         const std::vector<std::unique_ptr<NodePlanner>>& planners,
                                         const NodeSetup& root_setup, const PlannerSettings& settings,
                                         const ResolvedSettings& resolved, std::chrono::steady_clock::time_point t0)
    : settings_(settings), section_search_(resolved.section_search), t0_(t0) {
  const std::vector<int>& kids = tree.node(0).children;
  const int k = static_cast<int>(kids.size());
  // Chain node j holds children 0..k-1-j; its root the root's own robots (the same state layout).
  chain_.addNode("chain:" + tree.node(0).name, tree.node(0).robots);
  for (int j = 1; j < k; ++j) {
    const std::vector<int> prefix(kids.begin(), kids.begin() + (k - j));
    const int id = chain_.addNode(j == k - 1 ? tree.node(kids[0]).name
                                             : "chain:" + tree.node(kids[0]).name + ".." + tree.node(prefix.back()).name,
                                  robotsOf(tree, prefix));
    chain_.connect(j - 1, id);
  }
  chain_.finish(problem.space.metric());
  shared_leaf_ = planners[static_cast<std::size_t>(kids[0])].get();

  // Built leaf-side first: each node's sampler points at the planner below it.
  owned_.resize(static_cast<std::size_t>(k - 1));
  prioritized_.resize(static_cast<std::size_t>(k - 1));
  for (int j = k - 2; j >= 0; --j) {
    const FibrationNode& node = chain_.node(j);
    NodeSetup setup;
    setup.motion = j == 0 ? root_setup.motion
                          : std::make_shared<collision::MotionValidator>(
                                nodeChecker(problem, node, settings, resolved.margin_scale),
                                settings.motion_resolution_fraction);
    setup.start = chain_.projectFromRoot(j, problem.start.data());
    if (j == 0) {
      setup.goal = root_setup.goal;
    } else {
      setup.goal = std::make_shared<BallGoal>(setup.motion->checker().space(), chain_.projectFromRoot(j, problem.goal.data()),
                                              settings.child_goal_threshold);
    }
    setup.range = j == 0 ? root_setup.range : defaults::kRangeShareOfExtent * node.space.maxExtent();
    setup.goal_bias = root_setup.goal_bias;
    setup.max_vertices = root_setup.max_vertices;
    setup.budget = root_setup.budget;
    setup.stop_when_solved = j == 0;
    setup.publish_alternatives = j != 0 && settings.alternative_paths;
    setup.goal_check_partial = true;
    setup.shortcut_seed = spaces::streamSeed(settings.seed, 0xc4a1 + static_cast<std::uint64_t>(j), 0x5c);
    // The fiber of chain node j is child k-1-j of the root.
    const NodePlanner& base = planner(j + 1);
    const int source = kids[static_cast<std::size_t>(k - 1 - j)];
    std::vector<int> fiber_axes;
    for (int a : tree.node(source).root_axes)
      fiber_axes.push_back(static_cast<int>(std::find(node.root_axes.begin(), node.root_axes.end(), a) - node.root_axes.begin()));
    auto sampler = std::make_shared<ChainSampler>(chain_, j, base, *planners[static_cast<std::size_t>(source)],
                                                  std::move(fiber_axes), settings);
    setup.sampler = sampler;
    owned_[static_cast<std::size_t>(j)] = std::make_unique<NodePlanner>(std::move(setup));
    if (settings.prioritized_sections && PrioritizedSection::applies(chain_, j)) {
      auto p = std::make_unique<Prioritized>();
      p->new_robot_hint = [sampler](spaces::Rng& rng, double* state, double* scratch) {
        sampler->sampleFiber(rng, state, scratch);
      };
      prioritized_[static_cast<std::size_t>(j)] = std::move(p);
    }
  }

  std::vector<scheduler::WorkItem> items;
  std::vector<double> check_weights;
  for (int j = 0; j < k; ++j) {
    items.push_back({chain_.node(j).parent, std::max(1, chain_.node(j).space.dof())});
    check_weights.push_back(static_cast<double>(std::max<std::size_t>(1, chain_.node(j).robots.size())));
  }
  sched_ = std::make_unique<scheduler::Scheduler>(items, resolved.selector);
  const scheduler::QuantumMode mode = !settings.adaptive_quantum ? scheduler::QuantumMode::Fixed
                                      : settings.threads > 1 ? scheduler::QuantumMode::WallTime
                                                             : scheduler::QuantumMode::Proxy;
  scheduler::QuantumSettings q;
  q.initial = settings.iterations_per_quantum;
  q.min = std::min(q.min, q.initial);
  q.max = std::max(q.max, q.initial);
  sizer_ = std::make_unique<scheduler::QuantumSizer>(std::move(check_weights), mode, q);
  for (int j = 0; j < k; ++j) sched_->setQuantumIterations(j, sizer_->iterations(j));
  quanta_ = std::make_unique<std::atomic<std::uint64_t>[]>(static_cast<std::size_t>(k));
  started_ = std::make_unique<std::atomic<bool>[]>(static_cast<std::size_t>(k));
  solved_at_ = std::make_unique<std::atomic<double>[]>(static_cast<std::size_t>(k));
  for (int j = 0; j < k; ++j) {
    quanta_[j].store(0);
    started_[j].store(j == k - 1);  // the shared child ran its own section search
    solved_at_[j].store(-1.0);
  }
}

NodePlanner& PrioritizedFallback::planner(int j) const {
  // The shared child is only read through the chain (samplers, section search) and expanded
  // like any node; it is the decomposition's own planner.
  return j == static_cast<int>(owned_.size()) ? const_cast<NodePlanner&>(*shared_leaf_) : *owned_[static_cast<std::size_t>(j)];
}

bool PrioritizedFallback::takeQuantum() {
  return offers_.fetch_add(1, std::memory_order_relaxed) % 2 == 1;
}

void PrioritizedFallback::noteSolved(int j, scheduler::StopToken& stop) {
  if (!planner(j).solved() || !sched_->markSolved(j)) return;
  solved_at_[j].store(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count());
  if (j == 0) stop.requestStop(scheduler::StopReason::Solved);
}

void PrioritizedFallback::quantum(spaces::Rng& rng, collision::CollisionContext& ctx, ExtendScratch& scratch,
                                  scheduler::StopToken& stop) {
  const int leaf = chain_.size() - 1;
  noteSolved(leaf, stop);  // the shared child solved before the root could start
  const int j = sched_->select(rng);
  if (j < 0) return;
  NodePlanner& p = planner(j);
  spaces::Rng own(spaces::streamSeed(settings_.seed, 0xc4a1 + static_cast<std::uint64_t>(j),
                                     quanta_[j].fetch_add(1, std::memory_order_relaxed)));
  if (j != leaf && !started_[j].exchange(true) && section_search_) {
    SectionSearch{chain_, j, p, {&planner(j + 1)}, settings_, own, ctx, &stop}.run();
    noteSolved(j, stop);
  }
  if (j != leaf && section_search_) {
    prioritizedSection(j, own, ctx, stop);
    noteSolved(j, stop);
  }
  if (j != 0 || !p.solved()) {
    const std::uint64_t checks = ctx.state_checks, distances = scratch.distance_evaluations;
    const auto started_at = std::chrono::steady_clock::now();
    scheduler::QuantumSizer::Work done;
    done.iterations = p.expand(sizer_->iterations(j), own, ctx, scratch, stop);
    done.elapsed_ns = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - started_at).count());
    done.state_checks = ctx.state_checks - checks;
    done.distance_evaluations = scratch.distance_evaluations - distances;
    sizer_->record(j, done);
    sched_->setQuantumIterations(j, sizer_->iterations(j));
  }
  sched_->setVertexCount(j, p.vertices());
  noteSolved(j, stop);
}

void PrioritizedFallback::prioritizedSection(int j, spaces::Rng& rng, collision::CollisionContext& ctx,
                                            scheduler::StopToken& stop) {
  Prioritized* state = prioritized_[static_cast<std::size_t>(j)].get();
  if (state) state->runs.tryRun({chain_, j, planner(j), planner(j + 1), ctx, &stop}, rng, settings_, state->new_robot_hint);
}

std::vector<NodeStats> PrioritizedFallback::stats() const {
  std::vector<NodeStats> out;
  for (std::size_t j = 0; j < owned_.size(); ++j)
    out.push_back({chain_.node(static_cast<int>(j)).name, chain_.node(static_cast<int>(j)).space.dof(),
                   owned_[j]->vertices(), owned_[j]->iterations(), solved_at_[j].load()});
  return out;
}

std::size_t PrioritizedFallback::treeBytes() const {
  std::size_t bytes = 0;
  for (const auto& p : owned_) bytes += p->treeBytes();
  return bytes;
}

}  // namespace fibtree::engine::detail
