#pragma once
// Fibration-RRT as an OMPL planner, for OMPL users (SimpleSetup, tools::Benchmark, MoveIt-style
// configuration through declared parameters). It plans on the SpaceInformation that
// engine::makeOmplSpaceInformation builds for the same Problem. This header includes OMPL's.
//
//   auto si = fibtree::engine::makeOmplSpaceInformation(problem, motion, seed);
//   ompl::geometric::SimpleSetup setup(si);
//   setup.setStartAndGoalStates(start, goal, threshold);
//   setup.setPlanner(std::make_shared<fibtree::ompl::FibrationRrtPlanner>(si, problem_ptr));
//   setup.solve(2.0);  // any PlannerTerminationCondition
//
// The problem definition's first start state and its goal (a GoalSampleableRegion: one sampled
// goal state and the region's threshold) replace the Problem's start and goal. The termination
// condition is evaluated on one thread of the planner's (never on the engine's workers, so a
// condition that is not thread-safe is fine) and stops the solve within about a millisecond.
// Each solve() starts afresh (the engine cannot resume a search); clear() forgets the last one.
//
// Parameters (setParam / params()): range (0: the scenario's, else 0.2 x extent), goal_bias,
// tree (scenario|none|decomposition|prioritization), selector (exponential|uniform|last-node),
// threads, seed, deterministic.
//
// Threading: like any OMPL planner, one solve() at a time per instance; several instances may
// solve at once (on the same or different SpaceInformation).
#include <memory>
#include <string>

#include <ompl/base/Planner.h>

#include "fibtree/engine/planner.hpp"
#include "fibtree/engine/problem.hpp"

namespace fibtree::ompl {

class FibrationRrtPlanner final : public ::ompl::base::Planner {
 public:
  /// `si` must come from engine::makeOmplSpaceInformation(*problem, ...); the constructor checks
  /// that its state space is fibtree's over the same storage size (throws ompl::Exception).
  FibrationRrtPlanner(const ::ompl::base::SpaceInformationPtr& si, std::shared_ptr<const engine::Problem> problem,
                      engine::PlannerSettings settings = {});

  using ::ompl::base::Planner::solve;
  ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  /// The solution path's states (the engine does not export its trees).
  void getPlannerData(::ompl::base::PlannerData& data) const override;

  /// The settings the next solve uses (time_limit_s is ignored: the termination condition rules).
  const engine::PlannerSettings& settings() const { return settings_; }
  /// The engine's result of the last solve (statistics, per-node counts, status).
  const engine::Result& lastResult() const { return last_; }

  void setRange(double range);
  double getRange() const;
  void setGoalBias(double goal_bias);
  double getGoalBias() const;
  void setTree(const std::string& tree);
  std::string getTree() const;
  void setSelector(const std::string& selector);
  std::string getSelector() const;
  void setThreads(int threads);
  int getThreads() const { return settings_.threads; }

 private:
  std::shared_ptr<const engine::Problem> problem_;
  engine::PlannerSettings settings_;
  engine::Result last_;
  ::ompl::base::PathPtr solution_;  // the last solve's path, which getPlannerData points into
};

}  // namespace fibtree::ompl
