#include "ompl_bridge.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "fibtree/engine/ompl_bridge.hpp"
#include "outcome.hpp"
#include "fibtree/spaces/rng.hpp"

namespace fibtree::engine {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Stream labels for spaces::streamSeed, apart from the ones planner.cpp uses (0 and node id + 1).
constexpr std::uint64_t kSamplerStream = 0x6f6d706c5341ULL;  // "omplSA"
constexpr std::uint64_t kPlannerStream = 0x6f6d706c504cULL;  // "omplPL"

using Values = ob::RealVectorStateSpace::StateType;
const double* values(const ob::State* s) { return s->as<Values>()->values; }
double* values(ob::State* s) { return s->as<Values>()->values; }

// What the sampler, goal, checker and validator of one SpaceInformation share: the seed, the
// counters a Result reports and the per-thread collision contexts.
// Threading: every member may be used concurrently; sums are exact once no check is running.
struct Bridge {
  explicit Bridge(std::uint64_t s) : seed(s) {}

  collision::CollisionContext& context() { return contexts.local(); }
  std::uint64_t stateChecks() const {
    std::uint64_t n = 0;
    for (const auto& c : contexts) n += c.state_checks;
    return n;
  }

  const std::uint64_t seed;
  std::atomic<std::uint64_t> samplers_made{0};
  std::atomic<std::uint64_t> uniform_samples{0};
  std::atomic<std::uint64_t> goal_samples{0};
  tbb::enumerable_thread_specific<collision::CollisionContext> contexts;
};

// Draws through fibtree's Space with a private fibtree stream, counting uniform draws.
// Threading: one sampler per thread (OMPL's rule for samplers).
class Sampler final : public ob::StateSampler {
 public:
  Sampler(const ob::StateSpace* owner, const spaces::Space& space, std::shared_ptr<Bridge> bridge)
      : ob::StateSampler(owner),
        space_(space),
        bridge_(std::move(bridge)),
        fibtree_rng_(spaces::streamSeed(bridge_->seed, kSamplerStream, bridge_->samplers_made.fetch_add(1))) {}

  void sampleUniform(ob::State* state) override {
    bridge_->uniform_samples.fetch_add(1, std::memory_order_relaxed);
    space_.sampleUniform(fibtree_rng_, values(state));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    space_.sampleUniformNear(fibtree_rng_, values(near), distance, values(state));
  }
  // fibtree has no Gaussian sampler: step along the geodesic towards a uniform state by a
  // |N(0, stdDev)| distance, which works for every component kind (rotations included).
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    double* out = values(state);
    space_.sampleUniform(fibtree_rng_, out);
    const double d = space_.distance(values(mean), out);
    const double step = std::abs(fibtree_rng_.gaussian()) * stdDev;
    space_.interpolate(values(mean), out, d > step ? step / d : 1.0, out);
    space_.enforceBounds(out);
  }

 private:
  const spaces::Space& space_;
  std::shared_ptr<Bridge> bridge_;
  spaces::Rng fibtree_rng_;
};

// OMPL's real-vector storage with fibtree's geometry on top, so OMPL never sees raw coordinates
// as Euclidean (angles wrap, quaternions interpolate on the sphere, the metric may be L-infinity).
// Threading: immutable after construction, like every OMPL state space; safe from any thread.
class FibtreeStateSpace final : public ob::RealVectorStateSpace {
 public:
  FibtreeStateSpace(spaces::Space space, std::shared_ptr<Bridge> bridge)
      : ob::RealVectorStateSpace(static_cast<unsigned>(space.storageSize())),
        space_(std::move(space)),
        bridge_(std::move(bridge)) {
    setName("fibtree" + getName());
    // Only so that OMPL's setup() and tools that read bounds (projections) are satisfied; bounds
    // checks themselves go through fibtree.
    ob::RealVectorBounds bounds(dimension_);
    for (int i = 0; i < space_.storageSize(); ++i) {
      bounds.low[i] = space_.lowerBound(i);
      bounds.high[i] = space_.upperBound(i);
    }
    setBounds(bounds);
  }

  const spaces::Space& fibtreeSpace() const { return space_; }

  double distance(const ob::State* a, const ob::State* b) const override {
    return space_.distance(values(a), values(b));
  }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    space_.interpolate(values(from), values(to), t, values(state));
  }
  void enforceBounds(ob::State* state) const override { space_.enforceBounds(values(state)); }
  bool satisfiesBounds(const ob::State* state) const override { return space_.satisfiesBounds(values(state)); }
  double getMaximumExtent() const override { return space_.maxExtent(); }
  // By the metric, so that q and -q (one rotation) are equal, as fibtree treats them.
  bool equalStates(const ob::State* a, const ob::State* b) const override {
    return distance(a, b) <= std::numeric_limits<double>::epsilon();
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<Sampler>(this, space_, bridge_);
  }

 private:
  spaces::Space space_;
  std::shared_ptr<Bridge> bridge_;
};

