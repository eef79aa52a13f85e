// The paper's baselines (OMPL's EST, FMT*, LBT-RRT, 1.5.2 QRRT; dRRT): each solves a small scenario
// with a path the independent re-check accepts, each stops at a cancel or its time limit on an
// unsolvable one, and each refuses a tree it cannot plan over.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <thread>

#include "drrt.hpp"
#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fixtures.hpp"
#include "test_seed.hpp"

using fibtree::engine::PlannerKind;
using fibtree::engine::PlannerSettings;
using fibtree::engine::Problem;
using fibtree::engine::Result;
using fibtree::engine::Status;

namespace {

Problem crossing() { return fibtree::scenarios::loadFile(fibtree::scenarios::resolve("disks-in-crossing")); }

PlannerSettings settingsFor(PlannerKind kind, std::uint64_t seed, double time_limit_s) {
  PlannerSettings s;
  s.planner = kind;
  s.seed = seed;
  s.time_limit_s = time_limit_s;
  s.drrt_roadmap_time_s = 0.3;
  return s;
}

constexpr PlannerKind kBaselines[] = {PlannerKind::OmplEst, PlannerKind::OmplFmt, PlannerKind::OmplLbtrrt,
                                      PlannerKind::OmplQrrt, PlannerKind::Drrt};

void expectSolvesCrossing(PlannerKind kind) {
  const Problem problem = crossing();
  const Result r = fibtree::engine::solve(problem, settingsFor(kind, fibtree::testing::testSeed(3), 60.0));
  ASSERT_EQ(r.status, Status::Exact) << fibtree::engine::toString(kind) << ": " << r.message;
  EXPECT_EQ(r.planner, fibtree::engine::toString(kind));
  const auto check = fibtree::engine::checkPath(problem, r.path);  // 10x finer than planning
  EXPECT_TRUE(check.valid) << fibtree::engine::toString(kind) << ": " << check.reason;
  EXPECT_GT(r.collision_checks, 0u);
  EXPECT_GT(r.vertices, 0u);
}

// Two disks whose goal for A is sealed in a cage: no planner can finish; only the limit ends it.
Problem walledInPair() { return fibtree::scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in-pair"); }

}  // namespace

TEST(Baselines, OmplEstSolvesTheCrossing) { expectSolvesCrossing(PlannerKind::OmplEst); }
TEST(Baselines, OmplFmtSolvesTheCrossing) { expectSolvesCrossing(PlannerKind::OmplFmt); }
TEST(Baselines, OmplLbtrrtSolvesTheCrossing) { expectSolvesCrossing(PlannerKind::OmplLbtrrt); }
TEST(Baselines, OmplQrrtSolvesTheCrossing) { expectSolvesCrossing(PlannerKind::OmplQrrt); }
TEST(Baselines, DrrtSolvesTheCrossing) { expectSolvesCrossing(PlannerKind::Drrt); }

TEST(Baselines, LbtrrtEndsAtItsFirstSolution) {
  // As shipped, 1.5.2's LBT-RRT runs to its limit whatever it found.
  const Result r = fibtree::engine::solve(crossing(), settingsFor(PlannerKind::OmplLbtrrt, fibtree::testing::testSeed(3), 60.0));
  ASSERT_EQ(r.status, Status::Exact) << r.message;
  EXPECT_LT(r.time_s, 30.0);
}

TEST(Baselines, EachStopsAtItsTimeLimitOnAnUnsolvableProblem) {
  const Problem problem = walledInPair();
  for (PlannerKind kind : kBaselines) {
    PlannerSettings s = settingsFor(kind, fibtree::testing::testSeed(5), 0.4);
    s.drrt_roadmap_time_s = 30.0;  // the limit, not the roadmap time, must end dRRT
    const Result r = fibtree::engine::solve(problem, s);
    EXPECT_NE(r.status, Status::Exact) << fibtree::engine::toString(kind);
    EXPECT_NE(r.status, Status::InvalidInput) << fibtree::engine::toString(kind) << ": " << r.message;
    // Generous: CI shares its cores; the latency itself is measured by perf/cancel_latency.
    EXPECT_LT(r.time_s, 0.4 + 1.0) << fibtree::engine::toString(kind);
  }
}

TEST(Baselines, EachStopsAtACancel) {
  const Problem problem = walledInPair();
  for (PlannerKind kind : kBaselines) {
    PlannerSettings s = settingsFor(kind, fibtree::testing::testSeed(5), 60.0);
    s.drrt_roadmap_time_s = 30.0;
    fibtree::scheduler::StopToken stop;
    std::jthread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      stop.requestStop(fibtree::scheduler::StopReason::Cancelled);
    });
    const Result r = fibtree::engine::solve(problem, s, &stop);
    EXPECT_EQ(r.status, Status::Cancelled) << fibtree::engine::toString(kind) << ": " << r.message;
    EXPECT_LT(r.time_s, 0.2 + 1.0) << fibtree::engine::toString(kind);
  }
}

