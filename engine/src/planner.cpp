#include "fibtree/engine/planner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fibration_rrt.hpp"
#include "node_planner.hpp"
#include "ompl_bridge.hpp"
#include "shortcut_step.hpp"

namespace fibtree::engine {

const char* toString(Status status) {
  switch (status) {
    case Status::Exact: return "exact";
    case Status::Approximate: return "approximate";
    case Status::Timeout: return "timeout";
    case Status::Cancelled: return "cancelled";
    case Status::InvalidInput: return "invalid-input";
    case Status::VertexLimit: return "vertex-limit";
    case Status::MemoryLimit: return "memory-limit";
  }
  return "unknown";
}

const char* toString(PlannerKind planner) {
  switch (planner) {
    case PlannerKind::FibrationRrt: return "fibration-rrt";
    case PlannerKind::Rrt: return "rrt";
    case PlannerKind::OmplRrt: return "ompl-rrt";
    case PlannerKind::OmplPrrt: return "ompl-prrt";
  }
  return "unknown";
}

const char* toString(TreeChoice tree) {
  switch (tree) {
    case TreeChoice::Scenario: return "scenario";
    case TreeChoice::None: return "none";
    case TreeChoice::Decomposition: return "decomposition";
    case TreeChoice::Prioritization: return "prioritization";
  }
  return "unknown";
}

std::optional<TreeChoice> parseTreeChoice(const std::string& name) {
  for (TreeChoice t : {TreeChoice::Scenario, TreeChoice::None, TreeChoice::Decomposition, TreeChoice::Prioritization})
    if (name == toString(t)) return t;
  return std::nullopt;
}

std::optional<GoalMode> parseGoalMode(const std::string& name) {
  if (name == "top-down") return GoalMode::TopDown;
  if (name == "bottom-up") return GoalMode::BottomUp;
  return std::nullopt;
}

std::optional<scheduler::Selector> parseSelector(const std::string& name) {
  if (name == "exponential") return scheduler::Selector::Exponential;
  if (name == "uniform") return scheduler::Selector::Uniform;
  if (name == "last-node" || name == "last_level") return scheduler::Selector::LastNode;
  return std::nullopt;
}

FibrationTree buildTree(const Problem& problem, TreeChoice choice) {
  if (choice == TreeChoice::Scenario) return problem.tree.size() > 0 ? problem.tree : problem.rootOnlyTree();
  FibrationTree tree = problem.rootOnlyTree();
  if (choice == TreeChoice::None || problem.robots.size() < 2) return tree;
  const std::vector<NodeRobot> all = tree.node(0).robots;
  if (choice == TreeChoice::Decomposition) {
    for (const NodeRobot& r : all) tree.connect(0, tree.addNode(r.name, {r}));
  } else {
    // Robot 1 first: each node drops the last robot of its parent.
    int parent = 0;
    for (std::size_t k = all.size() - 1; k >= 1; --k) {
      std::vector<NodeRobot> prefix(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k));
      std::string name = prefix.size() == 1 ? prefix[0].name : "[" + prefix.front().name + ".." + prefix.back().name + "]";
      const int child = tree.addNode(std::move(name), std::move(prefix));
      tree.connect(parent, child);
      parent = child;
    }
  }
  tree.finish(problem.space.metric());
  return tree;
}

std::vector<std::string> plannerNames() { return {"fibration-rrt", "rrt", "ompl-rrt", "ompl-prrt"}; }

std::optional<PlannerKind> parsePlanner(const std::string& name) {
  for (PlannerKind k : {PlannerKind::FibrationRrt, PlannerKind::Rrt, PlannerKind::OmplRrt, PlannerKind::OmplPrrt})
    if (name == toString(k)) return k;
  return std::nullopt;
}

