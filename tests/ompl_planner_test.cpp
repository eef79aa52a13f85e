// Fibration-RRT as an OMPL planner (fibtree::ompl::FibrationRrtPlanner) driven the way an OMPL
// user drives a planner: SimpleSetup, a termination condition, declared parameters.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Exception.h>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/ompl_bridge.hpp"
#include "fibtree/engine/ompl_planner.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fixtures.hpp"
#include "test_seed.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using fibtree::engine::Problem;
using fibtree::ompl::FibrationRrtPlanner;

namespace {

struct OmplUse {
  std::shared_ptr<const Problem> problem;
  ob::SpaceInformationPtr si;
  std::unique_ptr<og::SimpleSetup> simple;
  std::shared_ptr<FibrationRrtPlanner> planner;
};

ob::ScopedState<> stateOf(const ob::SpaceInformationPtr& si, const std::vector<double>& q) {
  ob::ScopedState<> s(si);
  for (std::size_t i = 0; i < q.size(); ++i) s[static_cast<unsigned>(i)] = q[i];
  return s;
}

// What an OMPL user writes: the bridge's SpaceInformation, start and goal on SimpleSetup, the planner.
OmplUse makeOmplUse(Problem loaded, std::uint64_t seed) {
  OmplUse s;
  s.problem = std::make_shared<const Problem>(std::move(loaded));
  auto motion = std::make_shared<fibtree::collision::MotionValidator>(s.problem->makeChecker());
  s.si = fibtree::engine::makeOmplSpaceInformation(*s.problem, motion, seed);
  s.simple = std::make_unique<og::SimpleSetup>(s.si);
  const double threshold = s.problem->goal_threshold > 0 ? s.problem->goal_threshold : 1e-9;
  s.simple->setStartAndGoalStates(stateOf(s.si, s.problem->start), stateOf(s.si, s.problem->goal), threshold);
  fibtree::engine::PlannerSettings settings;
  settings.seed = seed;
  s.planner = std::make_shared<FibrationRrtPlanner>(s.si, s.problem, settings);
  s.simple->setPlanner(s.planner);
  return s;
}

std::vector<std::vector<double>> statesOf(const og::PathGeometric& path, int n) {
  std::vector<std::vector<double>> out;
  for (unsigned i = 0; i < path.getStateCount(); ++i) {
    const double* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
    out.emplace_back(v, v + n);
  }
  return out;
}

}  // namespace

TEST(OmplPlanner, SolvesOnASimpleSetupWithAValidPath) {
  OmplUse s = makeOmplUse(fibtree::scenarios::loadFile(fibtree::scenarios::resolve("multi-disks")),
                      fibtree::testing::testSeed(3));
  ASSERT_TRUE(s.planner->params().setParam("tree", "decomposition"));
  ASSERT_TRUE(s.planner->params().setParam("threads", "2"));
  const ob::PlannerStatus status = s.simple->solve(30.0);
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
  ASSERT_TRUE(s.simple->haveExactSolutionPath());
  const auto path = statesOf(s.simple->getSolutionPath(), s.problem->space.storageSize());
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), s.problem->start);
  const auto check = fibtree::engine::checkPath(*s.problem, path);
  EXPECT_TRUE(check.valid) << check.reason;
  // The planner's own statistics: the root plus one node per robot.
  EXPECT_EQ(s.planner->lastResult().nodes.size(), 1 + s.problem->robots.size());
  ob::PlannerData data(s.si);
  s.planner->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), path.size());
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
}

