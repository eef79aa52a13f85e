#include "ompl_bridge.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <deque>
#include <atomic>
#include <functional>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/quotientspace/QRRT.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "fibration_rrt.hpp"
#include "fibtree/engine/ompl_bridge.hpp"
#include "fibtree/spaces/rng.hpp"
#include "node_planner.hpp"
#include "outcome.hpp"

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
  Bridge(std::uint64_t s, const scheduler::StopToken* stop_token) : seed(s), stop(stop_token) {}

  // A context made for a solve polls its stop token, so that a long motion check ends with it.
  collision::CollisionContext& context() {
    bool exists = false;
    collision::CollisionContext& ctx = contexts.local(exists);
    if (!exists && stop) ctx.interrupt = interruptOn(*stop);
    return ctx;
  }
  std::uint64_t stateChecks() const {
    std::uint64_t n = 0;
    for (const auto& c : contexts) n += c.state_checks;
    return n;
  }

  bool stopped() const { return stop && stop->stopRequested(); }

  const std::uint64_t seed;
  const scheduler::StopToken* const stop;  ///< null: checks are never interrupted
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

  // A stopped solve checks nothing more (a motion shorter than the interrupt's stride never polls it).
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    if (bridge_->stopped()) return count(false);
    return count(motion_->checkMotion(values(a), values(b), bridge_->context()));
  }

  // Same cut as fibtree's checkMotion, but walked in order from `a` so that the last valid
  // fraction is known (fibtree checks in bisection order, which finds collisions sooner).
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    if (bridge_->stopped()) {
      last_valid.second = 0.0;
      if (last_valid.first) si_->copyState(last_valid.first, a);
      return count(false);
    }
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

// An OMPL tree planner (RRT, EST, LBT-RRT) whose coin flips are seeded from the solve seed (OMPL
// seeds them from its global generator) and whose tree size is readable while it runs.
// Threading: as the planner it wraps.
template <class Planner>
class Seeded final : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint64_t seed) : Planner(si) {
    this->rng_.setLocalSeed(static_cast<std::uint32_t>(spaces::streamSeed(seed, kPlannerStream)));
  }
  std::size_t vertexCount() const { return this->nn_ ? this->nn_->size() : 0; }
};

// A nearest-neighbour structure whose range and k-nearest queries come back empty once `stop` has
// tripped: FMT* runs a whole expansion (a radius query per near sample, O(n^2) distances; seconds
// with Reeds-Shepp metrics) without looking at its termination condition, and this ends it in
// cheap steps. Nothing found after the stop is reported. Threading: as the wrapped structure.
template <class T>
class StoppableNearest final : public ompl::NearestNeighbors<T> {
 public:
  StoppableNearest(std::shared_ptr<ompl::NearestNeighbors<T>> inner, const scheduler::StopToken* stop)
      : inner_(std::move(inner)), stop_(stop) {}
  void setDistanceFunction(const typename ompl::NearestNeighbors<T>::DistanceFunction& f) override {
    ompl::NearestNeighbors<T>::setDistanceFunction(f);
    inner_->setDistanceFunction(f);
  }
  bool reportsSortedResults() const override { return inner_->reportsSortedResults(); }
  void clear() override { inner_->clear(); }
  void add(const T& data) override { inner_->add(data); }
  void add(const std::vector<T>& data) override { inner_->add(data); }
  bool remove(const T& data) override { return inner_->remove(data); }
  T nearest(const T& data) const override { return inner_->nearest(data); }
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    if (stopped()) return nbh.clear();
    inner_->nearestK(data, k, nbh);
  }
  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    if (stopped()) return nbh.clear();
    inner_->nearestR(data, radius, nbh);
  }
  std::size_t size() const override { return inner_->size(); }
  void list(std::vector<T>& data) const override { inner_->list(data); }

 private:
  bool stopped() const { return stop_ && stop_->stopRequested(); }
  std::shared_ptr<ompl::NearestNeighbors<T>> inner_;
  const scheduler::StopToken* stop_;
};

