#pragma once
// What a solve takes and what it gives back: PlannerSettings in, Result out.
//
//   fibtree::engine::PlannerSettings settings{.planner = PlannerKind::FibrationRrt, .seed = 7};
//
// Threading: plain values; copy them freely between threads.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fibtree/scheduler/selector.hpp"

namespace fibtree::engine {

enum class PlannerKind {
  FibrationRrt,  ///< Fibration-RRT over the problem's fibration tree (root only: PlanNode alone)
  Rrt,           ///< the bare RRT extend loop on the root space
  OmplRrt,       ///< OMPL's RRT on the same space, checker, metric and resolution
  OmplPrrt,      ///< OMPL's pRRT (its own std::threads, `threads` of them) on the same problem
  // Baselines of the paper's benchmarks 2-4 (OMPL 1.5.2 through the same bridge as ompl-rrt).
  OmplEst,       ///< OMPL's EST
  OmplFmt,       ///< OMPL's FMT* in radius mode (its default k overflows from 32 dimensions)
  OmplLbtrrt,    ///< OMPL's LBT-RRT, ended at its first solution
  OmplQrrt,      ///< OMPL 1.5.2's QRRT (2020) over the prioritization chain's levels
  Drrt,          ///< discrete RRT over per-robot PRM roadmaps (decomposition tree's leaves)
  TaskRrt,       ///< the paper's task-space baseline: RRT on the root, IK samples, Jacobian propagation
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

/// Why a solve ended. Exact is the only solved status.
enum class Status {
  Exact,          ///< a path from the start into the goal region
  Approximate,    ///< timed out; the path ends at the vertex nearest the goal
  Timeout,        ///< timed out with nothing nearer the goal than the start
  Cancelled,      ///< the caller's stop token tripped
  InvalidInput,   ///< bad settings or problem (message names the field)
  VertexLimit,    ///< a tree reached max_vertices
  MemoryLimit,    ///< the trees reached max_memory_mb
  InternalError,  ///< a bug in fibtree (message says where); not the caller's fault
};

/// Settings of one solve. Fields a scenario's planner_settings may set are std::optional: unset
/// means "the scenario's value, else the default given"; set means the caller's value wins.
struct PlannerSettings {
  PlannerKind planner = PlannerKind::FibrationRrt;
  double time_limit_s = 10.0;  ///< for the whole call, set-up included
  std::uint64_t seed = 0;
  int threads = 1;
  /// Run the workers as tasks of the TBB arena the caller is in (call solve() inside your own
  /// task_arena::execute to bound its threads together with your other work) instead of an arena
  /// of `threads` slots of the solve's own. `threads` workers are still started.
  bool use_caller_arena = false;
  std::optional<double> range;      ///< default: 0.2 x the space's largest extent
  std::optional<double> goal_bias;  ///< default 0.05
  double motion_resolution_fraction = 0.001;  ///< of each robot's largest extent
  /// Grow robots by half a check step (see collision::inflateForResolution) so that every
  /// returned path is valid at any finer resolution; off: plain discrete checks.
  bool safety_margin = true;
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
  /// Apply the scenario's planner_settings to the optional fields left unset here.
  bool use_scenario_overrides = true;

  // Fibration-RRT (defaults: the paper's and the authors' latest code).
  TreeChoice tree = TreeChoice::Scenario;
  std::optional<GoalMode> goal_mode;             ///< default TopDown
  std::optional<scheduler::Selector> selector;   ///< default Exponential
  std::optional<bool> section_search;            ///< Alg. 6 when a node starts; default on
  double child_goal_threshold = 0.1;   ///< goal threshold of every node below the root
  double path_bias = 0.5;              ///< restriction sampling: probability of sampling the base path
  double path_radius = 0.1;            ///< ... then uniform in this box around the path point
  double perturbation_radius = 0.05;   ///< ... else a base-tree vertex perturbed by this much
  int side_step_branching = 2;         ///< sequential section search: side steps per failure
  int side_step_depth = 5;             ///< ... and how deep they recurse
  int side_step_fiber_tries = 10;      ///< fiber samples per side step
  int max_permutations = 10;           ///< parallel section search: robot orders tried

  // dRRT (PlannerKind::Drrt): seconds of PRM roadmap construction per robot, inside the time limit.
  double drrt_roadmap_time_s = 1.0;