namespace {

using Clock = std::chrono::steady_clock;

// One thread per worker slot and a context each: more than this is a mistake, not a machine.
constexpr int kMaxThreads = 1024;

// Every contract of PlannerSettings; the message names the field (std::invalid_argument).
void checkSettings(const PlannerSettings& s) {
  auto require = [](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument(message);
  };
  auto inUnit = [](double v) { return v >= 0.0 && v <= 1.0; };
  auto nonNegative = [](double v) { return v >= 0.0 && std::isfinite(v); };
  require(s.time_limit_s >= 0.0, "time_limit_s must be >= 0");  // +inf: no limit
  require(s.threads >= 1 && s.threads <= kMaxThreads, "threads must be in [1, 1024]");
  require(!s.range || (*s.range > 0.0 && std::isfinite(*s.range)), "range must be a finite number > 0");
  require(!s.goal_bias || inUnit(*s.goal_bias), "goal_bias must be in [0, 1]");
  // Below 1e-6 a single motion check could run for minutes, past any time limit.
  require(s.motion_resolution_fraction >= 1e-6 && s.motion_resolution_fraction <= 1.0,
          "motion_resolution_fraction must be in [1e-6, 1]");
  require(s.max_vertices >= 1, "max_vertices must be >= 1");
  require(!s.max_memory_mb || (*s.max_memory_mb > 0.0 && std::isfinite(*s.max_memory_mb)),
          "max_memory_mb must be a finite number > 0");
  require(s.iterations_per_quantum >= 1, "iterations_per_quantum must be >= 1");
  require(s.quanta_per_round >= 1, "quanta_per_round must be >= 1");
  require(nonNegative(s.child_goal_threshold), "child_goal_threshold must be a finite number >= 0");
  require(inUnit(s.path_bias), "path_bias must be in [0, 1]");
  require(nonNegative(s.path_radius), "path_radius must be a finite number >= 0");
  require(nonNegative(s.perturbation_radius), "perturbation_radius must be a finite number >= 0");
  require(s.side_step_branching >= 0 && s.side_step_depth >= 0 && s.side_step_fiber_tries >= 0,
          "side_step_branching, side_step_depth and side_step_fiber_tries must be >= 0");
  require(s.max_permutations >= 1, "max_permutations must be >= 1");
  require(inUnit(s.block_moves), "block_moves must be in [0, 1]");
  require(!s.simplify_time_s || nonNegative(*s.simplify_time_s), "simplify_time_s must be a finite number >= 0");
  require(s.trace_interval_s > 0.0 && std::isfinite(s.trace_interval_s), "trace_interval_s must be a finite number > 0");
  require(s.planner != PlannerKind::OmplPrrt || !s.max_memory_mb,
          "max_memory_mb is not supported by ompl-prrt (its tree size is not observable while it runs)");
}

}  // namespace

Status statusOnStop(scheduler::StopReason reason) {
  switch (reason) {
    case scheduler::StopReason::Cancelled: return Status::Cancelled;
    case scheduler::StopReason::VertexLimit: return Status::VertexLimit;
    case scheduler::StopReason::MemoryLimit: return Status::MemoryLimit;
    default: return Status::Timeout;
  }
}

// A timeout that got closer to the goal is Approximate; a bound that stopped the solve keeps its
// status and hands back what the tree has. A cancel returns no path: the caller asked for none.
void finishUnsolved(const NodePlanner& node, const Problem& problem, scheduler::StopReason reason, Result& result) {
  result.status = statusOnStop(reason);
  result.goal_distance = node.pathGoalDistance();
  const double start_distance = node.setup().goal->distance(problem.start.data());
  if (node.vertices() < 2 || !(result.goal_distance < start_distance)) return;
  if (result.status == Status::Timeout) result.status = Status::Approximate;
  if (result.status != Status::Cancelled) result.path = node.path();
}

std::shared_ptr<MemoryBudget> makeBudget(const PlannerSettings& settings) {
  if (!settings.max_memory_mb) return nullptr;
  return std::make_shared<MemoryBudget>(static_cast<std::size_t>(std::min(*settings.max_memory_mb, 1e12) * (1 << 20)));
}

namespace {

void runRrt(NodePlanner& node, const PlannerSettings& settings, scheduler::StopToken& stop, Result& result) {
  // The bare extend loop: one thread, one stream, no scheduler.
  spaces::Rng rng(spaces::streamSeed(settings.seed, 0, 0));
  collision::CollisionContext ctx;
  ctx.interrupt = interruptOn(stop);
  ExtendScratch scratch;
  scratch.fit(node.space().storageSize());
  while (!node.solved() && !stop.stopRequested()) node.expand(settings.iterations_per_quantum, rng, ctx, scratch, stop);
  result.collision_checks = ctx.state_checks;
}

}  // namespace