// Path length whose costs are 0 once `stop` has tripped: FMT* prices every cached neighbour of
// every near sample in an expansion, which it never interrupts. The deadline is read every 64
// calls per thread (a clock read per call would cost as much as a cheap distance).
class StoppableLength final : public ob::PathLengthOptimizationObjective {
 public:
  StoppableLength(const ob::SpaceInformationPtr& si, const scheduler::StopToken* stop)
      : ob::PathLengthOptimizationObjective(si), stop_(stop) {}
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return stopped() ? identityCost() : ob::PathLengthOptimizationObjective::motionCost(a, b);
  }
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override {
    return stopped() ? identityCost() : ob::PathLengthOptimizationObjective::motionCostHeuristic(a, b);
  }

 private:
  bool stopped() const {
    thread_local unsigned calls = 0;
    if (++calls % 64 == 0) return stop_->stopRequested();
    return stop_->reason() != scheduler::StopReason::None;
  }
  const scheduler::StopToken* stop_;
};

// FMT* that ends within milliseconds of a stop: its neighbour queries come back empty and its
// costs are 0 once the stop has tripped. Its neighbours come from a linear scan (exact, as OMPL's
// default GNAT; at FMT's radii in 4-96 dimensions GNAT scans nearly everything too), which stays
// consistent whatever the costs after the stop. Threading: as og::FMT.
class StoppableFmt final : public og::FMT {
 public:
  StoppableFmt(const ob::SpaceInformationPtr& si, const scheduler::StopToken* stop) : og::FMT(si) {
    nn_ = std::make_shared<StoppableNearest<Motion*>>(std::make_shared<ompl::NearestNeighborsLinear<Motion*>>(), stop);
  }
  std::size_t vertexCount() const { return nn_ ? nn_->size() : 0; }
};

std::pair<ob::SpaceInformationPtr, std::shared_ptr<Bridge>> build(
    const spaces::Space& space, std::shared_ptr<const collision::MotionValidator> motion, std::uint64_t seed,
    const scheduler::StopToken* stop = nullptr) {
  if (!motion) throw std::invalid_argument("ompl bridge: no motion validator");
  if (motion->checker().space().storageSize() != space.storageSize())
    throw std::invalid_argument("ompl bridge: the motion validator checks a different space than the problem's");
  auto bridge = std::make_shared<Bridge>(seed, stop);
  auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<FibtreeStateSpace>(space, bridge));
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
  return build(problem.space, std::move(motion), seed).first;
}

