#include "time_section.hpp"

#include "fibtree/engine/shortcut.hpp"
#include "restriction.hpp"
#include "task_steering.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace fibtree::engine::detail {

namespace {

// The group owning storage axis `axis`.
int groupOf(const spaces::Space& space, int axis) {
  for (const auto& c : space.components())
    if (axis >= c.offset && axis < c.offset + c.size) return c.group;
  return -1;
}

// Time a timed state needs at full speed to reach `to` from `from`, over every timed group.
double fullSpeedTime(const spaces::Space& space, const double* from, const double* to) {
  double dt = 0.0;
  for (int g = 0; g < space.groupCount(); ++g)
    if (space.timeAxis(g) >= 0) dt = std::max(dt, space.configDistance(from, to, g) / space.maxVelocity(g));
  return dt;
}

void setTimes(const spaces::Space& space, double t, double* q) {
  for (int g = 0; g < space.groupCount(); ++g)
    if (const int axis = space.timeAxis(g); axis >= 0) q[axis] = t;
}

// Whether the TCPs of `q` (a state of `node`) lie in the boxes of its task-space children,
// widened by `tolerance`: states the section adds must keep the task band (checkPath tests it
// at every state), though the segments between them may leave it, as shortcut segments do.
bool tcpsInBoxes(const FibrationTree& tree, int node, const double* q, double tolerance) {
  std::vector<double> tcp;
  for (int c : tree.node(node).children) {
    if (!tree.partialMap(c)) continue;
    const spaces::Space& box = tree.node(c).space;
    tcp.resize(static_cast<std::size_t>(box.storageSize()));
    if (!tree.project(c, q, tcp.data())) return false;
    for (int k = 0; k < box.storageSize(); ++k)
      if (!(tcp[static_cast<std::size_t>(k)] >= box.lowerBound(k) - tolerance &&
            tcp[static_cast<std::size_t>(k)] <= box.upperBound(k) + tolerance))
        return false;
  }
  return true;
}

// Moves `q`, the point at fraction f between the states a and b of `node`, onto the boxes of
// its task-space children: each TCP is aimed at the point at f between the TCPs of a and b
// (clamped into its box) and lifted from q (the local IK solution first). False when a lift fails
// or lands farther than `max_move` from q, which then keeps its value.
bool ontoTaskBoxes(const FibrationTree& tree, int node, const double* a, const double* b, double f, double* q,
                   spaces::Rng& rng, double max_move) {
  const spaces::Space& space = tree.node(node).space;
  std::vector<double> moved(q, q + space.storageSize()), tcp_a, tcp_b;
  for (int c : tree.node(node).children) {
    const PartialMap* map = tree.partialMap(c);
    if (!map) continue;
    const spaces::Space& box = tree.node(c).space;
    const auto size = static_cast<std::size_t>(box.storageSize());
    tcp_a.resize(size);
    tcp_b.resize(size);
    if (!map->project(a, tcp_a.data()) || !map->project(b, tcp_b.data())) return false;
    for (std::size_t k = 0; k < size; ++k)
      tcp_a[k] = std::clamp(tcp_a[k] + f * (tcp_b[k] - tcp_a[k]), box.lowerBound(static_cast<int>(k)),
                            box.upperBound(static_cast<int>(k)));
    if (!map->liftNear(tcp_a.data(), rng, moved.data())) return false;
  }
  if (space.distance(moved.data(), q) > max_move) return false;
  std::copy(moved.begin(), moved.end(), q);
  return true;
}

double timeOf(const spaces::Space& space, const double* q) {
  for (int g = 0; g < space.groupCount(); ++g)
    if (const int axis = space.timeAxis(g); axis >= 0) return q[axis];
  return 0.0;
}

// How far a cut point's TCP may leave its box: the task steering's own tolerance.
constexpr double kTcpTolerance = 0.005;

}  // namespace

bool hasTimeFiber(const FibrationTree& tree, int node) {
  if (tree.kindBelow(node) != FibrationKind::Sequential) return false;
  const auto& fiber = tree.fiberAxes(node);
  const spaces::Space& space = tree.node(node).space;
  return fiber.size() == 1 && space.timeAxis(groupOf(space, fiber[0])) == fiber[0];
}

