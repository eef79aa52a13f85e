// OMPL's RRT through the bridge: it solves a small problem with fibtree's checker, and the OMPL
// SpaceInformation measures, interpolates and samples exactly as fibtree's Space does.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "fibtree/collision/checker.hpp"
#include "fibtree/collision/robot.hpp"
#include "fibtree/collision/world.hpp"
#include "fibtree/engine/ompl_bridge.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/engine/problem.hpp"
#include "test_seed.hpp"

namespace ob = ompl::base;
using fibtree::collision::MotionValidator;
using fibtree::engine::PlannerKind;
using fibtree::engine::PlannerSettings;
using fibtree::engine::Problem;
using fibtree::engine::Result;
using fibtree::engine::Status;
using fibtree::spaces::Space;

namespace {

// One disk robot (r 0.5) in [-5, 5]^2 and one box in the middle; `wall_half_height` 3 leaves a
// way round, 6 seals the goal off.
Problem diskProblem(double wall_half_height = 3.0) {
  const double lo[] = {-5, -5}, hi[] = {5, 5};
  Problem p;
  p.name = "disk-around-box";
  p.space = Space::realVector(lo, hi);
  auto world = std::make_shared<fibtree::collision::World>();
  world->add("Box", fibtree::collision::Shape::box({2.0, 2.0 * wall_half_height, 1.0}), Eigen::Isometry3d::Identity());
  p.world = world;
  p.robots.push_back({"Robot1", std::make_shared<fibtree::collision::RobotModel>(fibtree::collision::makeDiskRobot(0.5)),
                      p.space, 0, 0, {}, {}});
  p.start = {-4.0, 0.0};
  p.goal = {4.0, 0.0};
  p.goal_threshold = 0.0;
  return p;
}

// An SE(2) cube robot, so that the bridge is also checked on an angle (wrap-around metric).
Problem cubeProblem() {
  const double lo[] = {-5, -5}, hi[] = {5, 5};
  Problem p;
  p.name = "cube-se2";
  p.space = Space::se2(lo, hi);
  p.world = std::make_shared<fibtree::collision::World>();
  p.robots.push_back(
      {"Robot1", std::make_shared<fibtree::collision::RobotModel>(fibtree::collision::makeCubeRobot({1, 0.5, 0.5})),
       p.space, 0, 0, {}, {}});
  p.start = std::vector<double>(static_cast<std::size_t>(p.space.storageSize()), 0.0);
  p.goal = p.start;
  return p;
}

PlannerSettings omplSettings(std::uint64_t seed) {
  PlannerSettings s;
  s.planner = PlannerKind::OmplRrt;
  s.seed = seed;
  s.time_limit_s = 10.0;
  return s;
}

double* values(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

}  // namespace

TEST(OmplBridge, RrtSolvesAroundTheBoxWithValidSegments) {
  const Problem problem = diskProblem();
  const Result r = fibtree::engine::solve(problem, omplSettings(fibtree::testing::testSeed()));
  ASSERT_EQ(r.status, Status::Exact) << r.message;
  EXPECT_EQ(r.planner, "ompl-rrt");
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), problem.start);
  EXPECT_LE(problem.space.distance(r.path.back().data(), problem.goal.data()), 1e-12);
  EXPECT_LE(r.goal_distance, 1e-12);

  // 10x finer than the planner's default resolution (0.001).
  const MotionValidator fine(problem.makeChecker(), 0.0001);
  fibtree::collision::CollisionContext ctx;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    ASSERT_EQ(r.path[i].size(), 2u);
    EXPECT_TRUE(fine.checkMotion(r.path[i].data(), r.path[i + 1].data(), ctx)) << "segment " << i;
  }
  // The box spans |y| < 3, so a valid path has to leave the start's row.
  double max_abs_y = 0.0;
  for (const auto& q : r.path) max_abs_y = std::max(max_abs_y, std::abs(q[1]));
  EXPECT_GT(max_abs_y, 3.0);

  EXPECT_GT(r.iterations, 0u);
  EXPECT_GT(r.collision_checks, 0u);
  EXPECT_GE(r.vertices, r.path.size());
  EXPECT_GE(r.collision_checks, r.iterations) << "each accepted extension checks at least its end state";
}

