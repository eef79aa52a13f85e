#include "fibtree/engine/planner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "drrt.hpp"
#include "fibration_rrt.hpp"
#include "ompl_bridge.hpp"
#include "rrt.hpp"
#include "shortcut_step.hpp"
#include "solve_context.hpp"
#include "task_rrt.hpp"

namespace fibtree::engine {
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
  require(inUnit(s.fiber_rest_bias), "fiber_rest_bias must be in [0, 1]");
  require(nonNegative(s.goal_posture_share), "goal_posture_share must be a finite number >= 0");
  require(nonNegative(s.fiber_rest_radius), "fiber_rest_radius must be a finite number >= 0");
  require(inUnit(s.prioritized_section_hint), "prioritized_section_hint must be in [0, 1]");
  require(s.prioritized_section_iterations >= 1, "prioritized_section_iterations must be >= 1");
  require(!s.simplify_time_s || nonNegative(*s.simplify_time_s), "simplify_time_s must be a finite number >= 0");
  require(s.arm_root_share > 0.0 && std::isfinite(s.arm_root_share), "arm_root_share must be a finite number > 0");
  require(s.unsolved_share > 0.0 && std::isfinite(s.unsolved_share), "unsolved_share must be a finite number > 0");
  require(s.trace_interval_s > 0.0 && std::isfinite(s.trace_interval_s), "trace_interval_s must be a finite number > 0");
  require(s.drrt_roadmap_time_s > 0.0 && std::isfinite(s.drrt_roadmap_time_s),
          "drrt_roadmap_time_s must be a finite number > 0");
  require(s.planner != PlannerKind::OmplPrrt || !s.max_memory_mb,
          "max_memory_mb is not supported by ompl-prrt (its tree size is not observable while it runs)");
}


// Planners check grown robots so that their discrete checks hold continuously; a start or goal
// closer to an obstacle than the margin gets a smaller margin (down to none), never a refusal.
// Returns the root checker the planners use; sets the margin used.
std::shared_ptr<const collision::ValidityChecker> plannersChecker(const Problem& problem, const PlannerSettings& settings,
                                                                  std::shared_ptr<const collision::ValidityChecker> exact,
                                                                  Result& result) {
  result.margin_scale = 0.0;
  if (!settings.safety_margin) return exact;
  std::vector<collision::RobotPlacement> placements;
  for (const RobotInstance& r : problem.robots) placements.push_back({r.model, r.state_offset});
  for (double scale : {1.0, 0.5, 0.25}) {
    auto grown = std::make_shared<collision::ValidityChecker>(
        problem.space, problem.world,
        collision::inflateForResolution(problem.space, placements, settings.motion_resolution_fraction, scale), true,
        scale * collision::timeStepBound(problem.space, settings.motion_resolution_fraction));
    if (grown->explainInvalid(problem.start.data()).empty() && grown->explainInvalid(problem.goal.data()).empty()) {
      result.margin_scale = scale;
      if (scale < 1.0)
        result.message = "start or goal lies within the planners' safety margin: margin scaled to " + std::to_string(scale);
      return grown;
    }
  }
  result.message = "start or goal lies within the planners' safety margin: planning without one";
  return exact;
}

// Precedence for each optional setting: the caller's, then the scenario's planner_settings, then
// the default. Recorded in the result, so that a run can be repeated.
detail::ResolvedSettings resolve(const Problem& problem, const PlannerSettings& settings, Result& result) {
  ScenarioPlannerOverrides scenario;
  if (settings.use_scenario_overrides) {
    const auto it = problem.planner_overrides.find(settings.planner);
    if (it != problem.planner_overrides.end()) scenario = it->second;
  }
  detail::ResolvedSettings r;
  r.range = settings.range.value_or(scenario.range.value_or(defaults::kRangeShareOfExtent * problem.space.maxExtent()));
  r.goal_bias = settings.goal_bias.value_or(scenario.goal_bias.value_or(defaults::kGoalBias));
  r.goal_mode = settings.goal_mode.value_or(scenario.goal_mode.value_or(defaults::kGoalMode));
  r.selector = settings.selector.value_or(scenario.selector.value_or(defaults::kSelector));
  r.section_search = settings.section_search.value_or(scenario.section_search.value_or(defaults::kSectionSearch));
  r.margin_scale = result.margin_scale;
  result.range = r.range;
  result.goal_bias = r.goal_bias;
  auto source = [](bool caller, bool scenario) {
    return caller ? SettingSource::Caller : scenario ? SettingSource::Scenario : SettingSource::Default;
  };
  result.range_source = source(settings.range.has_value(), scenario.range.has_value());
  result.goal_bias_source = source(settings.goal_bias.has_value(), scenario.goal_bias.has_value());
  result.goal_mode = r.goal_mode;
  result.selector = r.selector;
  result.section_search = r.section_search;
  return r;
}