bool TimeSectionSearch::run() {
  if (planner.solved()) return true;
  const PathSnapshot* base = path ? path : child.solution();
  if (!base || base->states.empty()) return false;
  const spaces::Space& space = planner.space();
  const int child_id = tree.node(node).children[0];
  const double t_max = space.upperBound(tree.fiberAxes(node)[0]);
  const auto n = static_cast<std::size_t>(space.storageSize());
  // Waypoints: the base path lifted into the node (times set as it goes), then the goal's configuration.
  std::vector<std::vector<double>> waypoints;
  // Long segments are cut so that the robot can stop and wait part of the way along.
  const spaces::Space& base_space = child.space();
  std::vector<double> cut(static_cast<std::size_t>(base_space.storageSize()));
  spaces::Rng lift_rng(0x1f7);  // IK restarts (fixed: the waypoints are a function of the path)
  std::vector<double> previous = base->states.front();  // the last waypoint kept (child state)
  bool ends_at_child_goal = false;  // the last waypoint is the child path's end
  for (std::size_t k = 1; k < base->states.size(); ++k) {
    const double* a = base->states[k - 1].data();
    const double* b = base->states[k].data();
    const int pieces = std::max(1, static_cast<int>(std::ceil(base_space.distance(a, b) / settings.max_piece)));
    for (int j = 1; j <= pieces; ++j) {
      const double f = static_cast<double>(j) / pieces;
      base_space.interpolate(a, b, f, cut.data());
      // A cut point (or a point a shortcut of the child's path put on one of its segments) off
      // the task band is moved onto it by IK, and kept if the static world allows the way there
      // and on to the segment's end; else the robot passes it without stopping.
      if (!tcpsInBoxes(tree, child_id, cut.data(), kTcpTolerance) &&
          !(ontoTaskBoxes(tree, child_id, a, b, f, cut.data(), lift_rng, settings.max_pull) &&
            tcpsInBoxes(tree, child_id, cut.data(), kTcpTolerance) &&
            child.motion().checkMotion(previous.data(), cut.data(), ctx) &&
            child.motion().checkMotion(cut.data(), b, ctx))) {
        continue;
      }
      previous = cut;
      ends_at_child_goal = k + 1 == base->states.size() && j == pieces;
      std::vector<double> q = planner.setup().start;
      tree.insert(child_id, cut.data(), q.data());
      waypoints.push_back(std::move(q));
    }
  }
  spaces::Rng goal_rng(0x7173);
  std::vector<double> goal(n), target(n);
  std::vector<double> goal_times;  // the region's times, tried in order for the last segment
  for (int k = 0; k < settings.goal_time_tries; ++k) {
    planner.setup().goal->sampleGoal(goal_rng, goal.data());
    goal_times.push_back(timeOf(space, goal.data()));
  }
  std::sort(goal_times.begin(), goal_times.end());
  // The child's end is in the node's goal region at a goal time (its TCP at the target): the
  // search ends there. Else it goes on to a goal state (an IK solution of the target).
  bool end_in_goal = false;
  if (ends_at_child_goal && !waypoints.empty()) {
    target = waypoints.back();
    setTimes(space, goal_times.back(), target.data());
    end_in_goal = planner.setup().goal->satisfied(target.data());
  }
  if (!end_in_goal) waypoints.push_back(goal);
  if (waypoints.empty()) return false;

  // Depth-first search over (next waypoint, time): moving on at full speed first, else waiting
  // `wait` seconds in place; (waypoint, wait slot) pairs are visited once, so the search ends.
  struct Open {
    VertexId vertex;
    std::size_t next;
  };
  std::vector<Open> open{{0, 0}};
  std::set<std::pair<std::size_t, long>> seen;
  // The stall: the farthest waypoint index popped, at its earliest time.
  std::size_t far_next = 0;
  double far_time = std::numeric_limits<double>::infinity();
  VertexId far_vertex = 0;
  while (!open.empty()) {
    if (stop && stop->stopRequested()) return false;
    const Open o = open.back();
    open.pop_back();
    const double* here = planner.store().state(o.vertex);
    const double t_here = timeOf(space, here);
    if (!seen.insert({o.next, std::lround(std::floor(t_here / settings.wait))}).second) continue;
    if (o.next > far_next || (o.next == far_next && t_here < far_time)) {
      far_next = o.next;
      far_time = t_here;
      far_vertex = o.vertex;
    }
    // Wait first onto the stack, so that moving on is tried first.
    if (t_here + settings.wait <= t_max) {
      target.assign(here, here + n);
      setTimes(space, t_here + settings.wait, target.data());
      bool reached = false;
      std::size_t valid = 0;
      const VertexId end = planner.addChain(o.vertex, {target}, ctx, &reached, &valid, stop);
      if (reached) return true;
      if (valid == 1) open.push_back({end, o.next});
      here = planner.store().state(o.vertex);  // the store may have grown
    }
    const bool last = o.next + 1 == waypoints.size();
    target = waypoints[o.next];
    const double t_fast = t_here + fullSpeedTime(space, here, target.data()) * (1.0 + 1e-6);
    std::vector<double> times{t_fast};
    if (last) {
      times.clear();
      for (double t : goal_times) times.push_back(std::max(t_fast, t));
    }
    for (double t : times) {
      if (t > t_max) continue;
      setTimes(space, t, target.data());
      bool reached = false;
      std::size_t valid = 0;
      const VertexId end = planner.addChain(o.vertex, {target}, ctx, &reached, &valid, stop);
      if (reached) return true;
      if (valid == 1 && !last) {
        open.push_back({end, o.next + 1});
        break;
      }
    }
  }
  if (planner.solved()) return true;
  if (stall) {
    const double* here = planner.store().state(far_vertex);
    double rest = fullSpeedTime(space, here, waypoints[far_next].data());
    for (std::size_t k = far_next + 1; k < waypoints.size(); ++k)
      rest += fullSpeedTime(space, waypoints[k - 1].data(), waypoints[k].data());
    stall->spare = t_max - timeOf(space, here) - rest;
    stall->child_state.assign(static_cast<std::size_t>(base_space.storageSize()), 0.0);
    tree.project(child_id, here, stall->child_state.data());
  }
  return false;
}

