#include "fibration_rrt.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <set>

#include "fibtree/scheduler/quantum_sizer.hpp"
#include "fibtree/scheduler/scheduler.hpp"
#include "arm_section.hpp"
#include "goal_postures.hpp"
#include "node_planner.hpp"
#include "outcome.hpp"
#include "partial_section.hpp"
#include "prioritized_fallback.hpp"
#include "prioritized_section.hpp"
#include "restriction.hpp"
#include "root_restarts.hpp"
#include "root_stall.hpp"
#include "search_trace.hpp"
#include "parallel_section.hpp"
#include "section_search.hpp"
#include "task_steering.hpp"
#include "tcp_box_sampler.hpp"
#include "time_section.hpp"

namespace fibtree::engine::detail {

// Each node checks its robots grown by the margin solve() chose for the root.
std::shared_ptr<const collision::ValidityChecker> nodeChecker(const Problem& problem, const FibrationNode& node,
                                                              const PlannerSettings& settings, double margin_scale) {
  std::vector<collision::RobotPlacement> placements;
  for (std::size_t r = 0; r < node.robots.size(); ++r) placements.push_back({node.robots[r].model, node.state_offsets[r]});
  if (margin_scale > 0.0)
    placements = collision::inflateForResolution(node.space, placements, settings.motion_resolution_fraction,
                                                 margin_scale);
  // Moving obstacles are grown like the robots (only timed nodes see them).
  const double moving_step = margin_scale * collision::timeStepBound(node.space, settings.motion_resolution_fraction);
  return std::make_shared<collision::ValidityChecker>(node.space, problem.world, std::move(placements), true, moving_step);
}

namespace {

using Clock = std::chrono::steady_clock;

// How much larger the margins of the node above a time fiber's child are than the child's own:
// margins are half a check step, a step a fraction of the robot's group extent, and the group
// above spans time as well. The largest ratio over the child's robots (each matched to the robot
// above that holds its first root coordinate), at least 1.
double timeChildMarginRatio(const FibrationTree& tree, int child) {
  const FibrationNode& node = tree.node(child);
  const FibrationNode& above = tree.node(node.parent);
  double ratio = 1.0;
  for (std::size_t r = 0; r < node.robots.size(); ++r) {
    if (node.robots[r].root_axes.empty()) continue;
    for (std::size_t p = 0; p < above.robots.size(); ++p) {
      const auto& axes = above.robots[p].root_axes;
      if (std::find(axes.begin(), axes.end(), node.robots[r].root_axes[0]) == axes.end()) continue;
      const double own = node.space.groupExtents()[r];
      if (own > 0.0) ratio = std::max(ratio, above.space.groupExtents()[p] / own);
    }
  }
  return ratio;
}

// Children before parents, so that samplers and goals can point at their children's planners.
std::vector<int> postOrder(const FibrationTree& tree) {
  std::vector<int> order;
  auto visit = [&](auto&& self, int i) -> void {
    for (int c : tree.node(i).children) self(self, c);
    order.push_back(i);
  };
  visit(visit, 0);
  return order;
}

scheduler::ArenaChoice arenaChoice(const PlannerSettings& settings) {
  return settings.use_caller_arena ? scheduler::ArenaChoice::Caller : scheduler::ArenaChoice::Own;
}

// One per worker, on cache lines of its own: the check counters are written on every state check,
// and two workers' contexts side by side in one vector would share a line (false sharing).
struct alignas(64) WorkerState {
  collision::CollisionContext ctx;
  ExtendScratch scratch;