TEST(OmplBridge, SameSeedSamePath) {
  const Problem problem = diskProblem();
  const std::uint64_t seed = fibtree::testing::testSeed(99);
  const Result a = fibtree::engine::solve(problem, omplSettings(seed));
  const Result b = fibtree::engine::solve(problem, omplSettings(seed));
  ASSERT_EQ(a.status, Status::Exact);
  ASSERT_EQ(b.status, Status::Exact);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.collision_checks, b.collision_checks);
}

TEST(OmplBridge, SealedGoalTimesOutWithAnApproximatePath) {
  const Problem problem = diskProblem(6.0);  // the wall spans the whole space
  PlannerSettings settings = omplSettings(fibtree::testing::testSeed());
  settings.time_limit_s = 0.3;
  const Result r = fibtree::engine::solve(problem, settings);
  ASSERT_EQ(r.status, Status::Approximate) << r.message;
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), problem.start);
  const double start_distance = problem.space.distance(problem.start.data(), problem.goal.data());
  EXPECT_LT(r.goal_distance, start_distance);
  EXPECT_DOUBLE_EQ(r.goal_distance, problem.space.distance(r.path.back().data(), problem.goal.data()));
  EXPECT_LT(r.path.back()[0], -1.0) << "the path cannot pass the wall";
  EXPECT_GT(r.iterations, 0u);
}

TEST(OmplBridge, CancelledBeforeStartReportsCancelled) {
  const Problem problem = diskProblem();
  fibtree::scheduler::StopToken stop;
  stop.requestStop(fibtree::scheduler::StopReason::Cancelled);
  const Result r = fibtree::engine::solve(problem, omplSettings(1), &stop);
  EXPECT_EQ(r.status, Status::Cancelled);
  EXPECT_TRUE(r.path.empty());
}

TEST(OmplBridge, VertexLimitStopsTheTree) {
  const Problem problem = diskProblem(6.0);
  PlannerSettings settings = omplSettings(3);
  settings.max_vertices = 50;
  const Result r = fibtree::engine::solve(problem, settings);
  EXPECT_EQ(r.status, Status::VertexLimit);
  EXPECT_EQ(r.vertices, 50u);
}

// The OMPL view must be fibtree's geometry, not OMPL's Euclidean default.
void expectSameGeometry(const Problem& problem, std::uint64_t seed) {
  auto motion = std::make_shared<MotionValidator>(problem.makeChecker());
  const ob::SpaceInformationPtr si = fibtree::engine::makeOmplSpaceInformation(problem, motion, seed);
  ASSERT_TRUE(si->isSetup());
  const Space& space = problem.space;
  ASSERT_EQ(si->getStateDimension(), static_cast<unsigned>(space.storageSize()));
  EXPECT_DOUBLE_EQ(si->getMaximumExtent(), space.maxExtent());

  fibtree::spaces::Rng rng(seed);
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  ob::State* mid = si->allocState();
  std::vector<double> expect_mid(static_cast<std::size_t>(space.storageSize()));
  for (int i = 0; i < 200; ++i) {
    space.sampleUniform(rng, values(a));
    space.sampleUniform(rng, values(b));
    EXPECT_EQ(si->distance(a, b), space.distance(values(a), values(b)));
    const double t = rng.uniform01();
    si->getStateSpace()->interpolate(a, b, t, mid);
    space.interpolate(values(a), values(b), t, expect_mid.data());
    for (std::size_t k = 0; k < expect_mid.size(); ++k) EXPECT_EQ(values(mid)[k], expect_mid[k]);
    EXPECT_TRUE(si->satisfiesBounds(a));
    EXPECT_TRUE(si->equalStates(a, a));
  }

  // Samplers draw inside the bounds and are reproducible from the seed.
  auto si_again = fibtree::engine::makeOmplSpaceInformation(problem, motion, seed);
  auto sampler = si->allocStateSampler();
  auto sampler_again = si_again->allocStateSampler();
  for (int i = 0; i < 50; ++i) {
    sampler->sampleUniform(a);
    sampler_again->sampleUniform(b);
    EXPECT_TRUE(space.satisfiesBounds(values(a)));
    EXPECT_EQ(si->distance(a, b), 0.0);
  }
  // The validity checker is fibtree's.
  std::copy(problem.start.begin(), problem.start.end(), values(a));
  EXPECT_TRUE(si->isValid(a));
  si->freeState(a);
  si->freeState(b);
  si->freeState(mid);

  // OMPL's own consistency checks (distance bounds, interpolation end points, bounds) pass too.
  EXPECT_NO_THROW(si->getStateSpace()->sanityChecks());
}

