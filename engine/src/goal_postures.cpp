#include "goal_postures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "task_steering.hpp"

namespace fibtree::engine::detail {
namespace {

const TaskSteering* taskSteering(const NodePlanner& planner) {
  return dynamic_cast<const TaskSteering*>(planner.setup().steering.get());
}

double armDistance(const double* a, const double* b, std::size_t arm) {
  double d2 = 0.0;
  for (std::size_t k = 3 * arm; k < 3 * arm + 3; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(d2);
}

}  // namespace

bool GoalPostureSchedules::applies(const FibrationTree& tree, int node, const NodePlanner& planner) {
  const auto& ids = tree.node(node).children;
  const TaskSteering* steering = taskSteering(planner);
  if (ids.size() < 2 || !steering || steering->map()->arms().size() != ids.size()) return false;
  for (int c : ids) {
    if (tree.kindBelow(c) != FibrationKind::Partial || tree.node(c).children.size() != 1) return false;
    const auto* map = dynamic_cast<const TaskSpaceMap*>(tree.partialMap(tree.node(c).children[0]));
    if (!map || map->arms().size() != 1) return false;
  }
  return true;
}

bool GoalPostureSchedules::findGoalState(std::vector<double>& goal) {
  const auto& ids = tree.node(node).children;
  const std::size_t n = static_cast<std::size_t>(planner.space().storageSize());
  goal.assign(planner.store().state(0), planner.store().state(0) + n);
  std::vector<double> arm;
  for (int round = 0; round < settings.goal_rounds; ++round) {
    if (stop && stop->stopRequested()) return false;
    bool all = true;
    for (std::size_t k = 0; k < ids.size() && all; ++k) {
      const PartialMap* map = tree.partialMap(tree.node(ids[k]).children[0]);
      arm = children[k]->setup().start;
      bool found = false;
      for (int t = 0; t < settings.arm_lift_tries && !found; ++t)
        found = map->lift(targets[k].data(), rng, arm.data()) && children[k]->motion().checker().isValid(arm.data(), ctx);
      if (found) tree.insert(ids[k], arm.data(), goal.data());
      all = found;
    }
    if (all && planner.motion().checker().isValid(goal.data(), ctx)) return true;
  }
  return false;
}

// The schedules move the arms past each other within centimetres, and the Wall plans without a
// safety margin (its start and goal lie within it), so a segment checked at the planner's
// resolution can graze between its checked states: seed 4's path failed the 10x re-check (robot 0
// hits robot 1 at 0.56 of a segment). Schedule segments are checked 10x finer, as checkPath does.
bool GoalPostureSchedules::clearAtTenTimesTheResolution(const double* a, const double* b) const {
  const collision::MotionValidator& motion = planner.motion();
  const int steps = 10 * motion.segmentCount(a, b, ctx);
  std::vector<double> q(static_cast<std::size_t>(planner.space().storageSize()));
  for (int i = 1; i <= steps; ++i) {
    planner.space().interpolate(a, b, static_cast<double>(i) / steps, q.data());
    if (!motion.checker().isValid(q.data(), ctx)) return false;
  }
  return true;
}

bool GoalPostureSchedules::follow(const std::vector<double>& goal, const std::vector<Phase>& phases) {
  const TaskSteering* base = taskSteering(planner);
  PropagationSettings propagation = base->settings();
  propagation.steer_tool_axis = true;  // the tool axis turns towards the goal posture's
  const auto steering = base->withSettings(propagation);
  const TaskSpaceMap& map = *base->map();
  const auto& arms = map.arms();
  const std::size_t n = static_cast<std::size_t>(planner.space().storageSize());
  const std::size_t m = static_cast<std::size_t>(map.childSize());
  std::vector<double> from_tcp(m), waypoint(m), reached_tcp(m), target(n), chain;
  VertexId at = 0;
  for (const Phase& phase : phases) {
    const std::vector<int>& moving = phase.arms;
    if (!map.project(planner.store().state(at), from_tcp.data())) return false;
    double length = 0.0;
    for (int a : moving) length += armDistance(from_tcp.data(), phase.tcp.data(), static_cast<std::size_t>(a));
    const int pieces = static_cast<int>(std::ceil(length / settings.waypoint_spacing));
    for (int p = 1; p <= pieces; ++p) {
      if (stop && stop->stopRequested()) return false;
      const double s = static_cast<double>(p) / pieces;
      waypoint = from_tcp;
      for (int a : moving)
        for (std::size_t k = 3 * static_cast<std::size_t>(a); k < 3 * static_cast<std::size_t>(a) + 3; ++k)
          waypoint[k] = from_tcp[k] + s * (phase.tcp[k] - from_tcp[k]);
      bool advanced = false;
      for (int attempt = 0; attempt < settings.attempts_per_waypoint && !advanced; ++attempt) {
        const double* current = planner.store().state(at);
        std::copy(current, current + n, target.begin());  // held arms keep their joints
        bool lifted = true;
        for (int a : moving) {
          const TaskArm& arm = arms[static_cast<std::size_t>(a)];
          const int coordinates = arm.kinematics->coordinates();
          double* q = target.data() + arm.parent_offset;
          // Seed posture: the goal's, the current one (the nearest solution), halfway between, then
          // random blends of the two perturbed.
          const double blend = attempt == 0 ? 1.0 : attempt == 1 ? 0.0 : attempt == 2 ? 0.5 : rng.uniform01();
          const double* g = goal.data() + arm.parent_offset;
          for (int i = 0; i < coordinates; ++i) q[i] += blend * (g[i] - q[i]);
          if (attempt >= 3) {
            for (int i = 0; i < coordinates; ++i) q[i] += settings.perturbation * (2.0 * rng.uniform01() - 1.0);
            arm.kinematics->space().enforceBounds(q);
          }
          const std::size_t c = 3 * static_cast<std::size_t>(a);
          lifted = lifted && arm.kinematics->solveFrom(Eigen::Vector3d(waypoint[c], waypoint[c + 1], waypoint[c + 2]), q, map.ik());
        }
        if (!lifted) continue;
        // The propagation ends near the target's posture: a target in collision is not worth it.
        if (!planner.motion().checker().isValid(target.data(), ctx)) continue;
        chain.clear();
        steering->steer(current, target.data(), ctx, chain);
        if (chain.empty()) continue;
        std::vector<std::vector<double>> states;
        const double* previous = current;
        for (std::size_t k = 0; k * n < chain.size(); ++k) {
          const double* q = chain.data() + k * n;
          if (!clearAtTenTimesTheResolution(previous, q)) break;
          states.emplace_back(q, q + n);
          previous = states.back().data();
        }
        if (states.empty()) continue;
        bool reached = false;
        const VertexId last = planner.addChain(at, states, ctx, &reached, nullptr, stop);
        if (reached) return true;
        if (last == at || last == kNoVertex || !map.project(planner.store().state(last), reached_tcp.data())) continue;
        double off = 0.0;
        for (int a : moving) off += armDistance(reached_tcp.data(), waypoint.data(), static_cast<std::size_t>(a));
        if (off > settings.accuracy) continue;
        at = last;
        advanced = true;
      }
      if (!advanced) return false;
    }
  }
  return planner.solved();
}

bool GoalPostureSchedules::attempt(bool* free_goal) {
  if (free_goal) *free_goal = false;
  if (planner.solved()) return true;
  std::vector<double> goal;
  if (!findGoalState(goal)) return false;
  if (free_goal) *free_goal = true;
  const TaskSpaceMap& map = *taskSteering(planner)->map();
  std::vector<double> goal_tcp(static_cast<std::size_t>(map.childSize())), start_tcp(goal_tcp.size());
  if (!map.project(goal.data(), goal_tcp.data()) || !map.project(planner.store().state(0), start_tcp.data())) return false;
  const int arms = static_cast<int>(children.size());
  std::vector<int> order(static_cast<std::size_t>(arms));
  std::iota(order.begin(), order.end(), 0);
  // One arm at a time in every order (up to max_orders), then all together.
  for (int tried = 0; tried < settings.max_orders; ++tried) {
    std::vector<Phase> phases;
    for (int a : order) phases.push_back({{a}, goal_tcp});
    if (follow(goal, phases)) return true;
    if (stop && stop->stopRequested()) return false;
    if (!std::next_permutation(order.begin(), order.end())) break;
  }
  if (follow(goal, {{order, goal_tcp}})) return true;
  // Detours: the first arm of a random order steps aside to a via point (each coordinate within
  // via_radius of its start TCP, in the box; coordinates of a box thinner than that are kept),
  // the others go to their goals in order, then the first one goes to its own.
  const spaces::Space& boxes = taskSteering(planner)->boxes();
  for (int d = 0; d < settings.detours; ++d) {
    if (stop && stop->stopRequested()) return false;
    for (int i = arms - 1; i > 0; --i) std::swap(order[static_cast<std::size_t>(i)], order[rng.below(static_cast<std::uint64_t>(i) + 1)]);
    const int first = order[0];
    std::vector<double> via = start_tcp;
    for (int k = 3 * first; k < 3 * first + 3; ++k) {
      const double lo = boxes.lowerBound(k), hi = boxes.upperBound(k);
      if (hi - lo < 2.0 * settings.via_radius) continue;
      via[static_cast<std::size_t>(k)] = std::clamp(start_tcp[static_cast<std::size_t>(k)] + settings.via_radius * (2.0 * rng.uniform01() - 1.0), lo, hi);
    }
    std::vector<Phase> phases{{{first}, via}};
    for (int i = 1; i < arms; ++i) phases.push_back({{order[static_cast<std::size_t>(i)]}, goal_tcp});
    phases.push_back({{first}, goal_tcp});
    if (follow(goal, phases)) return true;
  }
  return false;
}

}  // namespace fibtree::engine::detail