// The chosen planner's search (no default: -Wswitch names a kind without a branch).
void runPlanner(const Problem& problem, const PlannerSettings& settings, const detail::ResolvedSettings& resolved,
                const std::shared_ptr<collision::MotionValidator>& motion, scheduler::StopToken& stop, Result& result) {
  switch (settings.planner) {
    case PlannerKind::OmplRrt:
    case PlannerKind::OmplPrrt:
    case PlannerKind::OmplEst:
    case PlannerKind::OmplFmt:
    case PlannerKind::OmplLbtrrt:
    case PlannerKind::OmplQrrt:
      detail::solveWithOmpl(problem, settings, resolved, motion, stop, result);
      return;
    case PlannerKind::Drrt:
      detail::runDrrt(problem, settings, resolved, stop, result);
      return;
    case PlannerKind::FibrationRrt:
      detail::runFibrationRrt(problem, buildTree(problem, settings.tree), settings, resolved, stop, result);
      return;
    case PlannerKind::Rrt:
      detail::runRrt(problem, settings, resolved, motion, stop, result);
      return;
    case PlannerKind::TaskRrt:
      detail::runTaskRrt(problem, settings, resolved, motion, stop, result);
      return;
  }
  throw std::logic_error("solve: planner kind " + std::to_string(static_cast<int>(settings.planner)) + " has no branch");
}

// Everything after validation. Throws TreeError for a tree that cannot be built; any other
// exception is a bug.
void plan(const Problem& problem, const PlannerSettings& settings, Clock::time_point started, scheduler::StopToken& stop,
          Result& result) {
  const auto exact = problem.makeChecker();
  for (const auto* which : {&problem.start, &problem.goal}) {
    const std::string why = exact->explainInvalid(which->data());
    if (!why.empty()) {
      result.status = Status::InvalidInput;
      result.message = std::string(which == &problem.start ? "start" : "goal") + " is invalid: " + why;
      return;
    }
  }
  const auto checker = plannersChecker(problem, settings, exact, result);
  auto motion = std::make_shared<collision::MotionValidator>(checker, settings.motion_resolution_fraction);
  const detail::ResolvedSettings resolved = resolve(problem, settings, result);
  runPlanner(problem, settings, resolved, motion, stop, result);
  // Shortcutting (issue 13) with the planners' own validator, within the solve's deadline. Not
  // on task-space problems: a straight joint-space segment leaves the TCPs' task space (spec A.5.2).
  bool task_space = false;
  for (int i = 1; i < problem.tree.size(); ++i) task_space = task_space || problem.tree.partialMap(i) != nullptr;
  PlannerSettings shortening = settings;
  if (task_space) shortening.simplify = false;
  detail::shortenSolvedPath(shortening, *motion, started, stop.deadline(), stop.parent(), result);
}

}  // namespace

Result solve(const Problem& problem, const PlannerSettings& settings, const scheduler::StopToken* caller_stop) {
  const auto t0 = Clock::now();
  Result result;
  result.planner = toString(settings.planner);
  // The solve's own token: it follows the caller's, and only it is ever tripped by the solve.
  scheduler::StopToken stop(caller_stop);
  try {
    checkSettings(settings);
    problem.validate();
    if (problem.goal_map && (settings.planner == PlannerKind::OmplRrt || settings.planner == PlannerKind::OmplPrrt))
      throw std::invalid_argument(std::string(toString(settings.planner)) + " does not take task goals (goal.type: task)");
  } catch (const std::exception& e) {
    result.status = Status::InvalidInput;
    result.message = e.what();
    return result;
  }
  // The time limit covers the whole call, set-up included.
  stop.setDeadline(t0 + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(std::min(settings.time_limit_s, 1e9))));
  try {
    plan(problem, settings, t0, stop, result);
  } catch (const TreeError& e) {
    result = Result{};
    result.planner = toString(settings.planner);
    result.status = Status::InvalidInput;
    result.message = std::string("fibration tree: ") + e.what();
  } catch (const std::exception& e) {
    result.status = Status::InternalError;
    result.path.clear();
    result.message = std::string("internal error in ") + result.planner + ": " + e.what();
  }
  result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace fibtree::engine