TEST(OmplBridge, SpaceInformationHasFibtreeGeometryR2) { expectSameGeometry(diskProblem(), fibtree::testing::testSeed()); }

TEST(OmplBridge, SpaceInformationHasFibtreeGeometrySE2) { expectSameGeometry(cubeProblem(), fibtree::testing::testSeed()); }

TEST(OmplBridge, MotionValidatorMatchesFibtreeFromSeveralThreads) {
  const Problem problem = diskProblem();
  auto motion = std::make_shared<MotionValidator>(problem.makeChecker());
  const ob::SpaceInformationPtr si = fibtree::engine::makeOmplSpaceInformation(problem, motion, 5);
  // Each thread draws its own segments and compares the OMPL answer with fibtree's.
  auto work = [&](std::uint64_t stream, int* mismatches) {
    fibtree::spaces::Rng rng(stream);
    fibtree::collision::CollisionContext ctx;
    ob::State* a = si->allocState();
    ob::State* b = si->allocState();
    for (int i = 0; i < 300; ++i) {
      problem.space.sampleUniform(rng, values(a));
      problem.space.sampleUniform(rng, values(b));
      if (!motion->checker().isValid(values(a), ctx)) continue;
      if (si->checkMotion(a, b) != motion->checkMotion(values(a), values(b), ctx)) ++*mismatches;
    }
    si->freeState(a);
    si->freeState(b);
  };
  int m1 = 0, m2 = 0;
  std::thread t1(work, 1, &m1), t2(work, 2, &m2);
  t1.join();
  t2.join();
  EXPECT_EQ(m1 + m2, 0);
}

TEST(OmplBridge, LastValidStopsAtTheBox) {
  const Problem problem = diskProblem();
  auto motion = std::make_shared<MotionValidator>(problem.makeChecker());
  const ob::SpaceInformationPtr si = fibtree::engine::makeOmplSpaceInformation(problem, motion, 5);
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  ob::State* last = si->allocState();
  values(a)[0] = -4.0, values(a)[1] = 0.0;
  values(b)[0] = 4.0, values(b)[1] = 0.0;
  std::pair<ob::State*, double> last_valid{last, -1.0};
  ASSERT_FALSE(si->checkMotion(a, b, last_valid));
  // The disk (r 0.5) touches the box (x in [-1, 1]) when its centre reaches x = -1.5.
  EXPECT_NEAR(values(last)[0], -1.5, 0.02);
  EXPECT_LT(values(last)[0], -1.5);
  EXPECT_NEAR(last_valid.second, 2.5 / 8.0, 0.01);
  EXPECT_TRUE(si->isValid(last));
  EXPECT_TRUE(si->checkMotion(a, last));
  si->freeState(a);
  si->freeState(b);
  si->freeState(last);
}

TEST(OmplBridge, RejectsAValidatorOfAnotherSpace) {
  const Problem problem = diskProblem();
  auto motion = std::make_shared<MotionValidator>(cubeProblem().makeChecker());
  EXPECT_THROW(fibtree::engine::makeOmplSpaceInformation(problem, motion, 0), std::invalid_argument);
}
