#include "fibtree/engine/ompl_planner.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

// OMPL's logging macros name `ompl::msg` unqualified, which inside fibtree::ompl means the wrong
// namespace: log from out here.
namespace {
void logWarning(const std::string& text) { OMPL_WARN("%s", text.c_str()); }
void logError(const std::string& text) { OMPL_ERROR("%s", text.c_str()); }
}  // namespace

namespace fibtree::ompl {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

namespace {

using Values = ob::RealVectorStateSpace::StateType;

// How often the polling thread evaluates the termination condition.
constexpr auto kPollInterval = std::chrono::microseconds(500);

std::vector<double> toVector(const ob::State* state, int size) {
  const double* v = state->as<Values>()->values;
  return {v, v + size};
}

}  // namespace

FibrationRrtPlanner::FibrationRrtPlanner(const ob::SpaceInformationPtr& si,
                                         std::shared_ptr<const engine::Problem> problem,
                                         engine::PlannerSettings settings)
    : ob::Planner(si, "FibrationRrt"), problem_(std::move(problem)), settings_(std::move(settings)) {
  if (!problem_) throw ::ompl::Exception(getName(), "no problem");
  // makeOmplSpaceInformation names its state space "fibtree" + RealVectorStateSpace's name.
  const auto& space = si_->getStateSpace();
  if (space->getName().rfind("fibtree", 0) != 0 || !space->isMetricSpace() ||
      static_cast<int>(space->getDimension()) != problem_->space.storageSize())
    throw ::ompl::Exception(getName(), "the SpaceInformation must come from fibtree::engine::makeOmplSpaceInformation "
                                       "for the same problem");
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = true;
  specs_.multithreaded = true;
  specs_.directed = true;

  params_.declareParam<double>("range", [this](double v) { setRange(v); }, [this] { return getRange(); });
  params_["range"].setRangeSuggestion("0.:1.:10000.");
  params_.declareParam<double>("goal_bias", [this](double v) { setGoalBias(v); }, [this] { return getGoalBias(); });
  params_["goal_bias"].setRangeSuggestion("0.:.05:1.");
  params_.declareParam<std::string>("tree", [this](std::string v) { setTree(v); }, [this] { return getTree(); });
  params_.declareParam<std::string>("selector", [this](std::string v) { setSelector(v); },
                                    [this] { return getSelector(); });
  params_.declareParam<int>("threads", [this](int v) { setThreads(v); }, [this] { return getThreads(); });
  params_["threads"].setRangeSuggestion("1:1:1024");
  params_.declareParam<unsigned long>("seed", [this](unsigned long v) { settings_.seed = v; },
                                      [this] { return static_cast<unsigned long>(settings_.seed); });
  params_.declareParam<bool>("deterministic", [this](bool v) { settings_.deterministic = v; },
                             [this] { return settings_.deterministic; });
}

// Setters throw std::invalid_argument: OMPL's ParamSet turns that into setParam() == false.
void FibrationRrtPlanner::setRange(double range) {
  if (!(range >= 0) || !std::isfinite(range)) throw std::invalid_argument("range must be >= 0 (0: default)");
  settings_.range = range > 0 ? std::optional<double>(range) : std::nullopt;
}
double FibrationRrtPlanner::getRange() const { return settings_.range.value_or(0.0); }

void FibrationRrtPlanner::setGoalBias(double goal_bias) {
  if (!(goal_bias >= 0 && goal_bias <= 1)) throw std::invalid_argument("goal_bias must be in [0, 1]");
  settings_.goal_bias = goal_bias;
}
double FibrationRrtPlanner::getGoalBias() const { return settings_.goal_bias.value_or(engine::defaults::kGoalBias); }

void FibrationRrtPlanner::setTree(const std::string& tree) {
  const auto choice = engine::parseTreeChoice(tree);
  if (!choice) throw std::invalid_argument("tree must be scenario, none, decomposition or prioritization");
  settings_.tree = *choice;
}
std::string FibrationRrtPlanner::getTree() const { return engine::toString(settings_.tree); }

void FibrationRrtPlanner::setSelector(const std::string& selector) {
  const auto choice = engine::parseSelector(selector);
  if (!choice) throw std::invalid_argument("selector must be exponential, uniform or last-node");
  settings_.selector = *choice;
}
std::string FibrationRrtPlanner::getSelector() const {
  return engine::toString(settings_.selector.value_or(engine::defaults::kSelector));
}

void FibrationRrtPlanner::setThreads(int threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1");
  settings_.threads = threads;
}

void FibrationRrtPlanner::clear() {
  ob::Planner::clear();
  last_ = engine::Result{};
  solution_.reset();
}

ob::PlannerStatus FibrationRrtPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  solution_.reset();
  const int n = problem_->space.storageSize();
  // The engine plans from one start: the first one given (fibtree validates it, with its margins).
  if (pdef_->getStartStateCount() == 0) return ob::PlannerStatus::INVALID_START;
  if (pdef_->getStartStateCount() > 1)
    logWarning(getName() + ": " + std::to_string(pdef_->getStartStateCount()) + " start states given; planning from the first");
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (!goal || !goal->canSample()) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;