  /// The work counters now; workSince() turns them into what a quantum did (for the sizer).
  struct Counters {
    std::uint64_t state_checks, distance_evaluations;
  };
  Counters counters() const { return {ctx.state_checks, scratch.distance_evaluations}; }
  void workSince(const Counters& before, scheduler::QuantumSizer::Work& done) const {
    done.state_checks = ctx.state_checks - before.state_checks;
    done.distance_evaluations = scratch.distance_evaluations - before.distance_evaluations;
  }
};

// Deterministic mode: rounds of a fixed number of quanta, chosen by one seeded stream from the
// state at the round's start, run in parallel against frozen trees, merged in quantum order.
// Quantum sizes come from the proxy sizer, updated only in the serial merge. The result depends
// on the seed alone, not on the thread count or the timing.
template <class SectionFn, class SolvedFn>
void runRounds(scheduler::Scheduler& sched, std::vector<std::unique_ptr<NodePlanner>>& planners,
               const PlannerSettings& settings, scheduler::StopToken& stop, std::vector<WorkerState>& workers,
               scheduler::QuantumSizer& sizer, SectionFn&& sectionSearch, SolvedFn&& noteSolved, SearchTrace* trace) {
  struct Slot {
    int node = 0;
    std::uint64_t quantum = 0, iterations = 0;  // what to run
    scheduler::QuantumSizer::Work done;         // what it did
  };
  const int quanta_per_round = std::max(1, settings.quanta_per_round);
  spaces::Rng chooser(spaces::streamSeed(settings.seed, 0xde7e));
  std::vector<Slot> round(static_cast<std::size_t>(quanta_per_round));
  std::vector<ExpandBuffer> buffers(round.size());
  std::vector<std::uint64_t> next_quantum(planners.size(), 0);
  while (!stop.stopRequested()) {
    std::size_t used = 0;
    for (auto& slot : round) {
      const int node = sched.select(chooser);
      if (node < 0) break;
      slot = {node, next_quantum[node]++, sizer.iterations(node), {}};
      ++used;
    }
    if (used == 0) break;
    // Section searches of nodes starting this round run first, serially, in round order.
    for (std::size_t i = 0; i < used; ++i) {
      spaces::Rng rng(spaces::streamSeed(settings.seed, static_cast<std::uint64_t>(round[i].node) + 1, ~0ULL));
      sectionSearch(round[i].node, rng, workers[0].ctx);
      noteSolved(round[i].node);  // a section may have solved the node (the root too)
    }
    if (stop.stopRequested()) break;
    auto body = [&](std::size_t i, int worker) {
      Slot& slot = round[i];
      spaces::Rng rng(spaces::streamSeed(settings.seed, static_cast<std::uint64_t>(slot.node) + 1, slot.quantum));
      buffers[i].clear();
      NodePlanner& planner = *planners[slot.node];
      WorkerState& w = workers[static_cast<std::size_t>(worker)];
      const WorkerState::Counters before = w.counters();
      if (slot.node != 0 || !planner.solved())
        slot.done.iterations = planner.expandBuffered(slot.iterations, rng, w.ctx, w.scratch, stop, buffers[i]);
      w.workSince(before, slot.done);
    };
    // Buffers are per quantum and a quantum reads only the frozen trees, so which worker runs it
    // is moot: workers take the next quantum as they finish (quanta differ in size).
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      scheduler::runOnWorkers(settings.threads, [&](int w) {
        for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < used;
             i = next.fetch_add(1, std::memory_order_relaxed))
          body(i, w);
      });
    };
    scheduler::runInArena(arenaChoice(settings), settings.threads, work);
    for (std::size_t i = 0; i < used && !planners[0]->solved(); ++i) {
      const Slot& slot = round[i];
      planners[slot.node]->merge(buffers[i], stop);
      sched.setVertexCount(slot.node, planners[slot.node]->vertices());
      sizer.record(slot.node, slot.done);
      sched.setQuantumIterations(slot.node, sizer.iterations(slot.node));
      noteSolved(slot.node);
      if (trace) trace->quantumDone(slot.node);
    }
    noteSolved(0);
  }
}

// Nodes over task-space arms extend by Jacobian propagation (spec A.4): a node whose one child is
// a task-space image, or a node over several such arm nodes (each arm driven along its own TCP
// line, zipped by progress; the node's checker sees the arms' contacts).
void addTaskSteering(const FibrationTree& tree, int node, const std::shared_ptr<const collision::MotionValidator>& motion,
                     bool tcp_nearest, NodeSetup& setup) {
  std::vector<TaskArm> arms;
  spaces::Space boxes;
  const auto& axes = tree.node(node).root_axes;
  auto take = [&](int arm_node, int tcp_node) {
    const auto map = std::dynamic_pointer_cast<const TaskSpaceMap>(tree.node(tcp_node).partial);
    if (!map) return;
    for (const TaskArm& arm : map->arms()) {
      const int axis = tree.node(arm_node).root_axes[static_cast<std::size_t>(arm.parent_offset)];
      const auto at = std::find(axes.begin(), axes.end(), axis);
      arms.push_back({arm.kinematics, static_cast<int>(at - axes.begin())});
    }
    boxes.append(tree.node(tcp_node).space);
  };
  if (tree.kindBelow(node) == FibrationKind::Partial) {
    take(node, tree.node(node).children[0]);
  } else {
    for (int c : tree.node(node).children)
      if (tree.kindBelow(c) == FibrationKind::Partial && tree.node(c).anchor == tree.node(node).anchor)
        take(c, tree.node(c).children[0]);
  }
  if (arms.empty()) return;
  auto map = std::make_shared<TaskSpaceMap>(std::move(arms));
  setup.steering = std::make_shared<TaskSteering>(map, boxes, motion);
  if (tcp_nearest) setup.nearest_key = map;
}

// A tree with a task-space (partial) edge anywhere.
bool overTaskSpace(const FibrationTree& tree) {
  for (int i = 0; i < tree.size(); ++i)
    if (tree.partialMap(i)) return true;
  return false;
}