  // Search tails, tracing and path shortcutting (issue 13; docs/DESIGN.md "Search tails").
  /// The paper's search exactly as first landed (bit-identical at one thread): none of the tail
  /// remedies below, and no shortcutting.
  bool paper_defaults = false;
  /// Nodes below a parallel fibration shortcut their solution paths before the node above uses them.
  bool shortcut_child_paths = true;
  /// Solved nodes below the root publish alternative solution paths as they keep growing.
  bool alternative_paths = true;
  /// Parallel fibrations: the share of iterations that move one child's coordinates only
  /// (measured slower on multi-disks, no gain on cube-robots: off by default).
  double block_moves = 0.0;
  /// Restart a stalled root after unit x luby(k) iterations of its k-th attempt (0: never; off
  /// by default: no measured gain, and a unit of 2000 slowed multi-disks down).
  std::uint64_t restart_unit_iterations = 0;
  /// Shorten the returned path (engine/shortcut.hpp) within the time limit and 1500 attempts:
  /// unset, `simplify_time_s` leaves a work budget (5 % of the search's link checks, at least one
  /// pass over the path; the result stays a function of the seed); set, it is a wall-clock bound
  /// instead.
  bool simplify = true;
  std::optional<double> simplify_time_s;
  /// Write a JSON-lines trace of the Fibration-RRT search here (empty: none), every interval.
  std::string trace_path;
  double trace_interval_s = 0.05;

  // Search-tree export (fibtree view --tree), as OMPL's getPlannerData hands back the graph a
  // run built: per tree node, up to this many of its search tree's vertices, spread evenly over
  // insertion order, are copied into Result::search_trees when the solve ends. 0: none.
  std::size_t keep_search_tree_vertices = 0;

  // Prioritized fallback chain (issue 13; docs/DESIGN.md "Search tails"): a parallel root that
  // has not solved after this many of its own iterations hands every other quantum it gets to a
  // chain of sequential fibrations over its children (sharing their trees); the first root to
  // solve ends the solve. 0: never. Not in the paper's mode, not in deterministic rounds.
  std::uint64_t fallback_after_iterations = 4000;
  /// Chain nodes draw the robot they add from its decomposition node's tree and paths with this
  /// probability, else uniformly (which keeps the chain probabilistically complete).
  double fallback_fiber_hint = 0.5;

  // Task space (issue 11: partial fibrations, Task-RRT; docs/DESIGN.md "Partial fibrations").
  /// Nodes over task-space arms find nearest neighbours by their TCP positions (L-infinity over
  /// the stacked TCPs, spec A.3.4); off: by the joint metric.
  bool tcp_nearest = true;
  /// task-rrt: the fair baseline (every arm samples its TCP box, propagation as Fibration-RRT's)
  /// or the authors' RRTtask as it ran (arms without a TCP box sample joint space; the first
  /// propagated state dropped; arms zipped by index; the non-improving count never reset).
  enum class TaskRrtMode { Fair, Authors };
  TaskRrtMode task_rrt_mode = TaskRrtMode::Fair;

  // Stalled-root trigger of the prioritized fallback chain (issue 13; docs/DESIGN.md "Search
  // tails"): the chain also starts once the root has run this many iterations without bringing
  // its best goal distance down by 1 %, or once its parallel section search has tried every order
  // of its children's paths without reaching the goal, before `fallback_after_iterations` (where
  // iterations cost milliseconds that count came late or never). 0: only the iteration count
  // starts the chain.
  std::uint64_t fallback_stall_iterations = 500;
  /// Once the chain runs, solved children of the root also hand every other quantum to it (they
  /// keep growing with the other half, which restriction sampling's completeness needs).
  bool fallback_shares_children = true;

  // Path-velocity decomposition (issue 11, time; docs/DESIGN.md "Time").
  /// Timed nodes find nearest neighbours only among vertices from which the sample is reachable
  /// forwards in time within the speed limit (spec A.7.6); off: by the node's metric alone, the
  /// sample's time then raised into reach. Not in the paper's mode.
  bool timed_nearest = true;
  /// A time fiber's section search also follows paths through other branches of its child's
  /// tree (to goal vertices drawn uniformly), not only the paths the child publishes. Not in the
  /// paper's mode.
  bool time_branches = true;

