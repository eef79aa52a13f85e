#pragma once
// The planner front door: settings in, result out.
//
//   fibtree::engine::PlannerSettings settings{.planner = PlannerKind::FibrationRrt, .seed = 7};
//   fibtree::engine::Result result = fibtree::engine::solve(problem, settings);
//
// Threading: solve() may be called from several threads at once on the same Problem (each call
// owns its trees); `stop` may be tripped from any thread to cancel a running solve.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fibtree/engine/problem.hpp"
#include "fibtree/scheduler/scheduler.hpp"
#include "fibtree/scheduler/stop_token.hpp"

namespace fibtree::engine {

enum class PlannerKind {
  FibrationRrt,  ///< Fibration-RRT over the problem's fibration tree (root only: PlanNode alone)
  Rrt,           ///< the bare RRT extend loop on the root space
  OmplRrt,       ///< OMPL's RRT on the same space, checker, metric and resolution
  OmplPrrt,      ///< OMPL's pRRT (its own std::threads, `threads` of them) on the same problem
};

/// Which fibration tree Fibration-RRT plans over.
enum class TreeChoice {
  Scenario,        ///< the scenario's own `projections` (root only when it has none)
  None,            ///< root only: Fibration-RRT is PlanNode alone
  Decomposition,   ///< one parallel fibration onto each robot
  Prioritization,  ///< a chain of sequential fibrations, robots in scenario order (robot 1 first)
};

/// How the nodes below the root get their goals (paper, Sec. "Goal Setting").
enum class GoalMode {
  TopDown,   ///< project the root goal down; children use the child threshold
  BottomUp,  ///< leaf goals lifted upwards: a node's goal is the liftable region of its children's
};

enum class Status { Exact, Approximate, Timeout, Cancelled, InvalidInput, VertexLimit, MemoryLimit };

struct PlannerSettings {
  PlannerKind planner = PlannerKind::FibrationRrt;
  double time_limit_s = 10.0;
  std::uint64_t seed = 0;
  int threads = 1;
  /// Run the workers as tasks of the TBB arena the caller is in (call solve() inside your own
  /// task_arena::execute to bound its threads together with your other work) instead of an arena
  /// of `threads` slots of the solve's own. `threads` workers are still started.
  bool use_caller_arena = false;
  std::optional<double> range;  ///< default: 0.2 x the space's largest extent (or the scenario's)
  std::optional<double> goal_bias;  ///< default 0.05 (or the scenario's)
  double motion_resolution_fraction = 0.001;  ///< of each robot's largest extent
  /// Grow robots by half a check step (see collision::inflateForResolution) so that every
  /// returned path is valid at any finer resolution; off: plain discrete checks.
  bool safety_margin = true;
  double margin_scale = 1.0;  ///< set by solve(): the margin actually used (1 full, 0 none)
  std::size_t max_vertices = std::size_t{1} << 22;  ///< per tree; status VertexLimit when one is full
  /// Bound on the bytes all trees of the solve hold together (stores and nearest indexes, MiB);
  /// status MemoryLimit when the next vertex would pass it. Unset: no bound.
  std::optional<double> max_memory_mb;
  std::uint64_t iterations_per_quantum = 16;  ///< RRT iterations per scheduler quantum (a node's first, if adaptive)
  bool adaptive_quantum = true;  ///< quanta of about 75 us per node (scheduler/quantum_sizer.hpp)
  /// Bit-identical results for a seed at any thread count: rounds of `quanta_per_round` quanta
  /// against frozen trees, merged in a fixed order (costs a barrier per round).
  bool deterministic = false;
  int quanta_per_round = 8;
  scheduler::Selector selector = scheduler::Selector::Exponential;
  bool use_scenario_overrides = true;  ///< apply the scenario's planner_settings (range, goal bias)

  // Fibration-RRT (defaults: the paper's and the authors' latest code).
  TreeChoice tree = TreeChoice::Scenario;
  GoalMode goal_mode = GoalMode::TopDown;
  double child_goal_threshold = 0.1;   ///< goal threshold of every node below the root
  double path_bias = 0.5;              ///< restriction sampling: probability of sampling the base path
  double path_radius = 0.1;            ///< ... then uniform in this box around the path point
  double perturbation_radius = 0.05;   ///< ... else a base-tree vertex perturbed by this much
  bool section_search = true;          ///< Alg. 6 when a node starts
  int side_step_branching = 2;         ///< sequential section search: side steps per failure
  int side_step_depth = 5;             ///< ... and how deep they recurse
  int side_step_fiber_tries = 10;      ///< fiber samples per side step
  int max_permutations = 10;           ///< parallel section search: robot orders tried
  /// Set when the caller chose these explicitly: the scenario's planner_settings then yield.
  bool goal_mode_set = false, selector_set = false, section_search_set = false;

