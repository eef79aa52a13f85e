#include "fibtree/engine/planner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fibration_rrt.hpp"
#include "node_planner.hpp"
#include "ompl_bridge.hpp"

namespace fibtree::engine {

const char* toString(Status status) {
  switch (status) {
    case Status::Exact: return "exact";
    case Status::Approximate: return "approximate";
    case Status::Timeout: return "timeout";
    case Status::Cancelled: return "cancelled";
    case Status::InvalidInput: return "invalid-input";
    case Status::VertexLimit: return "vertex-limit";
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

void checkSettings(const PlannerSettings& s) {
  if (!(s.time_limit_s >= 0.0)) throw std::invalid_argument("time limit must be >= 0");
  if (s.threads < 1) throw std::invalid_argument("threads must be >= 1");
  if (s.range && (!(*s.range > 0.0) || !std::isfinite(*s.range))) throw std::invalid_argument("range must be > 0");
  if (s.goal_bias && !(*s.goal_bias >= 0.0 && *s.goal_bias <= 1.0))
    throw std::invalid_argument("goal bias must be in [0, 1]");
  if (!(s.motion_resolution_fraction > 0.0) || !std::isfinite(s.motion_resolution_fraction))
    throw std::invalid_argument("motion resolution must be > 0");
  if (s.max_vertices < 1) throw std::invalid_argument("max vertices must be >= 1");
  if (s.iterations_per_quantum < 1) throw std::invalid_argument("iterations per quantum must be >= 1");
}

}  // namespace

Status statusOnStop(scheduler::StopReason reason) {
  switch (reason) {
    case scheduler::StopReason::Cancelled: return Status::Cancelled;
    case scheduler::StopReason::VertexLimit: return Status::VertexLimit;
    default: return Status::Timeout;
  }
}

namespace {

// Fills status and path of an unsolved run: approximate when the tree got closer to the goal.
void finishUnsolved(const NodePlanner& node, const Problem& problem, scheduler::StopReason reason, Result& result) {
  result.status = statusOnStop(reason);
  result.goal_distance = node.pathGoalDistance();
  const double start_distance = node.setup().goal->distance(problem.start.data());
  if (result.status == Status::Timeout && result.goal_distance < start_distance) {
    result.status = Status::Approximate;
    result.path = node.path();
  }
}

void runRrt(NodePlanner& node, const PlannerSettings& settings, scheduler::StopToken& stop, Result& result) {
  // The bare extend loop: one thread, one stream, no scheduler.
  spaces::Rng rng(spaces::streamSeed(settings.seed, 0, 0));
  collision::CollisionContext ctx;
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
    NodePlanner node(std::move(setup));
    runRrt(node, settings, stop, result);
    result.iterations = node.iterations();
    result.vertices = node.vertices();
    if (node.solved()) {
      result.status = Status::Exact;
      result.path = node.path();
      result.goal_distance = node.pathGoalDistance();
    } else {
      finishUnsolved(node, problem, stop.reason(), result);
    }
  }
  result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace fibtree::engine