  // Budgeted parallel section search (issue 13, drones-in-pipe; engine/src/parallel_section.cpp,
  // docs/DESIGN.md "Search tails"). A parallel node's section search checks only the robot a
  // segment moves, orders the robots greedily (the first that can follow its path goes next),
  // and runs in slices within a work budget: `parallel_section_floor` checks of the node's whole
  // team (in link checks) at first, then as many link checks as the node's own RRT has spent,
  // resuming where it stopped. Off: Alg. 6's parallel search run to its end when the node starts
  // (as in the paper's mode and in --deterministic).
  bool budgeted_parallel_sections = true;
  std::uint64_t parallel_section_floor = 2000;
  // Rest-pose fiber hint (issue 13, forest; docs/DESIGN.md "Search tails"): a node whose fiber
  // completes robots planned below as their bases (a mobile manipulator's yaw and arm over its
  // base disk) draws those coordinates, with this probability, near the straight segment from its
  // start to its goal (uniform in a box of half-width `fiber_rest_radius`), else uniformly.
  // 0: off. Not in the paper's mode.
  double fiber_rest_bias = 0.5;
  double fiber_rest_radius = 0.1;
  // Prioritized sequential sections (issue 13, drones-in-pipe-prioritization; docs/DESIGN.md
  // "Search tails", engine/src/prioritized_section.hpp): when Alg. 6's sequential section search
  // of a node fails, the node's new robots are planned along its child's path (an RRT over the
  // progress along that path, never going back, and the new robots' coordinates) for up to
  // `prioritized_section_iterations` iterations, drawn near the child's values with probability
  // `prioritized_section_hint`. Off: Alg. 6 only. Not in the paper's mode.
  bool prioritized_sections = true;
  std::uint64_t prioritized_section_iterations = 2000;
  double prioritized_section_hint = 0.5;
  // Route novelty below a time fiber (issue 11, path-velocity decomposition; docs/DESIGN.md
  // "Time", engine/src/time_routes.hpp). Not in the paper's mode.
  /// The branch paths the time section search follows are the most novel of several candidates
  /// against the routes it already tried (compared through the child's own child: the TCP path).
  bool time_route_novelty = true;
  /// Paths a time fiber's child publishes unshortened (an arm's) are shortcut before they are
  /// timed: the raw ones take longer than the time there is.
  bool time_shortcut_published = true;
  /// A section that stalls with time to spare (blocked at a point for the rest of the time, as
  /// where a moving obstacle fills a lane) marks that point as a wall; base paths whose routes
  /// pass near a wall are not timed: the child's tree paths give way to a fresh tree, fresh trees
  /// are redrawn (docs/DESIGN.md, Time).
  bool time_route_walls = true;
  /// The child of a time fiber checks its robots grown by the margins of the node above (whose
  /// check step spans time too, so its margins are larger): else the child's shortcut paths hug
  /// obstacles closer than the node above may pass, at any time.
  bool time_child_margins = true;

  // Whole-root task-space samples (issue 11, mobile-manipulators; docs/DESIGN.md "Partial
  // fibrations", engine/src/tcp_box_sampler.hpp). Not in the paper's mode.
  /// Share of the samples of a node over task-space arms that put every TCP uniformly in its box
  /// (the rest are restriction samples). 0 (the default): restriction samples only; 0.5 helped
  /// mobile-manipulators but fixed-on-wall seed 2 then missed its 40,000-vertex budget.
  double tcp_box_samples = 0.0;
  /// The selection weight of such a node is multiplied by this (1: the paper's criterion): its
  /// solved arms keep growing for completeness, but took two thirds of the iterations.
  double arm_root_share = 4.0;

  /// The selection weight of every unsolved node that may be expanded (the frontier: its
  /// children are solved) is multiplied by this; 1 is the paper's criterion, which gave the one
  /// unsolved node of airship-coordination's 16-node prioritization chain a tenth of the
  /// iterations (docs/DESIGN.md "Search tails"). Solved nodes keep a share (completeness).
  /// Not in the paper's mode.
  double unsolved_share = 16.0;

