#pragma once
// Internal: planning on nodes with a time coordinate (spec A.7). The section rule of a time fiber
// (path-velocity decomposition: follow the base path at full speed, wait where it is blocked) and
// the extend step of timed nodes (the sample's time raised into the reachable cone).
// Threading: TimedSteering is immutable and called concurrently; a TimeSectionSearch runs on one thread.
#include <memory>
#include <mutex>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/fibration_tree.hpp"
#include "fibtree/engine/settings.hpp"
#include "node_planner.hpp"
#include "section_inputs.hpp"
#include "time_routes.hpp"

namespace fibtree::engine::detail {

/// Wait steps (s) and goal times tried by the time section search.
struct TimeSectionSettings {
  double wait = 0.5;      ///< the spec's wait step
  int goal_time_tries = 8; ///< goal times sampled for the last segment
  double max_piece = 0.25; ///< base path segments are cut into pieces no longer than this (base metric)
  double max_pull = 0.5;   ///< how far IK may move a cut point onto the task band (base metric)
};

/// The section search of a node whose fiber is its time coordinate: the child's solution path
/// (configurations) is timed at full speed from the node's start; a segment that collides at its
/// time is retried after waiting in place for `wait` seconds, until the time runs out. Waypoints
/// keep the TCPs of task-space children in their boxes (moved there by IK, else passed without
/// stopping). The last waypoint is the path's end when it lifts into the goal region, else the
/// goal's configuration, reached at a goal time (the region's samples), no earlier than full
/// speed allows. Every valid state it reaches stays in the node's tree.
struct TimeSectionSearch : SectionInputs {
  /// Where a failed search got stuck: the farthest it came along the path (the child state of
  /// the last waypoint it reached, the start at worst) and the time it had to spare there, beyond
  /// what the rest of the path takes at full speed. It waited there in every slot up to
  /// max_time, so a large spare means the way on is blocked for the rest of the interval (a
  /// moving obstacle filling a lane), a small one that the path took too long.
  struct Stall {
    std::vector<double> child_state;
    double spare = 0.0;
  };
  /// The base path to follow; null: the child's first solution.
  const PathSnapshot* path = nullptr;
  TimeSectionSettings settings = {};
  Stall* stall = nullptr;  ///< out (optional), set when run() returns false after searching

  /// True when the node's goal was reached (the node is then solved).
  bool run();
};

/// Paths of a node's child through other branches of its tree (the routes its first path and
/// alternatives do not take; a route a moving obstacle blocks for the whole time is abandoned
/// this way): each call picks a vertex of the child's tree whose lift is in the node's goal
/// region at the region's latest time (for PathVelocity: a TCP within 0.5 of the target, where
/// the child aims at 0.1, so both routes round the pillar have such vertices) uniformly among
/// those found so far, and returns the child's tree path to it, shortcut as published paths
/// are. Scans at most `scan_per_call` new vertices per call. Threading: one caller of next() at
/// a time (the child may grow meanwhile); noteTried(), noteStall(), blocked() and walls() from any
/// thread (the route memory is behind a mutex).
class ChildBranches {
 public:
  ChildBranches(const FibrationTree& tree, int node, const NodeSetup& node_setup, const NodePlanner& child,
                std::uint64_t seed, std::size_t scan_per_call = 20000);
  /// Route novelty (time_routes.hpp): tree paths are the most novel of `route_candidates` goal
  /// vertices drawn, and a fresh child tree is grown over the most novel of `route_candidates`
  /// fresh trees of the child's only child (`settings`: their restriction sampler's). Off: as before.
  void preferNovelRoutes(const PlannerSettings& settings, const NodePlanner* grandchild, int route_candidates = 4);
  /// A base path the section search followed without reaching the goal (any thread).
  void noteTried(const PathSnapshot& path);
  /// Route walls (settings.time_route_walls): a failed section's stall with at least
  /// `wall_spare` seconds to spare marks a wall (any thread). Returns whether it did.
  bool noteStall(const TimeSectionSearch::Stall& stall);
  /// Whether `path` (of the child) passes within `wall_radius` of a wall (any thread).
  bool blocked(const std::vector<std::vector<double>>& path, bool of_image = false) const;
  std::size_t walls() const;
  bool route_walls = false;   ///< set before the first next()
  double wall_spare = 4.0;    ///< s: eight wait slots and more
  double wall_radius = 0.25;  ///< in the routes' image (PathVelocity: TCP metres; a lane is 0.8 wide)
  /// Null while no vertex of the child's tree lifts into the goal region. Every other call
  /// instead grows a fresh tree of the child (its setup, a new seed, at most `fresh_vertices`)
  /// until it solves and returns its path: one tree reaches its goal region by one route, and
  /// an independent one may take another. Adds the fresh tree's iterations to `work`.
  std::unique_ptr<PathSnapshot> next(collision::CollisionContext& ctx, const scheduler::StopToken* stop,
                                     std::uint64_t* work = nullptr);
  std::size_t goalVertices() const { return goal_vertices_.size(); }
  std::size_t fresh_vertices = 100000;  ///< bound on each fresh tree
  bool fresh_trees = true;              ///< off: tree paths of the child's own tree only