  // Search tails, tracing and path shortcutting (issue 13; docs/DESIGN.md "Search tails").
  /// The paper's search exactly as first landed (bit-identical at one thread): none of the tail
  /// remedies below, and no shortcutting.
  bool paper_defaults = false;
  /// Solved nodes below the root publish alternative solution paths as they keep growing.
  bool alternative_paths = true;
  /// Parallel fibrations: the share of iterations that move one child's coordinates only
  /// (measured slower on multi-disks, no gain on cube-robots: off by default).
  double block_moves = 0.0;
  /// Restart a stalled root after unit x luby(k) iterations of its k-th attempt (0: never; off
  /// by default: no measured gain, and a unit of 2000 slowed multi-disks down).
  std::uint64_t restart_unit_iterations = 0;
  /// Nodes below the root shortcut their solution paths before the node above uses them.
  bool shortcut_child_paths = true;
  /// Shorten the returned path (engine/shortcut.hpp) within the time limit: for at most
  /// `simplify_time_s`, or unset: 10 % of the search's time, at least 0.05 s and at most 1 s.
  bool simplify = true;
  std::optional<double> simplify_time_s;
  /// Write a JSON-lines trace of the Fibration-RRT search here (empty: none), every interval.
  std::string trace_path;
  double trace_interval_s = 0.05;
};

struct NodeStats {
  std::string name;
  int dimension = 0;
  std::uint64_t vertices = 0;
  std::uint64_t iterations = 0;
  double first_solution_s = -1.0;  ///< -1: not solved
};

struct Result {
  std::string planner;
  Status status = Status::Timeout;
  /// Root states (storage layout), start first. Unsolved (Approximate, VertexLimit, MemoryLimit):
  /// the path to the vertex nearest the goal, when it is nearer than the start; else empty.
  std::vector<std::vector<double>> path;
  double time_s = 0.0;
  std::uint64_t iterations = 0;
  std::uint64_t vertices = 0;
  std::uint64_t collision_checks = 0;
  double goal_distance = 0.0;  ///< distance of the path's end to the goal (approximate results)
  std::uint64_t tree_bytes = 0;  ///< bytes the trees held at the end (the figure max_memory_mb bounds)
  double range = 0.0;
  double goal_bias = 0.0;
  std::vector<NodeStats> nodes;
  std::string message;  ///< why the input was invalid, if it was
  // Shortcutting (issue 13): lengths in the space's metric; equal when nothing was shortened.
  double raw_path_length = 0.0;  ///< the planner's path, before shortcutting
  double path_length = 0.0;      ///< the returned path
  double simplify_time_s = 0.0;
  int root_restarts = 0;  ///< Fibration-RRT: how often a stalled root was restarted
  std::vector<std::vector<double>> raw_path;  ///< the planner's path when it was shortened, else empty

  bool solved() const { return status == Status::Exact; }
};

const char* toString(Status status);
/// The status of a solve that ended unsolved for `reason` (cancelled, vertex or memory limit, else
/// timeout). A timeout whose tree got closer to the goal is reported as Approximate instead.
Status statusOnStop(scheduler::StopReason reason);
const char* toString(TreeChoice tree);
std::optional<TreeChoice> parseTreeChoice(const std::string& name);
std::optional<GoalMode> parseGoalMode(const std::string& name);
std::optional<scheduler::Selector> parseSelector(const std::string& name);
/// The tree Fibration-RRT would plan over for this problem and choice (throws TreeError).
FibrationTree buildTree(const Problem& problem, TreeChoice choice);
const char* toString(PlannerKind planner);
/// Parses "fibration-rrt", "rrt", "ompl-rrt"; std::nullopt for anything else.
std::optional<PlannerKind> parsePlanner(const std::string& name);
std::vector<std::string> plannerNames();

/// Solves the problem. `stop` (optional) lets the caller cancel; the time limit applies as well.
/// Never throws for bad input: the result then has status InvalidInput and a message.
Result solve(const Problem& problem, const PlannerSettings& settings, scheduler::StopToken* stop = nullptr);

}  // namespace fibtree::engine