ChildBranches::ChildBranches(const FibrationTree& tree, int node, const NodeSetup& node_setup, const NodePlanner& child,
                             std::uint64_t seed, std::size_t scan_per_call)
    : tree_(tree), node_(node), goal_(node_setup.goal), lifted_(node_setup.start), child_(child), rng_(seed),
      scan_per_call_(scan_per_call), routes_(tree, tree.node(node).children[0]) {
  const spaces::Space& space = tree.node(node).space;
  std::vector<double> sample(lifted_.size());
  spaces::Rng goal_rng(0x7173);
  // Every route starts at the start and ends in the goal: no wall near either (a wall there,
  // where a section stalled on its own arm pose, say, would bar every route).
  const int child_id = tree.node(node).children[0];
  std::vector<double> child_state(static_cast<std::size_t>(tree.node(child_id).space.storageSize()));
  if (tree.project(child_id, lifted_.data(), child_state.data())) routes_.keepClear(child_state);
  for (int k = 0; k < 16; ++k) {
    goal_->sampleGoal(goal_rng, sample.data());
    goal_time_ = std::max(goal_time_, timeOf(space, sample.data()));
    if (k == 0 && tree.project(child_id, sample.data(), child_state.data())) routes_.keepClear(child_state);
  }
}

void ChildBranches::preferNovelRoutes(const PlannerSettings& settings, const NodePlanner* grandchild, int route_candidates) {
  novelty_settings_ = &settings;
  grandchild_ = grandchild;
  route_candidates_ = std::max(1, route_candidates);
}

std::unique_ptr<PathSnapshot> shortcutForTiming(const NodePlanner& child, std::vector<std::vector<double>> states,
                                                std::uint64_t seed, const scheduler::StopToken* stop) {
  auto path = std::make_unique<PathSnapshot>();
  path->states = std::move(states);
  if (path->states.size() > 2) {
    ShortcutSettings shortcut;  // as published paths (node_planner.cpp): bounded by attempts
    shortcut.time_limit_s = 1e9;
    shortcut.max_failures = 60;
    shortcut.max_attempts = 600;
    shortcut.seed = seed;
    path->states = shortcutPath(child.motion(), std::move(path->states), shortcut, stop).path;
  }
  path->cumulative.push_back(0.0);
  for (std::size_t i = 1; i < path->states.size(); ++i)
    path->cumulative.push_back(path->cumulative.back() +
                               child.space().distance(path->states[i - 1].data(), path->states[i].data()));
  return path;
}

void ChildBranches::noteTried(const PathSnapshot& path) {
  auto route = routes_.route(path.states);
  const std::lock_guard<std::mutex> lock(routes_mutex_);
  routes_.tried(std::move(route));
}

bool ChildBranches::noteStall(const TimeSectionSearch::Stall& stall) {
  if (!route_walls || stall.child_state.empty() || stall.spare < wall_spare) return false;
  const std::lock_guard<std::mutex> lock(routes_mutex_);
  return routes_.wall(stall.child_state, wall_radius);
}

bool ChildBranches::blocked(const std::vector<std::vector<double>>& path, bool of_image) const {
  if (!route_walls) return false;
  const std::lock_guard<std::mutex> lock(routes_mutex_);
  return routes_.clearance(path, of_image) < wall_radius;
}