// fibtree's ValidityChecker with the calling thread's context. Threading: safe from any thread.
class ValidityChecker final : public ob::StateValidityChecker {
 public:
  ValidityChecker(ob::SpaceInformation* si, std::shared_ptr<const collision::MotionValidator> motion,
                  std::shared_ptr<Bridge> bridge)
      : ob::StateValidityChecker(si), motion_(std::move(motion)), bridge_(std::move(bridge)) {}

  bool isValid(const ob::State* state) const override {
    return motion_->checker().isValid(values(state), bridge_->context());
  }

 private:
  std::shared_ptr<const collision::MotionValidator> motion_;  // owns the checker
  std::shared_ptr<Bridge> bridge_;
};

// fibtree's MotionValidator with the calling thread's context. Threading: safe from any thread
// (OMPL's plain valid/invalid counters are bumped atomically).
class MotionValidator final : public ob::MotionValidator {
 public:
  MotionValidator(ob::SpaceInformation* si, std::shared_ptr<const collision::MotionValidator> motion,
                  std::shared_ptr<Bridge> bridge)
      : ob::MotionValidator(si), motion_(std::move(motion)), bridge_(std::move(bridge)) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return count(motion_->checkMotion(values(a), values(b), bridge_->context()));
  }

  // Same cut as fibtree's checkMotion, but walked in order from `a` so that the last valid
  // fraction is known (fibtree checks in bisection order, which finds collisions sooner).
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    collision::CollisionContext& ctx = bridge_->context();
    const spaces::Space& space = motion_->checker().space();
    const int n = std::max(1, motion_->segmentCount(values(a), values(b), ctx));
    std::vector<double> probe(static_cast<std::size_t>(space.storageSize()));
    for (int i = 1; i <= n; ++i) {
      space.interpolate(values(a), values(b), static_cast<double>(i) / n, probe.data());
      if (!motion_->checker().isValid(probe.data(), ctx)) {
        last_valid.second = static_cast<double>(i - 1) / n;
        if (last_valid.first) space.interpolate(values(a), values(b), last_valid.second, values(last_valid.first));
        return count(false);
      }
    }
    return count(true);
  }

 private:
  bool count(bool valid) const {
    std::atomic_ref<unsigned>(valid ? valid_ : invalid_).fetch_add(1, std::memory_order_relaxed);
    return valid;
  }

  std::shared_ptr<const collision::MotionValidator> motion_;
  std::shared_ptr<Bridge> bridge_;
};

// The goal ball of fibtree's problem; sampling it yields the goal state itself.
// Threading: safe from any thread.
class Goal final : public ob::GoalSampleableRegion {
 public:
  Goal(const ob::SpaceInformationPtr& si, std::vector<double> goal, double threshold, std::shared_ptr<Bridge> bridge)
      : ob::GoalSampleableRegion(si),
        space_(si->getStateSpace()->as<FibtreeStateSpace>()->fibtreeSpace()),
        goal_(std::move(goal)),
        bridge_(std::move(bridge)) {
    // OMPL accepts a state only when its distance is below the threshold; epsilon is how
    // OMPL's own GoalState expresses "exactly the goal".
    setThreshold(threshold > 0.0 ? threshold : std::numeric_limits<double>::epsilon());
  }

  double distanceGoal(const ob::State* state) const override { return space_.distance(values(state), goal_.data()); }
  void sampleGoal(ob::State* state) const override {
    bridge_->goal_samples.fetch_add(1, std::memory_order_relaxed);
    std::copy(goal_.begin(), goal_.end(), values(state));
  }
  unsigned int maxSampleCount() const override { return 1; }

 private:
  const spaces::Space& space_;  // lives in the state space, which si_ keeps alive
  std::vector<double> goal_;
  std::shared_ptr<Bridge> bridge_;
};

// RRT whose goal-bias coin is seeded from the solve seed (OMPL seeds it from its global
// generator) and whose tree size is readable while it runs. Threading: as og::RRT.
class SeededRrt final : public og::RRT {
 public:
  SeededRrt(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::RRT(si) {
    rng_.setLocalSeed(static_cast<std::uint32_t>(spaces::streamSeed(seed, kPlannerStream)));
  }
  std::size_t vertexCount() const { return nn_ ? nn_->size() : 0; }
};

std::pair<ob::SpaceInformationPtr, std::shared_ptr<Bridge>> build(
    const Problem& problem, std::shared_ptr<const collision::MotionValidator> motion, std::uint64_t seed) {
  if (!motion) throw std::invalid_argument("ompl bridge: no motion validator");
  if (motion->checker().space().storageSize() != problem.space.storageSize())
    throw std::invalid_argument("ompl bridge: the motion validator checks a different space than the problem's");
  auto bridge = std::make_shared<Bridge>(seed);
  auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<FibtreeStateSpace>(problem.space, bridge));
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si.get(), motion, bridge));
  si->setMotionValidator(std::make_shared<MotionValidator>(si.get(), motion, bridge));
  // Only OMPL tools that count segments themselves (e.g. PathGeometric::interpolate) read this.
  si->setStateValidityCheckingResolution(motion->resolutionFraction());
  si->setup();
  return {std::move(si), std::move(bridge)};
}