TEST(Baselines, QrrtRefusesATreeOmpl152CannotExpress) {
  PlannerSettings s = settingsFor(PlannerKind::OmplQrrt, 1, 5.0);
  s.tree = fibtree::engine::TreeChoice::Decomposition;
  const Result r = fibtree::engine::solve(crossing(), s);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_NE(r.message.find("chain"), std::string::npos) << r.message;
}

TEST(Baselines, DrrtRefusesATreeThatIsNotADecomposition) {
  const Problem problem = fibtree::scenarios::loadFile(fibtree::scenarios::resolve("disks-on-square"));
  PlannerSettings s = settingsFor(PlannerKind::Drrt, 1, 5.0);
  s.tree = fibtree::engine::TreeChoice::Prioritization;
  const Result r = fibtree::engine::solve(problem, s);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_NE(r.message.find("decomposition"), std::string::npos) << r.message;
}

TEST(Baselines, DrrtReportsARoadmapFailure) {
  // A's goal is sealed in: its roadmap can never join start and goal.
  PlannerSettings s = settingsFor(PlannerKind::Drrt, fibtree::testing::testSeed(2), 10.0);
  s.drrt_roadmap_time_s = 0.2;
  const Result r = fibtree::engine::solve(walledInPair(), s);
  EXPECT_EQ(r.status, Status::Timeout);
  EXPECT_EQ(r.message.rfind("roadmap-failure", 0), 0u) << r.message;
  EXPECT_LT(r.time_s, 5.0) << "a roadmap failure ends the solve early";
}

TEST(Baselines, DrrtCoordinatesWhereTheStraightMotionCollides) {
  const Problem problem = crossing();
  // Moving both disks at once collides in the middle: a solution must make one wait or detour.
  const fibtree::collision::MotionValidator exact(problem.makeChecker(), 0.0001);
  fibtree::collision::CollisionContext ctx;
  ASSERT_FALSE(exact.checkMotion(problem.start.data(), problem.goal.data(), ctx));
  const Result r = fibtree::engine::solve(problem, settingsFor(PlannerKind::Drrt, fibtree::testing::testSeed(4), 60.0));
  ASSERT_EQ(r.status, Status::Exact) << r.message;
  EXPECT_TRUE(fibtree::engine::checkPath(problem, r.path).valid);
  // The roadmap phase is inside the reported time: two robots, 0.3 s each.
  EXPECT_GE(r.time_s, 2 * 0.3);
  ASSERT_EQ(r.nodes.size(), 2u);
  for (const auto& n : r.nodes) EXPECT_GT(n.vertices, 2u) << n.name;
}

TEST(Baselines, DrrtPseudoAngleKnownValues) {
  using fibtree::engine::detail::drrtPseudoAngle;
  EXPECT_DOUBLE_EQ(drrtPseudoAngle(1.0, 2.0, 1.0), 0.0);                 // u on the way to r
  EXPECT_DOUBLE_EQ(drrtPseudoAngle(1.0, 2.0, 3.0), std::numbers::pi);    // u away from r
  EXPECT_DOUBLE_EQ(drrtPseudoAngle(1.0, 0.0, 1.0), 0.0);                 // r at v: every move is as good
  EXPECT_DOUBLE_EQ(drrtPseudoAngle(0.0, 1.0, 1.0), std::numbers::pi);    // u at v: never preferred
  // Right angle in the plane (L2): v = 0, u = (1, 0), r = (0, 1).
  EXPECT_NEAR(drrtPseudoAngle(1.0, 1.0, std::sqrt(2.0)), std::numbers::pi * (1.0 - (2.0 - std::sqrt(2.0)) / 2.0), 1e-12);
}