scheduler::QuantumSizer makeSizer(const FibrationTree& tree, const PlannerSettings& settings) {
  // Wall time only where the result is timing-dependent anyway (see quantum_sizer.hpp).
  const scheduler::QuantumMode mode = !settings.adaptive_quantum ? scheduler::QuantumMode::Fixed
                                      : settings.threads > 1 && !settings.deterministic
                                          ? scheduler::QuantumMode::WallTime
                                          : scheduler::QuantumMode::Proxy;
  scheduler::QuantumSettings q;
  q.initial = settings.iterations_per_quantum;
  q.min = std::min(q.min, q.initial);
  q.max = std::max(q.max, q.initial);
  std::vector<double> check_weights;  // a state check of a node tests each of its robots
  for (int i = 0; i < tree.size(); ++i) check_weights.push_back(static_cast<double>(std::max<std::size_t>(1, tree.node(i).robots.size())));
  return scheduler::QuantumSizer(std::move(check_weights), mode, q);
}

}  // namespace

void runFibrationRrt(const Problem& problem, const FibrationTree& tree, const PlannerSettings& settings,
                     const ResolvedSettings& resolved, scheduler::StopToken& stop, Result& result) {
  const int n = tree.size();
  std::vector<std::unique_ptr<NodePlanner>> planners(n);
  const std::shared_ptr<MemoryBudget> budget = makeBudget(settings);
  NodeSetup root_setup;
  std::vector<std::shared_ptr<const PartialRestrictionSampler>> lift_samplers(n);
  int max_state = 0;
  for (int i : postOrder(tree)) {
    const FibrationNode& node = tree.node(i);
    max_state = std::max(max_state, node.space.storageSize());
    double margin_scale = resolved.margin_scale;
    if (i != 0 && !settings.paper_defaults && settings.time_child_margins && hasTimeFiber(tree, node.parent))
      margin_scale *= timeChildMarginRatio(tree, i);
    auto checker = nodeChecker(problem, node, settings, margin_scale);
    auto motion = std::make_shared<collision::MotionValidator>(checker, settings.motion_resolution_fraction);
    std::vector<const NodePlanner*> children;
    for (int c : node.children) children.push_back(planners[c].get());
    NodeSetup setup;
    setup.motion = motion;
    setup.start = tree.projectFromRoot(i, problem.start.data());
    const std::vector<double> goal_state = tree.projectFromRoot(i, problem.goal.data());
    const double threshold = i == 0 ? problem.goal_threshold : settings.child_goal_threshold;
    auto ball = std::make_shared<BallGoal>(motion->checker().space(), goal_state, threshold);
    // Liftable goal regions insert by index maps: nodes with partial children keep top-down goals.
    if (resolved.goal_mode == GoalMode::BottomUp && !children.empty() && !tree.hasPartialChild(i)) {
      // The root must still end in the user's goal region: its liftable region is intersected with it.
      setup.goal = std::make_shared<LiftableGoal>(tree, i, children, goal_state, threshold,
                                                  i == 0 ? std::make_shared<ProblemGoal>(problem) : nullptr);
    } else if (i == 0 && (problem.goal_map || problem.goal_time_axis >= 0)) {
      setup.goal = std::make_shared<ProblemGoal>(problem);  // the user's task goal, tested by FK
    } else if (i != 0 && tree.kindBelow(i) == FibrationKind::Partial) {
      const int child = node.children[0];  // a TCP target, not one of its IK solutions
      setup.goal = std::make_shared<TaskGoal>(tree.node(child).partial, tree.projectFromRoot(child, problem.goal.data()),
                                              goal_state, threshold);
    } else {
      setup.goal = ball;
    }
    setup.range = i == 0 ? resolved.range : defaults::kRangeShareOfExtent * node.space.maxExtent();
    setup.goal_bias = resolved.goal_bias;
    setup.max_vertices = settings.max_vertices;
    setup.budget = budget;
    setup.stop_when_solved = i == 0;
    setup.publish_alternatives = i != 0 && !settings.paper_defaults && settings.alternative_paths;
    // Only below a parallel fibration, where the paths must be coordinated: below a sequential
    // one a shortcut path hugs the obstacles the robots above must pass (forest-prioritization
    // seed 1 then went unsolved in 240 s).
    setup.shortcut_published = i != 0 && !settings.paper_defaults && settings.shortcut_child_paths &&
                               tree.node(node.parent).children.size() > 1;
    // Within a share of the node's own search work (shortcut_step.hpp), except below a time fiber.
    setup.shortcut_within_budget = setup.shortcut_published;
    setup.work_children = children;
    // Below a time fiber the path's length is the time it takes (max_time x max_velocity bounds
    // it): a wandering RRT path cannot be timed at all (docs/DESIGN.md, Time).
    if (i != 0 && hasTimeFiber(tree, node.parent) && !settings.paper_defaults) {
      setup.shortcut_published = true;
      setup.shortcut_within_budget = false;
    }
    setup.goal_check_partial = !settings.paper_defaults;
    if (!settings.paper_defaults && settings.block_moves > 0.0 && node.children.size() > 1) {
      for (int c : node.children) setup.move_blocks.push_back(tree.childAxesInParent(c));
      setup.block_move_probability = settings.block_moves;
    }
    setup.shortcut_seed = spaces::streamSeed(settings.seed, static_cast<std::uint64_t>(i) + 1, 0x5c);
    if (tree.hasPartialChild(i)) {
      auto sampler = std::make_shared<PartialRestrictionSampler>(tree, i, children, settings);
      lift_samplers[i] = sampler;
      setup.sampler = sampler;
      addTaskSteering(tree, i, motion, settings.tcp_nearest, setup);
    } else if (!children.empty()) {
      std::shared_ptr<const FiberRestHint> rest;
      if (!settings.paper_defaults && settings.fiber_rest_bias > 0.0 && !FiberRestHint::restAxes(tree, i).empty())
        rest = std::make_shared<FiberRestHint>(tree, i, setup.start, goal_state, settings.fiber_rest_bias,
                                               settings.fiber_rest_radius);
      setup.sampler = std::make_shared<RestrictionSampler>(tree, i, children, settings, std::move(rest));
      if (!settings.paper_defaults && settings.tcp_box_samples > 0.0 && TcpBoxSampler::applies(tree, i))
        setup.sampler = std::make_shared<TcpBoxSampler>(setup.sampler, tree, i, settings.tcp_box_samples);
      addTaskSteering(tree, i, motion, settings.tcp_nearest, setup);
    }
    // Timed nodes extend forwards in time within the speed limit (spec A.7.6).
    if (node.space.isTimed()) {
      setup.steering = std::make_shared<TimedSteering>(setup.steering, motion, setup.range);
      setup.timed_nearest = settings.timed_nearest && !settings.paper_defaults;
    }
    // An arm's path shortcut by straight joint segments would leave its task space.
    if (std::dynamic_pointer_cast<const TaskSteering>(setup.steering)) setup.shortcut_published = false;
    if (i == 0) root_setup = setup;
    planners[i] = std::make_unique<NodePlanner>(std::move(setup));
  }
  // Restarts of a stalled root (not in the paper's mode; not in deterministic rounds, whose merge
  // holds the one root); a root-only tree has nothing below to keep, and restarting it would only
  // throw its work away.
  const bool restartable = !settings.paper_defaults && !settings.deterministic && n > 1;
  RootRestarts restarts(*planners[0], root_setup, restartable ? settings.restart_unit_iterations : 0);

  // The prioritized chain a stalled parallel root hands half its quanta to (not in the paper's
  // mode; not in deterministic rounds, whose merge knows only the tree's nodes; not over
  // task-space arms, whose chain would join them by straight joint segments that leave the task
  // space: mobile-manipulators seed 3 returned TCPs 0.4 m out of their boxes).
  // Built by the first worker that needs it (its trees book memory), read by all after that.
  const bool fallback_applies = !settings.paper_defaults && !settings.deterministic &&
                                settings.fallback_after_iterations > 0 && PrioritizedFallback::applies(tree) &&
                                !overTaskSpace(tree);
  std::unique_ptr<PrioritizedFallback> fallback_owner;
  std::atomic<PrioritizedFallback*> fallback_ptr{nullptr};
  std::once_flag fallback_built;
  RootStallWatch root_stall(fallback_applies ? settings.fallback_stall_iterations : 0);

  std::vector<scheduler::WorkItem> items;
  for (int i = 0; i < n; ++i) {
    items.push_back({tree.node(i).parent, std::max(1, tree.node(i).space.dof())});
    if (!settings.paper_defaults && TcpBoxSampler::applies(tree, i)) items.back().share = settings.arm_root_share;
  }
  scheduler::Scheduler sched(items, resolved.selector);
  if (!settings.paper_defaults) sched.setUnsolvedShare(settings.unsolved_share);
  std::vector<WorkerState> workers(static_cast<std::size_t>(settings.threads));
  for (auto& w : workers) {
    w.scratch.fit(max_state, max_state);
    w.ctx.interrupt = interruptOn(stop);
  }
  scheduler::QuantumSizer sizer = makeSizer(tree, settings);
  for (int i = 0; i < n; ++i) sched.setQuantumIterations(i, sizer.iterations(i));
  std::vector<std::atomic<bool>> started(n);
  std::vector<std::atomic<double>> first_solution_s(n);
  for (int i = 0; i < n; ++i) {
    started[i].store(false);
    first_solution_s[i].store(-1.0);
  }
  std::unique_ptr<SearchTrace> trace;
  if (!settings.trace_path.empty()) {
    try {
      trace = std::make_unique<SearchTrace>(settings.trace_path, settings.trace_interval_s, tree, planners);
    } catch (const std::runtime_error& e) {
      result.status = Status::InvalidInput;
      result.message = e.what();
      return;
    }
  }
  const auto t0 = Clock::now();
  auto fallbackFor = [&](const NodePlanner& root) -> PrioritizedFallback* {
    if (!fallback_applies || root.solved()) return nullptr;
    if (root.iterations() < settings.fallback_after_iterations && !root_stall.stalled()) return nullptr;
    if (PrioritizedFallback* f = fallback_ptr.load(std::memory_order_acquire)) return f;
    std::call_once(fallback_built, [&] {
      fallback_owner = std::make_unique<PrioritizedFallback>(problem, tree, planners, root_setup, settings, resolved, t0);
      fallback_ptr.store(fallback_owner.get(), std::memory_order_release);
    });
    return fallback_ptr.load(std::memory_order_acquire);
  };
  auto planner_of = [&](int id) -> NodePlanner& { return id == 0 ? restarts.current() : *planners[id]; };
  // `by`: the planner a quantum ran on (a retired root may still solve in its last quantum).
  auto noteSolvedBy = [&](int id, const NodePlanner& by) {
    if (!by.solved() || !sched.markSolved(id)) return;
    first_solution_s[id].store(std::chrono::duration<double>(Clock::now() - t0).count());
    if (id == 0) stop.requestStop(scheduler::StopReason::Solved);
  };
  auto noteSolved = [&](int id) { noteSolvedBy(id, planner_of(id)); };
  // Nodes solved by their start (start already in the goal region) count from the beginning.
  for (int i = 0; i < n; ++i)
    if (planners[i]->solved() && tree.isLeaf(i)) noteSolved(i);

  // Arm sections run when the node starts and again whenever its children have published more
  // paths (alternatives) than at the last run.
  std::vector<std::atomic<std::size_t>> arm_paths_seen(n);
  for (auto& a : arm_paths_seen) a.store(0);
  // A node over task-space arms (not itself partial; a time fiber's steering is set too, but its
  // section search times its child's paths instead, see timeAlternatives).
  auto overArms = [&](int id) {
    return tree.kindBelow(id) != FibrationKind::Partial && planners[id]->setup().steering && !hasTimeFiber(tree, id);
  };
  auto armSections = [&](int id) {
    return resolved.section_search && !settings.paper_defaults && !tree.isLeaf(id) && !planner_of(id).solved();
  };
  auto runArmSections = [&](int id, spaces::Rng& rng, collision::CollisionContext& ctx) {
    std::vector<const NodePlanner*> children;
    std::size_t published = 0;
    for (int c : tree.node(id).children) {
      children.push_back(planners[c].get());
      if (planners[c]->publishedPaths() == 0) return;
      published += planners[c]->publishedPaths();
    }
    std::size_t seen = arm_paths_seen[id].load();
    if (published <= seen || !arm_paths_seen[id].compare_exchange_strong(seen, published)) return;
    const std::size_t before = planner_of(id).vertices();
    const auto started_at = Clock::now();
    const bool reached = ArmSectionSearch{tree, id, planner_of(id), children, rng, ctx, &stop}.run();
    if (trace) trace->sectionSearch(id, reached, before, std::chrono::duration<double>(Clock::now() - started_at).count());
  };
  // Goal-posture schedules (goal_postures.hpp; not in the paper's mode, not in deterministic
  // rounds): one attempt whenever their link checks are within goal_posture_share of the node's
  // own search work, the first one before the node's first quantum. One attempt at a time per node.
  struct Postures {
    std::vector<const NodePlanner*> children;
    std::vector<std::vector<double>> targets;
    std::atomic<bool> busy{false};
    std::atomic<std::uint64_t> link_checks{0};
  };
  std::vector<std::unique_ptr<Postures>> postures(n);
  for (int i = 0; i < n; ++i) {
    if (settings.paper_defaults || settings.deterministic || !resolved.section_search ||
        !(settings.goal_posture_share > 0.0) || !overArms(i) || !GoalPostureSchedules::applies(tree, i, *planners[i]))
      continue;
    postures[i] = std::make_unique<Postures>();
    for (int c : tree.node(i).children) {
      postures[i]->children.push_back(planners[c].get());
      postures[i]->targets.push_back(tree.projectFromRoot(tree.node(c).children[0], problem.goal.data()));
    }
  }
  auto goalPostures = [&](int id, spaces::Rng& rng, collision::CollisionContext& ctx) {
    Postures* p = postures[id].get();
    if (!p) return;
    NodePlanner& planner = planner_of(id);
    if (planner.solved() || static_cast<double>(p->link_checks.load()) >
                                settings.goal_posture_share * static_cast<double>(planner.ownSearchWork()))
      return;
    if (p->busy.exchange(true)) return;
    const std::uint64_t checks_before = ctx.link_checks;
    const std::size_t before = planner.vertices();
    const auto started_at = Clock::now();
    const bool reached = GoalPostureSchedules{tree, id, planner, p->children, p->targets, rng, ctx, &stop}.attempt();
    p->link_checks.fetch_add(ctx.link_checks - checks_before);
    if (trace) trace->sectionSearch(id, reached, before, std::chrono::duration<double>(Clock::now() - started_at).count());
    p->busy.store(false, std::memory_order_release);
  };
  // Parallel nodes' section searches in slices within their work budget (parallel_section.hpp);
  // Alg. 6 run to its end in the paper's mode and in deterministic rounds.
  std::unique_ptr<ParallelSections> parallel_sections;
  if (resolved.section_search && settings.budgeted_parallel_sections && !settings.paper_defaults &&
      !settings.deterministic)
    parallel_sections = std::make_unique<ParallelSections>(tree, planners, settings.max_permutations,
                                                           settings.parallel_section_floor, settings.seed);
  auto budgetedSection = [&](int id, collision::CollisionContext& ctx) {
    if (!parallel_sections || !parallel_sections->covers(id)) return;
    NodePlanner& planner = planner_of(id);
    ParallelSections::Ended ended;
    parallel_sections->run(id, planner, ctx, &stop, &ended);
    if (ended.ended && trace) trace->sectionSearch(id, ended.reached, planner.vertices() - ended.added, ended.seconds);
    // A root whose section search found no order of its children's paths that reaches the goal
    // has stalled as far as the chain is concerned: the chain is what plans around such paths.
    if (ended.ended && !ended.reached && id == 0) root_stall.markStalled();
  };
  // First success below the root only (not in the paper's mode): the root's section path is the
  // result, and vertical-maze plans without a safety margin; its first-success path of seed 1
  // grazed the maze between checked states (the 10x finer check caught it).
  auto partialSection = [&](int id) {
    PartialSectionSettings s;
    s.first_success = !settings.paper_defaults && id != 0;
    return s;
  };
  // Where the search applies, decided once: the check walks the node's robots and fiber axes,
  // and the question is asked at every section-search call.
  std::vector<char> prioritized_applies(n, 0);
  if (settings.prioritized_sections && !settings.paper_defaults)
    for (int i = 0; i < n; ++i) prioritized_applies[i] = PrioritizedSection::applies(tree, i);
  // Where Alg. 6's sequential section failed (it moves the fiber straight), the node's new robots
  // are planned along the child's path (prioritized_section.hpp), by PrioritizedRuns' rule.
  std::vector<PrioritizedRuns> prioritized_runs(n);
  auto prioritizedSection = [&](int id, spaces::Rng& rng, collision::CollisionContext& ctx) {
    if (!prioritized_applies[id] || !started[id].load()) return;
    NodePlanner& planner = planner_of(id);
    const std::size_t before = planner.vertices();
    const auto started_at = trace ? Clock::now() : Clock::time_point{};
    const std::optional<bool> reached =
        prioritized_runs[id].tryRun({tree, id, planner, *planners[tree.node(id).children[0]], ctx, &stop}, rng, settings);
    if (reached && trace)
      trace->sectionSearch(id, *reached, before, std::chrono::duration<double>(Clock::now() - started_at).count());
  };
  auto sectionSearch = [&](int id, spaces::Rng& rng, collision::CollisionContext& ctx) {
    // A node over task-space arms (not itself partial) has no generic section search: its
    // straight segments would leave the TCPs' task space (spec A.5.2; the authors skip it too).
    // Outside the paper's mode it runs the arm section search instead (arm_section.hpp). A time
    // fiber times each path its child publishes, the first included (timeAlternatives).
    if (overArms(id)) {
      if (!started[id].exchange(true) && armSections(id)) runArmSections(id, rng, ctx);
      return;
    }
    if (parallel_sections && parallel_sections->covers(id)) return budgetedSection(id, ctx);
    // A child counts as solved (solved()) a moment before its path is published: a search
    // started in between found no path and was spent (2 threads, drones-in-pipe-prioritization).
    auto published = [&] {
      for (int c : tree.node(id).children)
        if (!planners[c]->solution()) return false;
      return true;
    };
    if (resolved.section_search && !tree.isLeaf(id) && !hasTimeFiber(tree, id) && !started[id].load() && published() &&
        !started[id].exchange(true)) {
      std::vector<const NodePlanner*> children;
      for (int c : tree.node(id).children) children.push_back(planners[c].get());
      const std::size_t before = planner_of(id).vertices();
      const auto started_at = Clock::now();
      const bool reached = tree.kindBelow(id) == FibrationKind::Partial
                               ? PartialSectionSearch{{tree, id, planner_of(id), *children[0], ctx, &stop}, rng, partialSection(id)}.run()
                               : SectionSearch{tree, id, planner_of(id), children, settings, rng, ctx, &stop}.run();
      if (trace)
        trace->sectionSearch(id, reached, before, std::chrono::duration<double>(Clock::now() - started_at).count());
    }
    prioritizedSection(id, rng, ctx);
  };
  // A time fiber's section search follows each new path its child publishes (alternatives
  // included): a base path that cannot be timed around the moving obstacles is common, and
  // timing another one is cheap next to sampling the time fiber.
  std::vector<std::atomic<std::size_t>> timed_paths(n);
  for (auto& t : timed_paths) t.store(0);
  std::vector<std::unique_ptr<ChildBranches>> branches(n);
  // Vertices the branch sections added, held to at most the node's own iterations: a blocked
  // route costs a section thousands of wait states, and the node's RRT must keep its share.
  std::vector<std::atomic<std::uint64_t>> branch_vertices(n);
  std::vector<std::atomic<bool>> branch_busy(n);
  for (int i = 0; i < n; ++i) {
    branch_vertices[i].store(0);
    branch_busy[i].store(false);
    if (hasTimeFiber(tree, i) && !settings.paper_defaults && settings.time_branches)
    {
      const int child = tree.node(i).children[0];
      branches[i] = std::make_unique<ChildBranches>(tree, i, planners[i]->setup(), *planners[child],
                                                    spaces::streamSeed(settings.seed, static_cast<std::uint64_t>(i) + 1, 0x7b));
      branches[i]->route_walls = settings.time_route_walls;
      if (settings.time_route_novelty)
        branches[i]->preferNovelRoutes(settings, tree.node(child).children.size() == 1
                                                     ? planners[tree.node(child).children[0]].get() : nullptr);
    }
  }
  auto timeAlternatives = [&](int id, collision::CollisionContext& ctx) {
    if (!resolved.section_search || !hasTimeFiber(tree, id) || planner_of(id).solved()) return;
    const NodePlanner& child = *planners[tree.node(id).children[0]];
    for (std::size_t k = timed_paths[id].load(); k < child.publishedPaths(); k = timed_paths[id].load()) {
      if (!timed_paths[id].compare_exchange_strong(k, k + 1)) continue;
      const std::size_t before = planner_of(id).vertices();
      const auto started_at = Clock::now();
      const PathSnapshot* base = child.publishedPath(k);
      std::unique_ptr<PathSnapshot> shortened;  // what an arm child publishes unshortened, shortcut
      if (settings.time_shortcut_published && !settings.paper_defaults && !child.setup().shortcut_published)
        shortened = shortcutForTiming(child, base->states, spaces::streamSeed(settings.seed, k, 0x5d), &stop);
      if (shortened) base = shortened.get();
      // A published path that passes a wall is not timed (route walls; the child's tree keeps
      // publishing paths along the route it found first).
      if (branches[id] && branches[id]->blocked(base->states)) {
        branches[id]->noteTried(*base);
        continue;
      }
      TimeSectionSearch::Stall stall;
      const bool reached = TimeSectionSearch{{tree, id, planner_of(id), child, ctx, &stop}, base, {}, &stall}.run();
      if (trace)
        trace->sectionSearch(id, reached, before, std::chrono::duration<double>(Clock::now() - started_at).count());
      if (reached) return;
      if (branches[id]) {
        branches[id]->noteTried(*base);
        branches[id]->noteStall(stall);
      }
    }
    // Then a path through another branch of the child's tree, while the vertices such sections
    // added stay within the node's own iterations.
    NodePlanner& planner = planner_of(id);
    if (!branches[id] || branch_vertices[id].load() > planner.iterations() || branch_busy[id].exchange(true)) return;
    std::uint64_t fresh_iterations = 0;
    const auto branch = branches[id]->next(ctx, &stop, &fresh_iterations);
    branch_vertices[id].fetch_add(fresh_iterations);
    if (branch) {
      const std::size_t before = planner.vertices();
      const auto started_at = Clock::now();
      TimeSectionSearch::Stall stall;
      const bool reached = TimeSectionSearch{{tree, id, planner, child, ctx, &stop}, branch.get(), {}, &stall}.run();
      if (!reached) {
        branches[id]->noteTried(*branch);
        branches[id]->noteStall(stall);
      }
      branch_vertices[id].fetch_add(planner.vertices() - before);
      if (trace)
        trace->sectionSearch(id, reached, before, std::chrono::duration<double>(Clock::now() - started_at).count());
    }
    branch_busy[id].store(false, std::memory_order_release);
  };
  if (settings.deterministic) {
    auto sections = [&](int id, spaces::Rng& rng, collision::CollisionContext& ctx) {
      sectionSearch(id, rng, ctx);
      timeAlternatives(id, ctx);  // serial in the round: the child's published paths are the merges'
    };
    runRounds(sched, planners, settings, stop, workers, sizer, sections, noteSolved, trace.get());
  } else sched.run(settings.threads, settings.seed, stop, [&](int id, std::uint64_t quantum, int worker) {
    WorkerState& w = workers[static_cast<std::size_t>(worker)];
    spaces::Rng rng(spaces::streamSeed(settings.seed, static_cast<std::uint64_t>(id) + 1, quantum));
    sectionSearch(id, rng, w.ctx);
    timeAlternatives(id, w.ctx);
    if (overArms(id) && armSections(id)) runArmSections(id, rng, w.ctx);
    goalPostures(id, rng, w.ctx);
    NodePlanner& planner = planner_of(id);
    PrioritizedFallback* fallback = id == 0 ? fallbackFor(planner) : nullptr;
    const bool solved_child = id != 0 && settings.fallback_shares_children && tree.node(id).parent == 0 && planner.solved();
    if (solved_child) fallback = fallback_ptr.load(std::memory_order_acquire);
    // A stalled root (or one past fallback_after_iterations) builds the chain, and it and its
    // solved children each hand every other quantum to it. (The root's own quanta used to wait
    // for fallback_after_iterations: multi-disks' root, which stalls for a while and then solves
    // by itself, took 2-4x longer when a chain of plain RRT nodes took half its quanta; the
    // chain's nodes now plan their new robot along the chain below, and the wait cost the
    // airships' stalled seeds more than it saved.)
    const bool share = fallback && (solved_child ? fallback->takeChildQuantum() : fallback->takeQuantum());
    if (share) {
      fallback->quantum(rng, w.ctx, w.scratch, stop);
      if (trace) trace->quantumDone(id);
      return;
    }
    if (id != 0 || !planner.solved()) {
      const WorkerState::Counters before = w.counters();
      const auto started_at = Clock::now();
      scheduler::QuantumSizer::Work done;
      done.iterations = planner.expand(sizer.iterations(id), rng, w.ctx, w.scratch, stop);
      done.elapsed_ns = static_cast<std::uint64_t>(
          std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - started_at).count());
      w.workSince(before, done);
      sizer.record(id, done);
      sched.setQuantumIterations(id, sizer.iterations(id));
    }
    noteSolvedBy(id, planner);
    if (id == 0 && !planner.solved()) root_stall.update(planner);
    if (id == 0) {
      if (const NodePlanner* fresh = restarts.afterQuantum(planner)) {
        started[0].store(false);  // the new root runs its own section search first
        if (trace) trace->rootRestarted(*fresh, restarts.restarts(), planner.iterations(), planner.vertices());
      }
    }
    sched.setVertexCount(id, planner_of(id).vertices());
    if (trace) trace->quantumDone(id);
  }, arenaChoice(settings));

  for (const auto& w : workers) result.collision_checks += w.ctx.state_checks;
  for (const auto& w : workers) result.collision_link_checks += w.ctx.link_checks;
  for (int i = 0; i < n; ++i) {
    std::uint64_t iterations = 0, vertices = 0;
    for (const NodePlanner* p : i == 0 ? restarts.all() : std::vector<NodePlanner*>{planners[i].get()}) {
      iterations += p->iterations();
      vertices += p->vertices();
      result.tree_bytes += p->treeBytes();
    }
    result.iterations += iterations;
    result.vertices += vertices;
    result.nodes.push_back({tree.node(i).name, tree.node(i).space.dof(), vertices, iterations, first_solution_s[i].load()});
    if (lift_samplers[i]) {
      result.nodes.back().lift_attempts = lift_samplers[i]->lifts();
      result.nodes.back().lift_failures = lift_samplers[i]->liftFailures();
    }
    if (settings.keep_search_tree_vertices > 0)
      result.search_trees.push_back(keepSearchTree(planner_of(i).store(), i, settings.keep_search_tree_vertices, planner_of(i).space().storageSize()));
  }
  result.root_restarts = restarts.restarts();
  const PrioritizedFallback* fallback = fallback_owner.get();
  if (fallback) {
    result.fallback_nodes = fallback->stats();
    for (const NodeStats& s : result.fallback_nodes) {
      result.iterations += s.iterations;
      result.vertices += s.vertices;
    }
    result.tree_bytes += fallback->treeBytes();
  }
  const NodePlanner& root = !restarts.best().solved() && fallback && fallback->solved() ? fallback->root() : restarts.best();
  result.solved_by_fallback = fallback && &root == &fallback->root();
  if (trace) trace->finish(root.solved() ? "solved" : "unsolved");
  if (root.solved()) {
    result.status = Status::Exact;
    result.path = root.path();
    result.goal_distance = 0.0;
    return;
  }
  finishUnsolved(root, problem, stop.reason(), result);
}

}  // namespace fibtree::engine::detail