  engine::Problem problem = *problem_;
  problem.start = toVector(pdef_->getStartState(0), n);
  ob::State* goal_state = si_->allocState();
  goal->sampleGoal(goal_state);
  problem.goal = toVector(goal_state, n);
  si_->freeState(goal_state);
  // OMPL's "exactly this state" is a threshold of epsilon; fibtree's is 0.
  problem.goal_threshold = goal->getThreshold() <= std::numeric_limits<double>::epsilon() ? 0.0 : goal->getThreshold();

  engine::PlannerSettings settings = settings_;
  settings.planner = engine::PlannerKind::FibrationRrt;
  settings.time_limit_s = std::numeric_limits<double>::infinity();  // the termination condition decides

  // The termination condition is polled here, on one thread, and trips the solve's token.
  // It waits on a condition variable between polls, so that it leaves as soon as the solve ends.
  scheduler::StopToken stop;
  std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  std::atomic<bool> terminated{false};
  std::thread poller([&] {
    std::unique_lock lock(mutex);
    while (!finished_cv.wait_for(lock, kPollInterval, [&] { return finished; })) {
      if (ptc()) {
        terminated.store(true, std::memory_order_relaxed);
        stop.requestStop(scheduler::StopReason::Cancelled);
        return;
      }
    }
  });
  last_ = engine::solve(problem, settings, &stop);
  {
    std::lock_guard lock(mutex);
    finished = true;
  }
  finished_cv.notify_one();
  poller.join();

  if (last_.status == engine::Status::InternalError) {
    logError(getName() + ": internal error: " + last_.message);
    return ob::PlannerStatus::CRASH;
  }
  if (last_.status == engine::Status::InvalidInput) {
    logError(getName() + ": " + last_.message);
    const bool start = last_.message.find("start") != std::string::npos;
    const bool goal_bad = last_.message.find("goal") != std::string::npos;
    return start ? ob::PlannerStatus::INVALID_START
                 : goal_bad ? ob::PlannerStatus::INVALID_GOAL : ob::PlannerStatus::CRASH;
  }
  if (!last_.path.empty()) {
    auto path = std::make_shared<og::PathGeometric>(si_);
    ob::State* state = si_->allocState();
    for (const auto& q : last_.path) {
      std::copy(q.begin(), q.end(), state->as<Values>()->values);
      path->append(state);  // copies
    }
    si_->freeState(state);
    const bool exact = last_.status == engine::Status::Exact;
    solution_ = path;
    pdef_->addSolutionPath(path, !exact, exact ? 0.0 : last_.goal_distance, getName());
    return exact ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  if (last_.status == engine::Status::Cancelled && terminated.load()) return ob::PlannerStatus::TIMEOUT;
  if (last_.status == engine::Status::VertexLimit || last_.status == engine::Status::MemoryLimit)
    return ob::PlannerStatus::ABORT;
  return ob::PlannerStatus::TIMEOUT;
}

void FibrationRrtPlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  const auto* path = dynamic_cast<const og::PathGeometric*>(solution_.get());
  if (!path || path->getStateCount() == 0) return;
  // The vertices point into solution_, which lives until the next solve() or clear().
  data.addStartVertex(ob::PlannerDataVertex(path->getState(0)));
  for (unsigned i = 1; i < path->getStateCount(); ++i) {
    const ob::PlannerDataVertex v(path->getState(i));
    if (i + 1 == path->getStateCount() && last_.status == engine::Status::Exact)
      data.addGoalVertex(v);
    else
      data.addVertex(v);
    data.addEdge(ob::PlannerDataVertex(path->getState(i - 1)), v);
  }
}

}  // namespace fibtree::ompl