std::vector<std::vector<double>> toPath(const ob::PathPtr& path, int state_size) {
  std::vector<std::vector<double>> out;
  const auto* geometric = dynamic_cast<const og::PathGeometric*>(path.get());
  if (!geometric) return out;
  out.reserve(geometric->getStateCount());
  // getStates() has no const overload in OMPL 1.5; getState(i) does.
  for (unsigned i = 0; i < geometric->getStateCount(); ++i) {
    const double* q = values(geometric->getState(i));
    out.emplace_back(q, q + state_size);
  }
  return out;
}


}  // namespace

ob::SpaceInformationPtr makeOmplSpaceInformation(const Problem& problem,
                                                 std::shared_ptr<const collision::MotionValidator> motion,
                                                 std::uint64_t seed) {
  return build(problem, std::move(motion), seed).first;
}

namespace detail {

void solveWithOmplRrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                      std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop,
                      Result& result) {
  // OMPL logs every solve at INFO level; warnings and errors still get through. Global, so once.
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });

  const spaces::Space& space = problem.space;
  const int n = space.storageSize();
  try {
    auto [si, bridge] = build(problem, std::move(motion), settings.seed);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::State* start = si->allocState();
    std::copy(problem.start.begin(), problem.start.end(), values(start));
    pdef->addStartState(start);  // copies
    si->freeState(start);
    pdef->setGoal(std::make_shared<Goal>(si, problem.goal, problem.goal_threshold, bridge));

    // ompl-prrt: OMPL's pRRT with `threads` std::threads on one shared, mutex-guarded tree, the
    // reference a user would pick today for a parallel RRT.
    const bool parallel = settings.planner == PlannerKind::OmplPrrt;
    ob::PlannerPtr planner;
    const SeededRrt* rrt = nullptr;
    if (parallel) {
      auto p = std::make_shared<og::pRRT>(si);
      p->setRange(resolved.range);
      p->setGoalBias(resolved.goal_bias);
      p->setThreadCount(static_cast<unsigned>(settings.threads));
      planner = p;
    } else {
      auto p = std::make_shared<SeededRrt>(si, settings.seed);
      p->setRange(resolved.range);
      p->setGoalBias(resolved.goal_bias);
      rrt = p.get();
      planner = p;
    }
    planner->setProblemDefinition(pdef);
    planner->setup();

    // OMPL's tree per vertex (estimate): the state's values and wrapper, the motion record, the
    // nearest-neighbour structure's entry.
    const std::size_t bytes_per_vertex = 8 * static_cast<std::size_t>(n) + 96;
    const double memory_limit = settings.max_memory_mb ? *settings.max_memory_mb * (1 << 20) : HUGE_VAL;
    // A plain callback, polled once per iteration: OMPL's timed conditions start a timer thread.
    const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition([&] {
      if (rrt && rrt->vertexCount() >= settings.max_vertices) stop.requestStop(scheduler::StopReason::VertexLimit);
      if (rrt && static_cast<double>((rrt->vertexCount() + 1) * bytes_per_vertex) > memory_limit)
        stop.requestStop(scheduler::StopReason::MemoryLimit);
      return stop.stopRequested();
    }));

    result.iterations = bridge->uniform_samples.load() + bridge->goal_samples.load();
    if (rrt) {
      result.vertices = rrt->vertexCount();
      result.tree_bytes = result.vertices * bytes_per_vertex;
    } else {
      ob::PlannerData data(si);
      planner->getPlannerData(data);
      result.vertices = data.numVertices();
    }
    result.collision_checks = bridge->stateChecks();

    if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL ||
        status == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE || status == ob::PlannerStatus::CRASH) {
      result.status = Status::InvalidInput;
      result.message = std::string("OMPL RRT: ") + status.asString();
      return;
    }
    if (pdef->hasExactSolution()) {
      result.status = Status::Exact;
      result.path = toPath(pdef->getSolutionPath(), n);
      result.goal_distance = result.path.empty() ? 0.0 : space.distance(result.path.back().data(), problem.goal.data());
      return;
    }
    // RRT's approximate path never ends at the start, so the start is compared separately.
    std::vector<std::vector<double>> path;
    if (pdef->hasApproximateSolution()) path = toPath(pdef->getSolutionPath(), n);
    const double start_distance = space.distance(problem.start.data(), problem.goal.data());
    const double path_distance = path.empty() ? start_distance : space.distance(path.back().data(), problem.goal.data());
    finishUnsolved(stop.reason(), std::move(path), path_distance, start_distance, result);
  } catch (const ompl::Exception& e) {  // OMPL refusing the problem; anything else is a bug (solve())
    result.status = Status::InvalidInput;
    result.message = std::string("OMPL RRT: ") + e.what();
  }
}

}  // namespace detail
}  // namespace fibtree::engine