TEST(OmplPlanner, TheProblemDefinitionsStartAndGoalReplaceTheScenarios) {
  OmplUse s = makeOmplUse(fibtree::scenarios::loadText(fibtree::testing::kTwoDiskProbe, "probe"),
                      fibtree::testing::testSeed(4));
  // Swap start and goal: the planner must plan the reverse problem.
  s.simple->setStartAndGoalStates(stateOf(s.si, s.problem->goal), stateOf(s.si, s.problem->start), 1e-9);
  ASSERT_EQ(s.simple->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
  const auto path = statesOf(s.simple->getSolutionPath(), s.problem->space.storageSize());
  EXPECT_EQ(path.front(), s.problem->goal);
  EXPECT_LE(s.problem->space.distance(path.back().data(), s.problem->start.data()), 1e-9);
  Problem reversed = *s.problem;
  std::swap(reversed.start, reversed.goal);
  reversed.goal_threshold = 0.0;
  const auto check = fibtree::engine::checkPath(reversed, path);
  EXPECT_TRUE(check.valid) << check.reason;
}

TEST(OmplPlanner, RespectsAFifthOfASecondTerminationCondition) {
  OmplUse s = makeOmplUse(fibtree::scenarios::loadText(fibtree::testing::kWalledInDisk, "walled-in"),
                      fibtree::testing::testSeed(5));
  ASSERT_TRUE(s.planner->params().setParam("threads", "2"));
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = s.simple->solve(0.2);  // OMPL's timed termination condition
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
      << status.asString();
  EXPECT_FALSE(s.simple->haveExactSolutionPath());
  EXPECT_GE(elapsed, 0.2);
  EXPECT_LT(elapsed, 1.2) << "the termination condition did not stop the solve";
  EXPECT_EQ(s.planner->lastResult().status, fibtree::engine::Status::Cancelled);

  // A condition that is already true: back at once, without a solution.
  const ob::PlannerStatus at_once = s.planner->solve(ob::PlannerTerminationCondition([] { return true; }));
  EXPECT_EQ(at_once, ob::PlannerStatus::TIMEOUT);
}

TEST(OmplPlanner, DeclaresItsParameters) {
  OmplUse s = makeOmplUse(fibtree::scenarios::loadText(fibtree::testing::kTwoDiskProbe, "probe"), 1);
  for (const char* name : {"range", "goal_bias", "tree", "selector", "threads", "seed", "deterministic"})
    EXPECT_TRUE(s.planner->params().hasParam(name)) << name;
  EXPECT_TRUE(s.planner->params().setParam("range", "0.75"));
  EXPECT_EQ(s.planner->getRange(), 0.75);
  EXPECT_TRUE(s.planner->params().setParam("goal_bias", "0.2"));
  EXPECT_EQ(s.planner->settings().goal_bias, 0.2);
  EXPECT_TRUE(s.planner->params().setParam("tree", "prioritization"));
  EXPECT_EQ(s.planner->getTree(), "prioritization");
  EXPECT_TRUE(s.planner->params().setParam("selector", "uniform"));
  EXPECT_EQ(s.planner->getSelector(), "uniform");
  EXPECT_TRUE(s.planner->params().setParam("seed", "99"));
  EXPECT_EQ(s.planner->settings().seed, 99u);
  // Bad values are refused and leave the setting as it was.
  EXPECT_FALSE(s.planner->params().setParam("range", "-1"));
  EXPECT_FALSE(s.planner->params().setParam("goal_bias", "1.5"));
  EXPECT_FALSE(s.planner->params().setParam("tree", "bushy"));
  EXPECT_FALSE(s.planner->params().setParam("selector", "random"));
  EXPECT_FALSE(s.planner->params().setParam("threads", "0"));
  EXPECT_EQ(s.planner->getRange(), 0.75);
  EXPECT_EQ(s.planner->getTree(), "prioritization");
  EXPECT_EQ(s.planner->getThreads(), 1);
}

TEST(OmplPlanner, RefusesASpaceInformationTheBridgeDidNotBuild) {
  auto problem = std::make_shared<const Problem>(fibtree::scenarios::loadText(fibtree::testing::kTwoDiskProbe, "probe"));
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(problem->space.storageSize()));
  space->setBounds(-5, 5);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  EXPECT_THROW(FibrationRrtPlanner(si, problem), ompl::Exception);
}