namespace detail {

namespace {

// OMPL logs every solve at INFO level; warnings and errors still get through. Global, so once.
void quietOmpl() {
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

constexpr std::uint64_t kLevelStream = 0x6f6d706c4c56ULL;  // "omplLV": one bridge seed per QRRT level

// For messages: the planner as OMPL names it, with the version where it matters.
const char* omplLabel(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::OmplPrrt: return "OMPL pRRT";
    case PlannerKind::OmplEst: return "OMPL EST";
    case PlannerKind::OmplFmt: return "OMPL FMT*";
    case PlannerKind::OmplLbtrrt: return "OMPL LBT-RRT";
    case PlannerKind::OmplQrrt: return "OMPL 1.5.2 QRRT (2020)";
    default: return "OMPL RRT";
  }
}

// The chain 1.5.2's QRRT can plan over, leaf first: every level must be the first storage
// coordinates of its parent, in order (QuotientSpace infers the projection R^n -> R^m as "keep the
// first m"), and the fiber it samples as independent reals must hold no quaternion.
std::vector<int> qrrtChain(const FibrationTree& tree) {
  std::vector<int> chain{0};
  while (!tree.isLeaf(chain.back())) {
    const FibrationNode& node = tree.node(chain.back());
    if (node.children.size() != 1)
      throw std::invalid_argument("ompl-qrrt: node '" + node.name +
                                  "' has several children; OMPL 1.5.2's QRRT plans over a chain (a prioritization tree)");
    const int child = node.children[0];
    const std::vector<int>& axes = tree.childAxesInParent(child);
    for (std::size_t i = 0; i < axes.size(); ++i)
      if (axes[i] != static_cast<int>(i))
        throw std::invalid_argument("ompl-qrrt: node '" + tree.node(child).name + "' is not the first " +
                                    std::to_string(axes.size()) + " coordinates of '" + node.name +
                                    "', the only projection OMPL 1.5.2's QRRT can express between real-vector levels");
    for (const spaces::Component& c : node.space.components())
      if (c.kind == spaces::ComponentKind::SO3 && c.offset >= static_cast<int>(axes.size()))
        throw std::invalid_argument("ompl-qrrt: the fiber of '" + node.name +
                                    "' holds a 3-D rotation, which OMPL 1.5.2's QRRT would sample as four independent reals");
    chain.push_back(child);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Serializes building 1.5.2's QRRT: QuotientSpace numbers its levels from a static counter that
// its constructor resets, so two constructions at once race.
std::mutex& qrrtConstructionMutex() {
  static std::mutex m;
  return m;
}

ob::State* makeState(const ob::SpaceInformationPtr& si, const std::vector<double>& q) {
  ob::State* s = si->allocState();
  std::copy(q.begin(), q.end(), values(s));
  return s;
}

}  // namespace

void solveWithOmpl(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
                   std::shared_ptr<const collision::MotionValidator> motion, scheduler::StopToken& stop,
                   Result& result) {
  const double range = resolved.range, goal_bias = resolved.goal_bias;
  quietOmpl();
  const PlannerKind kind = settings.planner;
  const std::string label = omplLabel(kind);
  const spaces::Space& space = problem.space;
  const int n = space.storageSize();
  try {
    if (settings.max_memory_mb && (kind == PlannerKind::OmplFmt || kind == PlannerKind::OmplQrrt))
      throw std::invalid_argument(std::string("max_memory_mb is not supported by ") + toString(kind) +
                                  " (its graph size is not observable while it runs)");
    auto [si, bridge] = build(space, motion, settings.seed, &stop);
    std::vector<std::shared_ptr<Bridge>> bridges{bridge};
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::State* start = makeState(si, problem.start);
    pdef->addStartState(start);  // copies
    si->freeState(start);

    ob::PlannerPtr planner;
    std::function<std::size_t()> vertex_count;  // set where the tree size is observable while it runs
    std::function<bool()> first_solution;       // set where the planner would run on past it
    std::vector<ob::SpaceInformationPtr> levels;  // ompl-qrrt: leaf first, root last
    switch (kind) {
      case PlannerKind::OmplPrrt: {
        // OMPL's pRRT with `threads` std::threads on one shared, mutex-guarded tree, the reference
        // a user would pick today for a parallel RRT.
        auto p = std::make_shared<og::pRRT>(si);
        p->setRange(range);
        p->setGoalBias(goal_bias);
        p->setThreadCount(static_cast<unsigned>(settings.threads));
        planner = p;
        break;
      }
      case PlannerKind::OmplEst: {
        auto p = std::make_shared<Seeded<og::EST>>(si, settings.seed);
        p->setRange(range);
        p->setGoalBias(goal_bias);
        vertex_count = [q = p.get()] { return q->vertexCount(); };
        planner = p;
        break;
      }
      case PlannerKind::OmplFmt: {
        // Radius mode: the default k = (2 * 1.1)^d (e / d) ln n is stored in an unsigned int and
        // overflows from d = 32; the radius is computed in double.
        auto p = std::make_shared<StoppableFmt>(si, &stop);
        p->setNearestK(false);
        vertex_count = [q = p.get()] { return q->vertexCount(); };
        planner = p;
        break;
      }
      case PlannerKind::OmplLbtrrt: {
        // 1.5.2's LBT-RRT loops until its termination condition and only then adds its path:
        // ending the condition at the first finite cost returns the first solution.
        auto p = std::make_shared<Seeded<og::LBTRRT>>(si, settings.seed);
        p->setRange(range);
        p->setGoalBias(goal_bias);
        vertex_count = [q = p.get()] { return q->vertexCount(); };
        first_solution = [q = p.get()] { return std::isfinite(std::stod(q->getBestCost())); };
        planner = p;
        break;
      }
      case PlannerKind::OmplQrrt: {
        const FibrationTree tree = buildTree(
            problem, settings.tree == TreeChoice::Scenario && problem.tree.size() <= 1 ? TreeChoice::Prioritization
                                                                                       : settings.tree);
        const std::vector<int> chain = qrrtChain(tree);
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
          const FibrationNode& node = tree.node(chain[k]);
          auto level_motion = std::make_shared<collision::MotionValidator>(nodeChecker(problem, node, settings, resolved.margin_scale),
                                                                           settings.motion_resolution_fraction);
          auto [level_si, level_bridge] =
              build(node.space, level_motion, spaces::streamSeed(settings.seed, kLevelStream, k), &stop);
          levels.push_back(level_si);
          bridges.push_back(level_bridge);
        }
        levels.push_back(si);
        std::lock_guard lock(qrrtConstructionMutex());
        auto p = std::make_shared<og::QRRT>(levels);
        p->setName("ompl-qrrt");
        planner = p;
        break;
      }
      default: {
        auto p = std::make_shared<Seeded<og::RRT>>(si, settings.seed);
        p->setRange(range);
        p->setGoalBias(goal_bias);
        vertex_count = [q = p.get()] { return q->vertexCount(); };
        planner = p;
        break;
      }
    }
    if (kind == PlannerKind::OmplQrrt) {
      // QRRT dereferences its goal as a GoalState (nothing else) and projects it down its levels.
      ob::State* goal = makeState(si, problem.goal);
      pdef->setGoalState(goal, problem.goal_threshold > 0.0 ? problem.goal_threshold
                                                            : std::numeric_limits<double>::epsilon());
      si->freeState(goal);
    } else {
      pdef->setGoal(std::make_shared<Goal>(si, problem.goal, problem.goal_threshold, bridge));
    }
    if (kind == PlannerKind::OmplFmt) pdef->setOptimizationObjective(std::make_shared<StoppableLength>(si, &stop));
    planner->setProblemDefinition(pdef);
    planner->setup();

    // OMPL's tree per vertex (estimate): the state's values and wrapper, the motion record, the
    // nearest-neighbour structure's entry.
    const std::size_t bytes_per_vertex = 8 * static_cast<std::size_t>(n) + 96;
    const double memory_limit = settings.max_memory_mb ? *settings.max_memory_mb * (1 << 20) : HUGE_VAL;
    // A plain callback, polled once per iteration: OMPL's timed conditions start a timer thread.
    const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition([&] {
      if (vertex_count) {
        const std::size_t vertices = vertex_count();
        if (vertices >= settings.max_vertices) stop.requestStop(scheduler::StopReason::VertexLimit);
        if (static_cast<double>((vertices + 1) * bytes_per_vertex) > memory_limit)
          stop.requestStop(scheduler::StopReason::MemoryLimit);
      }
      return stop.stopRequested() || (first_solution && first_solution());
    }));

    for (const auto& b : bridges) {
      result.iterations += b->uniform_samples.load() + b->goal_samples.load();
      result.collision_checks += b->stateChecks();
    }
    if (vertex_count) {
      result.vertices = vertex_count();
      result.tree_bytes = result.vertices * bytes_per_vertex;
    } else {
      ob::PlannerData data(si);
      planner->getPlannerData(data);
      result.vertices = data.numVertices();
    }

    if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL ||
        status == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE || status == ob::PlannerStatus::CRASH) {
      result.status = Status::InvalidInput;
      result.message = label + ": " + status.asString();
      return;
    }
    if (pdef->hasExactSolution()) {
      auto path = toPath(pdef->getSolutionPath(), n);
      // 1.5.2's QRRT joins the goal to the nearest vertex without checking that last edge.
      std::size_t bad_segment = path.size();
      if (kind == PlannerKind::OmplQrrt) {
        collision::CollisionContext ctx;
        for (std::size_t i = 0; i + 1 < path.size() && bad_segment == path.size(); ++i)
          if (!motion->checkMotion(path[i].data(), path[i + 1].data(), ctx)) bad_segment = i;
      }
      if (bad_segment == path.size() && !path.empty()) {
        result.status = Status::Exact;
        result.goal_distance = space.distance(path.back().data(), problem.goal.data());
        result.path = std::move(path);
        return;
      }
      result.message = label + " returned a path whose segment " + std::to_string(bad_segment) +
                       " is in collision (its goal edge is never checked): not counted as a solution";
    }
    // RRT's approximate path never ends at the start, so the start is compared separately.
    std::vector<std::vector<double>> path;
    if (pdef->hasApproximateSolution() && !pdef->hasExactSolution()) path = toPath(pdef->getSolutionPath(), n);
    const double start_distance = space.distance(problem.start.data(), problem.goal.data());
    const double path_distance = path.empty() ? start_distance : space.distance(path.back().data(), problem.goal.data());
    finishUnsolved(stop.reason(), std::move(path), path_distance, start_distance, result);
  } catch (const TreeError& e) {
    result.status = Status::InvalidInput;
    result.message = label + ": fibration tree: " + e.what();
  } catch (const std::invalid_argument& e) {  // a tree or setting this planner cannot take
    result.status = Status::InvalidInput;
    result.message = label + ": " + e.what();
  } catch (const ompl::Exception& e) {  // OMPL refusing the problem; anything else is a bug (solve())
    result.status = Status::InvalidInput;
    result.message = label + ": " + e.what();
  }
}