  // Goal-posture schedules (issue 11, fixed-on-wall; docs/DESIGN.md "Partial fibrations",
  // engine/src/goal_postures.hpp). Not in the paper's mode.
  /// A node over two or more task-space arms also moves its TCPs one arm at a time towards
  /// collision-free goal postures, with up to this share of the node's own search work (link
  /// checks); 0: off. 4 solved fixed-on-wall seeds 1-10 in at most 14 s, 1 in at most 102 s.
  double goal_posture_share = 4.0;
};

/// The defaults the optional settings fall back to when neither caller nor scenario sets them.
namespace defaults {
inline constexpr double kRangeShareOfExtent = 0.2;
inline constexpr double kGoalBias = 0.05;
inline constexpr GoalMode kGoalMode = GoalMode::TopDown;
inline constexpr scheduler::Selector kSelector = scheduler::Selector::Exponential;
inline constexpr bool kSectionSearch = true;
}  // namespace defaults

/// Where a resolved optional setting came from: the caller, the scenario's planner_settings, or
/// the default.
enum class SettingSource { Default, Scenario, Caller };

struct NodeStats {
  std::string name;
  int dimension = 0;
  std::uint64_t vertices = 0;
  std::uint64_t iterations = 0;
  double first_solution_s = -1.0;  ///< -1: not solved
  // Partial fibrations: restriction samples lifted through the node's partial edges (IK), and
  // how many of those lifts failed (each a rejected sample).
  std::uint64_t lift_attempts = 0;
  std::uint64_t lift_failures = 0;
};

/// One node's search tree as a solve left it (PlannerSettings::keep_search_tree_vertices).
struct SearchTree {
  int node = 0;                      ///< index in the fibration tree (0: the root)
  int state_size = 0;                ///< doubles per state: the node space's storage layout
  std::uint64_t total_vertices = 0;  ///< vertices the tree held; every stride-th of them is kept
  std::uint64_t stride = 1;
  std::vector<double> states;        ///< kept vertices, state_size doubles each, in insertion order
  /// Per kept vertex: the kept vertex its edge runs to (its nearest kept ancestor), -1 at a root.
  std::vector<std::int64_t> parents;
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
  /// Robot links those checks covered (collision::CollisionContext::link_checks; Fibration-RRT
  /// and RRT; 0 when the planner does not count them): the search work shortcutting is budgeted by.
  std::uint64_t collision_link_checks = 0;
  double goal_distance = 0.0;  ///< distance of the path's end to the goal (approximate results)
  std::uint64_t tree_bytes = 0;  ///< bytes the trees held at the end (the figure max_memory_mb bounds)
  // The settings the solve ran with, once resolved (caller, then scenario, then default).
  double range = 0.0;
  double goal_bias = 0.0;
  GoalMode goal_mode = defaults::kGoalMode;
  scheduler::Selector selector = defaults::kSelector;
  bool section_search = defaults::kSectionSearch;
  double margin_scale = 0.0;  ///< safety margin used: 1 full, 0.5 or 0.25 shrunk, 0 none
  std::vector<NodeStats> nodes;
  std::string message;  ///< why the input was invalid, or what went wrong inside
  // Shortcutting (issue 13): lengths in the space's metric; equal when nothing was shortened.
  double raw_path_length = 0.0;  ///< the planner's path, before shortcutting
  double path_length = 0.0;      ///< the returned path
  double simplify_time_s = 0.0;
  int root_restarts = 0;  ///< Fibration-RRT: how often a stalled root was restarted
  /// Where range and goal_bias came from (issue 13: solve and bench say which settings ran).
  SettingSource range_source = SettingSource::Default;
  SettingSource goal_bias_source = SettingSource::Default;
  /// Fibration-RRT: the prioritized fallback chain's root solved (the path is its), and the
  /// chain's own nodes, root first (empty when the chain never ran).
  bool solved_by_fallback = false;
  std::vector<NodeStats> fallback_nodes;
  std::vector<std::vector<double>> raw_path;  ///< the planner's path when it was shortened, else empty
  std::vector<SearchTree> search_trees;  ///< see PlannerSettings::keep_search_tree_vertices

  bool solved() const { return status == Status::Exact; }
};

// One vocabulary for names, shared by the CLI, the scenario loader and the result files.
const char* toString(Status status);
const char* toString(PlannerKind planner);
const char* toString(TreeChoice tree);
const char* toString(GoalMode mode);
const char* toString(scheduler::Selector selector);
const char* toString(SettingSource source);  ///< "default", "scenario", "caller"
/// Parses "fibration-rrt", "rrt", "ompl-rrt", ... (plannerNames()); std::nullopt for anything else.
std::optional<PlannerKind> parsePlanner(const std::string& name);
std::vector<std::string> plannerNames();
std::optional<TreeChoice> parseTreeChoice(const std::string& name);
std::optional<GoalMode> parseGoalMode(const std::string& name);
/// "exponential", "uniform", "last-node" (the original's "last_level" too).
std::optional<scheduler::Selector> parseSelector(const std::string& name);

}  // namespace fibtree::engine