std::size_t ChildBranches::walls() const {
  const std::lock_guard<std::mutex> lock(routes_mutex_);
  return routes_.wallCount();
}

std::size_t ChildBranches::novel(const std::vector<std::vector<std::vector<double>>>& candidates, bool of_image) const {
  const std::lock_guard<std::mutex> lock(routes_mutex_);
  return mostNovel(routes_, candidates, of_image);
}

std::vector<VertexId> ChildBranches::treePath(VertexId goal_vertex) const {
  std::vector<VertexId> path;
  for (VertexId v = goal_vertex; v != kNoVertex; v = child_.store().parent(v)) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

// A fresh solved tree of the child's only child whose path's route is the most novel of
// `route_candidates_` (each its setup, a new seed, bounded like the fresh child trees).
std::unique_ptr<NodePlanner> ChildBranches::freshGrandchild(collision::CollisionContext& ctx,
                                                            const scheduler::StopToken* stop, std::uint64_t* work) {
  std::vector<std::unique_ptr<NodePlanner>> trees;
  std::vector<std::vector<std::vector<double>>> paths;
  // Route walls: up to three rounds of candidates until one keeps clear of every wall (a TCP
  // tree is small next to the child's tree grown over it).
  const bool walled = route_walls && walls() > 0;
  const int rounds = walled ? 3 : 1;
  std::vector<bool> open;
  for (int c = 0; c < route_candidates_ * rounds; ++c) {
    if (walled && c > 0 && c % route_candidates_ == 0 && std::find(open.begin(), open.end(), true) != open.end()) break;
    NodeSetup setup = grandchild_->setup();
    setup.budget = nullptr;
    setup.max_vertices = fresh_vertices;
    setup.stop_when_solved = true;
    setup.publish_alternatives = false;
    setup.shortcut_seed = rng_.next();
    auto fresh = std::make_unique<NodePlanner>(std::move(setup));
    scheduler::StopToken local(stop);
    spaces::Rng rng(rng_.next());
    ExtendScratch scratch;
    scratch.fit(grandchild_->space().storageSize(), grandchild_->space().storageSize());
    while (!fresh->solved() && !local.stopRequested()) fresh->expand(256, rng, ctx, scratch, local);
    if (work) *work += fresh->iterations();
    if (stop && stop->stopRequested()) return nullptr;
    if (!fresh->solved()) continue;
    paths.push_back(fresh->solution()->states);  // already in the routes' image
    open.push_back(!walled || !blocked(paths.back(), true));
    trees.push_back(std::move(fresh));
  }
  if (trees.empty()) return nullptr;
  if (std::find(open.begin(), open.end(), true) != open.end()) {  // the most novel of those clear of the walls
    std::vector<std::size_t> index;
    std::vector<std::vector<std::vector<double>>> clear;
    for (std::size_t k = 0; k < trees.size(); ++k)
      if (open[k]) {
        index.push_back(k);
        clear.push_back(paths[k]);
      }
    return std::move(trees[index[novel(clear, true)]]);
  }
  return std::move(trees[novel(paths, true)]);
}

// A fresh tree of the child (its setup, a new seed, bounded), grown until it solves; null when
// it does not (or on stop).
std::unique_ptr<PathSnapshot> ChildBranches::freshPath(collision::CollisionContext& ctx, const scheduler::StopToken* stop,
                                                       std::uint64_t* work) {
  const int child_id = tree_.node(node_).children[0];
  // Route novelty: the fresh child is sampled over a fresh grandchild tree of a novel route
  // (the child's own restriction sampling keeps every fresh child near its one grandchild path).
  std::unique_ptr<NodePlanner> grandchild;
  if (novelty_settings_ && grandchild_ && tree_.node(child_id).children.size() == 1)
    grandchild = freshGrandchild(ctx, stop, work);
  NodeSetup setup = child_.setup();
  setup.budget = nullptr;  // a bounded, short-lived tree
  setup.max_vertices = fresh_vertices;
  setup.stop_when_solved = true;
  setup.publish_alternatives = false;
  setup.shortcut_published = true;
  setup.shortcut_seed = rng_.next();
  if (grandchild) {
    setup.work_children = {grandchild.get()};
    if (tree_.hasPartialChild(child_id))
      setup.sampler = std::make_shared<PartialRestrictionSampler>(tree_, child_id, setup.work_children, *novelty_settings_);
    else
      setup.sampler = std::make_shared<RestrictionSampler>(tree_, child_id, setup.work_children, *novelty_settings_);
  }
  NodePlanner fresh(std::move(setup));
  scheduler::StopToken local(stop);  // a full fresh tree stops itself only
  spaces::Rng rng(rng_.next());
  ExtendScratch scratch;
  scratch.fit(child_.space().storageSize(), child_.space().storageSize());
  while (!fresh.solved() && !local.stopRequested()) fresh.expand(256, rng, ctx, scratch, local);
  if (work) *work += fresh.iterations();
  if (fresh.solved()) return std::make_unique<PathSnapshot>(*fresh.solution());
  return nullptr;
}

std::unique_ptr<PathSnapshot> ChildBranches::next(collision::CollisionContext& ctx, const scheduler::StopToken* stop,
                                                  std::uint64_t* work) {
  if (fresh_trees && calls_++ % 2 == 1) {
    if (auto path = freshPath(ctx, stop, work)) return path;
    if (stop && stop->stopRequested()) return nullptr;
  }
  const TreeStore& store = child_.store();
  const std::size_t size = store.size(), end = std::min(size, scanned_ + scan_per_call_);
  const int child_id = tree_.node(node_).children[0];
  for (; scanned_ < end; ++scanned_) {
    tree_.insert(child_id, store.state(static_cast<VertexId>(scanned_)), lifted_.data());
    setTimes(tree_.node(node_).space, goal_time_, lifted_.data());
    if (goal_->satisfied(lifted_.data())) goal_vertices_.push_back(static_cast<VertexId>(scanned_));
  }
  if (goal_vertices_.empty()) return nullptr;
  const auto n = static_cast<std::size_t>(child_.space().storageSize());
  // Route novelty: the most novel of several goal vertices' tree paths (all of them when there
  // are no more than that), else one drawn uniformly.
  // Route walls: four times as many draws, and those that pass near a wall are dropped; when
  // every one does, the child's tree keeps to the walled route and a fresh tree is grown instead.
  const bool walled = route_walls && walls() > 0;
  const std::size_t draws = (novelty_settings_ ? static_cast<std::size_t>(route_candidates_) : 1) * (walled ? 4 : 1);
  const bool all = draws > 1 && goal_vertices_.size() <= draws;
  std::vector<std::vector<std::vector<double>>> candidates;
  for (std::size_t d = 0; d < (all ? goal_vertices_.size() : draws); ++d) {
    std::vector<std::vector<double>> states;
    for (VertexId v : treePath(goal_vertices_[all ? d : rng_.below(goal_vertices_.size())]))
      states.emplace_back(store.state(v), store.state(v) + n);
    candidates.push_back(std::move(states));
  }
  if (walled) {
    std::vector<std::vector<std::vector<double>>> open;
    for (auto& c : candidates)
      if (!blocked(c)) open.push_back(std::move(c));
    if (!open.empty()) candidates = std::move(open);
    else if (fresh_trees) {
      auto path = freshPath(ctx, stop, work);
      if (path || (stop && stop->stopRequested())) return path;
    }
  }
  const std::uint64_t seed = rng_.next();
  return shortcutForTiming(child_, std::move(candidates[candidates.size() > 1 ? novel(candidates) : 0]), seed, stop);
}

TimedSteering::TimedSteering(std::shared_ptr<const Steering> inner, std::shared_ptr<const collision::MotionValidator> motion,
                             double range, double slack)
    : inner_(std::move(inner)), motion_(std::move(motion)), range_(range), slack_(slack) {}

void TimedSteering::steer(const double* from, const double* to, collision::CollisionContext& ctx,
                          std::vector<double>& out) const {
  const spaces::Space& space = motion_->checker().space();
  const auto n = static_cast<std::size_t>(space.storageSize());
  std::vector<double> target(to, to + n);
  if (!inner_) {  // a straight segment of at most `range` (in the configuration, time follows)
    const double d = space.distance(from, to);
    if (d > range_) space.interpolate(from, to, range_ / d, target.data());
  }
  for (int g = 0; g < space.groupCount(); ++g) {
    const int axis = space.timeAxis(g);
    if (axis < 0) continue;
    const double needed = from[axis] + slack_ * space.configDistance(from, target.data(), g) / space.maxVelocity(g);
    target[static_cast<std::size_t>(axis)] = std::min(std::max(target[static_cast<std::size_t>(axis)], needed),
                                                      space.upperBound(axis));
  }
  if (inner_) {
    inner_->steer(from, target.data(), ctx, out);
    return;
  }
  if (motion_->checkMotion(from, target.data(), ctx)) out.insert(out.end(), target.begin(), target.end());
}

}  // namespace fibtree::engine::detail