 private:
  const FibrationTree& tree_;
  int node_;
  std::shared_ptr<const GoalRegion> goal_;
  std::vector<double> lifted_;  ///< the node's start, the child's coordinates written into it
  double goal_time_ = 0.0;       ///< the latest goal time sampled
  const NodePlanner& child_;
  spaces::Rng rng_;
  std::size_t scan_per_call_;
  std::size_t scanned_ = 0;
  std::vector<VertexId> goal_vertices_;
  std::uint64_t calls_ = 0;
  RouteMemory routes_;  ///< guarded by routes_mutex_ (noteTried comes from any section's thread)
  mutable std::mutex routes_mutex_;
  std::size_t novel(const std::vector<std::vector<std::vector<double>>>& candidates, bool of_image = false) const;
  const PlannerSettings* novelty_settings_ = nullptr;  ///< null: no route novelty
  const NodePlanner* grandchild_ = nullptr;
  int route_candidates_ = 1;
  std::vector<VertexId> treePath(VertexId goal_vertex) const;
  std::unique_ptr<PathSnapshot> freshPath(collision::CollisionContext& ctx, const scheduler::StopToken* stop,
                                          std::uint64_t* work);
  std::unique_ptr<NodePlanner> freshGrandchild(collision::CollisionContext& ctx, const scheduler::StopToken* stop,
                                               std::uint64_t* work);
};

/// `states` (a path of `child`) shortcut as published paths below a time fiber are (bounded by
/// attempts, the seed given): a path the child publishes unshortened (an arm's, whose straight
/// joint shortcuts leave its task band, which the section's waypoints restore) may take longer
/// than the time there is.
std::unique_ptr<PathSnapshot> shortcutForTiming(const NodePlanner& child, std::vector<std::vector<double>> states,
                                                std::uint64_t seed, const scheduler::StopToken* stop);

/// True when `node`'s only fiber axis is a time coordinate (a Projection_TimeBased edge below it).
bool hasTimeFiber(const FibrationTree& tree, int node);

/// The extend step of a node with time coordinates: the target's time is raised to at least
/// `slack` x the time its configuration change takes at full speed (a sample in the past or
/// too soon becomes one the robot can reach, waiting allowed), and capped at max_time. Then the
/// inner steering runs (task-space propagation), or a straight segment of at most `range`.
class TimedSteering final : public Steering {
 public:
  TimedSteering(std::shared_ptr<const Steering> inner, std::shared_ptr<const collision::MotionValidator> motion,
                double range, double slack = 1.25);
  void steer(const double* from, const double* to, collision::CollisionContext& ctx,
             std::vector<double>& out) const override;

 private:
  std::shared_ptr<const Steering> inner_;
  std::shared_ptr<const collision::MotionValidator> motion_;
  double range_, slack_;
};

}  // namespace fibtree::engine::detail