Result solve(const Problem& problem, const PlannerSettings& settings, scheduler::StopToken* external_stop) {
  const auto t0 = Clock::now();
  Result result;
  result.planner = toString(settings.planner);
  scheduler::StopToken own_stop;
  scheduler::StopToken& stop = external_stop ? *external_stop : own_stop;
  try {
    checkSettings(settings);
    problem.validate();
  } catch (const std::exception& e) {
    result.status = Status::InvalidInput;
    result.message = e.what();
    return result;
  }
  // The time limit covers the whole call, set-up included.
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                  std::min(settings.time_limit_s, 1e9)));
  if (deadline < stop.deadline()) stop.setDeadline(deadline);

  const auto exact = problem.makeChecker();
  for (const auto* which : {&problem.start, &problem.goal}) {
    const std::string why = exact->explainInvalid(which->data());
    if (!why.empty()) {
      result.status = Status::InvalidInput;
      result.message = std::string(which == &problem.start ? "start" : "goal") + " is invalid: " + why;
      return result;
    }
  }
  // Planners check grown robots so that their discrete checks hold continuously; a start or goal
  // closer to an obstacle than the margin gets a smaller margin (down to none), never a refusal.
  PlannerSettings planning = settings;
  std::shared_ptr<const collision::ValidityChecker> checker = exact;
  if (settings.safety_margin) {
    std::vector<collision::RobotPlacement> placements;
    for (const RobotInstance& r : problem.robots) placements.push_back({r.model, r.state_offset});
    planning.margin_scale = 0.0;
    for (double scale : {1.0, 0.5, 0.25}) {
      auto grown = std::make_shared<collision::ValidityChecker>(
          problem.space, problem.world,
          collision::inflateForResolution(problem.space, placements, settings.motion_resolution_fraction, scale));
      if (grown->explainInvalid(problem.start.data()).empty() && grown->explainInvalid(problem.goal.data()).empty()) {
        checker = grown;
        planning.margin_scale = scale;
        break;
      }
    }
    if (planning.margin_scale < 1.0)
      result.message = "start or goal lies within the planners' safety margin: margin scaled to " +
                       std::to_string(planning.margin_scale);
  }
  auto motion = std::make_shared<collision::MotionValidator>(checker, settings.motion_resolution_fraction);
  // Precedence: explicit settings, then the scenario's planner_settings, then the paper's defaults.
  ScenarioPlannerOverrides scenario;
  if (settings.use_scenario_overrides) {
    const auto it = problem.planner_overrides.find(result.planner);
    if (it != problem.planner_overrides.end()) scenario = it->second;
  }
  result.range = settings.range.value_or(scenario.range.value_or(0.2 * problem.space.maxExtent()));
  // A scenario's goal mode, selector and section-search switch apply unless the caller chose.
  PlannerSettings effective = planning;
  if (settings.use_scenario_overrides) {
    if (scenario.goal_mode && !settings.goal_mode_set) effective.goal_mode = *parseGoalMode(*scenario.goal_mode);
    if (scenario.selector && !settings.selector_set) effective.selector = *parseSelector(*scenario.selector);
    if (scenario.section_search && !settings.section_search_set) effective.section_search = *scenario.section_search;
  }
  result.goal_bias = settings.goal_bias.value_or(scenario.goal_bias.value_or(0.05));
  if (settings.planner == PlannerKind::OmplRrt || settings.planner == PlannerKind::OmplPrrt) {
    detail::solveWithOmplRrt(problem, planning, result.range, result.goal_bias, motion, stop, result);
  } else if (settings.planner == PlannerKind::FibrationRrt) {
    FibrationTree tree;
    try {
      tree = buildTree(problem, settings.tree);
    } catch (const TreeError& e) {
      result.status = Status::InvalidInput;
      result.message = std::string("fibration tree: ") + e.what();
      return result;
    }
    detail::runFibrationRrt(problem, tree, effective, result.range, result.goal_bias, stop, result);
  } else {
    NodeSetup setup;
    setup.motion = motion;
    setup.start = problem.start;
    setup.goal = std::make_shared<BallGoal>(checker->space(), problem.goal, problem.goal_threshold);
    setup.range = result.range;
    setup.goal_bias = result.goal_bias;
    setup.max_vertices = settings.max_vertices;
    setup.budget = makeBudget(settings);
    NodePlanner node(std::move(setup));
    runRrt(node, settings, stop, result);
    result.iterations = node.iterations();
    result.vertices = node.vertices();
    result.tree_bytes = node.treeBytes();
    if (node.solved()) {
      result.status = Status::Exact;
      result.path = node.path();
      result.goal_distance = node.pathGoalDistance();
    } else {
      finishUnsolved(node, problem, stop.reason(), result);
    }
  }
  detail::shortenSolvedPath(settings, *motion, t0, deadline, external_stop, result);
  result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace fibtree::engine