TEST(Baselines, DrrtOracleMatchesBruteForceOnHandBuiltRoadmaps) {
  // Star roadmaps in the plane: vertex 0 in the middle, neighbours at random; the oracle's choice
  // must be the neighbour of least pseudo-angle found by trying every one.
  const double lo[] = {-5, -5}, hi[] = {5, 5};
  const auto space = fibtree::spaces::Space::realVector(lo, hi);
  fibtree::spaces::Rng rng(fibtree::testing::testSeed(11));
  for (int trial = 0; trial < 200; ++trial) {
    fibtree::engine::detail::Roadmap roadmap;
    roadmap.state_size = 2;
    const int k = 1 + trial % 4;
    roadmap.neighbours.resize(static_cast<std::size_t>(k) + 1);
    roadmap.states.resize(2 * (static_cast<std::size_t>(k) + 1));
    for (int v = 0; v <= k; ++v) {
      space.sampleUniform(rng, roadmap.states.data() + 2 * v);
      if (v > 0) roadmap.neighbours[0].push_back(static_cast<std::uint32_t>(v));
    }
    double target[2];
    space.sampleUniform(rng, target);
    const std::uint32_t chosen = fibtree::engine::detail::drrtOracle(space, roadmap, 0, target);
    const double* v = roadmap.state(0);
    auto angle = [&](std::uint32_t u) {
      const double* q = roadmap.state(u);
      return fibtree::engine::detail::drrtPseudoAngle(space.distance(v, q), space.distance(v, target),
                                                      space.distance(q, target));
    };
    ASSERT_GE(chosen, 1u);
    for (std::uint32_t u = 1; u <= static_cast<std::uint32_t>(k); ++u) EXPECT_LE(angle(chosen), angle(u)) << "trial " << trial;
  }
  // No neighbour: the robot stays.
  fibtree::engine::detail::Roadmap lone;
  lone.state_size = 2;
  lone.states = {0.0, 0.0};
  lone.neighbours.resize(1);
  const double target[2] = {1.0, 1.0};
  EXPECT_EQ(fibtree::engine::detail::drrtOracle(space, lone, 0, target), 0u);
}

TEST(Baselines, QrrtSolvesAThreeLevelChain) {
  // disks-on-square over fibtree's prioritization tree: 2-D, 4-D and 6-D levels, each the first
  // coordinates of its parent. (On multi-disks-prioritization 1.5.2's QRRT solves 2 of 10 runs in
  // 6 s, docs/BENCHMARKS.md: too unreliable for a test.)
  const Problem problem = fibtree::scenarios::loadFile(fibtree::scenarios::resolve("disks-on-square"));
  PlannerSettings s = settingsFor(PlannerKind::OmplQrrt, fibtree::testing::testSeed(1), 60.0);
  s.tree = fibtree::engine::TreeChoice::Prioritization;
  const Result r = fibtree::engine::solve(problem, s);
  ASSERT_EQ(r.status, Status::Exact) << r.message;
  EXPECT_TRUE(fibtree::engine::checkPath(problem, r.path).valid);
}

TEST(Baselines, FmtRunsIn32Dimensions) {
  // The default k of 1.5.2's FMT* overflows an unsigned int from d = 32; radius mode must run.
  const Problem problem = fibtree::scenarios::loadFile(fibtree::scenarios::resolve("airship-coordination"));
  ASSERT_EQ(problem.space.dof(), 32);
  const Result r = fibtree::engine::solve(problem, settingsFor(PlannerKind::OmplFmt, fibtree::testing::testSeed(1), 1.0));
  EXPECT_NE(r.status, Status::InvalidInput) << r.message;
  EXPECT_GT(r.vertices, 1u) << "FMT* drew its samples";
  EXPECT_GT(r.collision_checks, r.vertices) << "and connected some of them";
  if (r.status == Status::Exact) {
    EXPECT_TRUE(fibtree::engine::checkPath(problem, r.path).valid);
  }
}
