#include "task_rrt.hpp"

#include <atomic>
#include <limits>
#include <stdexcept>

#include "node_planner.hpp"
#include "rrt.hpp"
#include "task_steering.hpp"
#include "time_section.hpp"

namespace fibtree::engine::detail {
namespace {

// One arm of the root with the box its TCP samples are drawn in (none: joint-space samples).
struct SampledArm {
  TaskArm arm;
  bool has_box = false;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
};

// Fair mode: every arm's box is its TCP node's (the child sphere's limits). The authors' mode:
// the arm's own tcp_*_limits, and joint space where the file gives none (the Wall's arms).
std::vector<SampledArm> rootArms(const Problem& problem, bool authors) {
  const FibrationTree& tree = problem.tree;
  std::vector<SampledArm> arms;
  for (int i = 1; i < tree.size(); ++i) {
    const auto map = std::dynamic_pointer_cast<const TaskSpaceMap>(tree.node(i).partial);
    if (!map) continue;
    const FibrationNode& arm_node = tree.node(tree.node(i).parent);
    if (arm_node.anchor != 0)
      throw std::invalid_argument("task-rrt: the task-space edge onto " + tree.node(i).name + " lies below another one");
    for (std::size_t a = 0; a < map->arms().size(); ++a) {
      SampledArm s;
      s.arm = {map->arms()[a].kinematics, arm_node.root_axes[static_cast<std::size_t>(map->arms()[a].parent_offset)]};
      const spaces::Space& box = tree.node(i).space;
      for (int k = 0; k < 3; ++k) {
        s.lo[k] = box.lowerBound(static_cast<int>(3 * a) + k);
        s.hi[k] = box.upperBound(static_cast<int>(3 * a) + k);
      }
      s.has_box = true;
      if (authors) {
        s.has_box = false;
        for (const RobotInstance& r : problem.robots)
          if (r.state_offset == s.arm.parent_offset && r.tcp_lower.size() == 3 && r.tcp_upper.size() == 3) {
            s.has_box = true;
            for (int k = 0; k < 3; ++k) {
              s.lo[k] = r.tcp_lower[static_cast<std::size_t>(k)];
              s.hi[k] = r.tcp_upper[static_cast<std::size_t>(k)];
            }
          }
      }
      arms.push_back(s);
    }
  }
  if (arms.empty())
    throw std::invalid_argument("task-rrt plans task-space arms: the scenario has no ProjectionTaskSpace edge");
  return arms;
}

// A uniform root state whose arms are IK lifts of uniform TCP points in their boxes (10 restarts
// each); a failed lift rejects the sample. The lifts poll `interrupt` between restarts: a failed
// lift is thousands of DLS steps, and a stopped solve must not wait for them (under ASan one
// overran a 1 s limit by 0.1 s). Threading: const, counters relaxed; `interrupt` is thread-safe.
class TaskSpaceSampler final : public NodeSampler {
 public:
  TaskSpaceSampler(const spaces::Space& space, std::vector<SampledArm> arms, collision::IkSettings ik,
                   collision::Interrupt interrupt)
      : space_(space), arms_(std::move(arms)), ik_(ik), interrupt_(interrupt) {}
  void sample(spaces::Rng& rng, double* out, double* scratch) const override {
    for (int attempt = 0; attempt < 8 && !interrupt_(); ++attempt)
      if (sampleOrReject(rng, out, scratch)) return;
    space_.sampleUniform(rng, out);
  }
  bool sampleOrReject(spaces::Rng& rng, double* out, double*) const override {
    space_.sampleUniform(rng, out);
    for (const SampledArm& a : arms_) {
      if (!a.has_box) continue;
      const Eigen::Vector3d target(rng.uniform(a.lo[0], a.hi[0]), rng.uniform(a.lo[1], a.hi[1]),
                                   rng.uniform(a.lo[2], a.hi[2]));
      lifts_.fetch_add(1, std::memory_order_relaxed);
      if (!a.arm.kinematics->solve(target, rng, out + a.arm.parent_offset, ik_, nullptr, interrupt_)) {
        failures_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    return true;
  }
  std::uint64_t lifts() const { return lifts_.load(std::memory_order_relaxed); }
  std::uint64_t failures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  const spaces::Space& space_;
  std::vector<SampledArm> arms_;
  collision::IkSettings ik_;
  collision::Interrupt interrupt_;
  mutable std::atomic<std::uint64_t> lifts_{0}, failures_{0};
};

// The authors' RRTtask adds S[1], S[2], ... below the nearest vertex: the first propagated state
// is dropped (and an edge of one state adds nothing).
class DropFirstState final : public Steering {
 public:
  DropFirstState(std::shared_ptr<const Steering> inner, std::size_t state_size)
      : inner_(std::move(inner)), n_(state_size) {}
  void steer(const double* from, const double* to, collision::CollisionContext& ctx,
             std::vector<double>& out) const override {
    const std::size_t before = out.size();
    inner_->steer(from, to, ctx, out);
    const std::size_t added = out.size() - before;
    if (added <= n_) {
      out.resize(before);
      return;
    }
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(before), out.begin() + static_cast<std::ptrdiff_t>(before + n_));
  }

 private:
  std::shared_ptr<const Steering> inner_;
  std::size_t n_;
};

}  // namespace

void runTaskRrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop, Result& result) {
  const bool authors = settings.task_rrt_mode == PlannerSettings::TaskRrtMode::Authors;
  std::vector<SampledArm> arms;
  try {
    arms = rootArms(problem, authors);
  } catch (const std::invalid_argument& e) {  // a problem task-rrt cannot take: the caller's input
    result.status = Status::InvalidInput;
    result.message = e.what();
    return;
  }
  std::vector<TaskArm> task_arms;
  std::vector<double> box_lo, box_hi;
  for (const SampledArm& a : arms) {
    task_arms.push_back(a.arm);
    for (int k = 0; k < 3; ++k) {
      // The propagation's box check: the sampling box, or none for an arm without one.
      box_lo.push_back(a.has_box ? a.lo[k] : -1e9);
      box_hi.push_back(a.has_box ? a.hi[k] : 1e9);
    }
  }
  auto map = std::make_shared<TaskSpaceMap>(task_arms);
  PropagationSettings propagation;
  if (authors) {  // spec A.4.1: no corrector, no line or box re-check, the authors' counters and zip
    propagation.corrector_steps = 0;
    propagation.line_tolerance = std::numeric_limits<double>::infinity();
    propagation.tcp_tolerance = std::numeric_limits<double>::infinity();
    propagation.cumulative_non_improving = true;
    propagation.zip_by_index = true;
    propagation.saturate_limits = false;
    propagation.clamp_target_to_box = false;
  }
  std::shared_ptr<const Steering> steering =
      std::make_shared<TaskSteering>(map, spaces::Space::realVector(box_lo, box_hi), motion, propagation);
  if (authors) steering = std::make_shared<DropFirstState>(steering, static_cast<std::size_t>(problem.space.storageSize()));
  auto sampler = std::make_shared<TaskSpaceSampler>(motion->checker().space(), arms, collision::IkSettings{}, interruptOn(stop));

  NodeSetup setup = rootTreeSetup(problem, settings, resolved, motion);
  setup.sampler = sampler;
  setup.steering = steering;
  setup.nearest_key = map;  // both modes: nearest by the TCPs (the authors' GNAT used their TCP metric)
  // Fair mode on a timed root: the time-scaled extension of spec A.7.6 (as Fibration-RRT's).
  if (!authors && problem.space.isTimed())
    setup.steering = std::make_shared<TimedSteering>(setup.steering, motion, setup.range);
  NodePlanner node(std::move(setup));
  growRootTree(node, problem, settings, stop, result);

  NodeStats stats{problem.tree.node(0).name, problem.space.dof(), node.vertices(), node.iterations(), -1.0};
  stats.lift_attempts = sampler->lifts();
  stats.lift_failures = sampler->failures();
  result.nodes.push_back(stats);
}

}  // namespace fibtree::engine::detail