bool Roadmap::connects(std::uint32_t a, std::uint32_t b) const {
  if (a >= size() || b >= size()) return false;
  std::vector<char> seen(size(), 0);
  std::deque<std::uint32_t> open{a};
  seen[a] = 1;
  while (!open.empty()) {
    const std::uint32_t v = open.front();
    open.pop_front();
    if (v == b) return true;
    for (std::uint32_t u : neighbours[v])
      if (!seen[u]) seen[u] = 1, open.push_back(u);
  }
  return false;
}

namespace {

// PRM that takes its start and goal as its first two milestones and hands its graph out.
// Threading: one thread (as og::PRM's constructRoadmap).
class RoadmapPrm final : public og::PRM {
 public:
  RoadmapPrm(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::PRM(si) {
    rng_.setLocalSeed(static_cast<std::uint32_t>(spaces::streamSeed(seed, kPlannerStream)));
    setMaxNearestNeighbors(10);  // the authors' SingleRobotPRM
  }

  Roadmap grow(const std::vector<double>& start, const std::vector<double>& goal,
               const ob::PlannerTerminationCondition& ptc) {
    // PRM completes its setup only with a problem definition; the milestones are added here, not
    // by solve(), so that they are vertices 0 and 1.
    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    ob::State* s = makeState(si_, start);
    ob::State* g = makeState(si_, goal);
    pdef->setStartAndGoalStates(s, g, std::numeric_limits<double>::epsilon());
    si_->freeState(s);
    si_->freeState(g);
    setProblemDefinition(pdef);
    setup();
    for (const auto* q : {&start, &goal}) addMilestone(makeState(si_, *q));  // the graph owns them
    constructRoadmap(ptc);
    Roadmap out;
    out.state_size = static_cast<int>(si_->getStateDimension());
    const std::size_t n = boost::num_vertices(g_);
    out.neighbours.resize(n);
    out.states.resize(n * static_cast<std::size_t>(out.state_size));
    for (std::size_t v = 0; v < n; ++v) {
      const double* q = values(stateProperty_[v]);
      std::copy(q, q + out.state_size, out.states.begin() + static_cast<std::ptrdiff_t>(v * out.state_size));
      for (auto [it, end] = boost::adjacent_vertices(v, g_); it != end; ++it)
        out.neighbours[v].push_back(static_cast<std::uint32_t>(*it));
      out.edges += out.neighbours[v].size();
    }
    out.edges /= 2;
    return out;
  }
};

}  // namespace

Roadmap buildPrmRoadmap(const spaces::Space& space, std::shared_ptr<const collision::MotionValidator> motion,
                        const std::vector<double>& start, const std::vector<double>& goal, std::uint64_t seed,
                        std::chrono::steady_clock::time_point until, const scheduler::StopToken& stop) {
  quietOmpl();
  auto [si, bridge] = build(space, std::move(motion), seed, &stop);
  RoadmapPrm prm(si, seed);
  Roadmap roadmap = prm.grow(start, goal, ob::PlannerTerminationCondition([&] {
    return stop.stopRequested() || std::chrono::steady_clock::now() >= until;
  }));
  roadmap.collision_checks = bridge->stateChecks();
  return roadmap;
}

}  // namespace detail
}  // namespace fibtree::engine
