// The caller's stop token is only read: solves make tokens of their own that follow it. Run
// under ThreadSanitizer in CI (make test-tsan: the suite name matches its filter).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <future>
#include <thread>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fixtures.hpp"

using namespace fibtree;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

TEST(Stop, AChildTokenFollowsItsParentAndNeverTripsIt) {
  scheduler::StopToken parent;
  scheduler::StopToken child(&parent);
  EXPECT_FALSE(child.stopRequested());
  EXPECT_TRUE(child.requestStop(scheduler::StopReason::Solved));
  EXPECT_TRUE(child.stopRequested());
  EXPECT_FALSE(parent.stopRequested()) << "a child's stop must not reach its parent";
  EXPECT_EQ(parent.reason(), scheduler::StopReason::None);

  scheduler::StopToken second(&parent);
  parent.requestStop(scheduler::StopReason::Cancelled);
  EXPECT_TRUE(second.stopRequested());
  EXPECT_EQ(second.reason(), scheduler::StopReason::Cancelled);
  EXPECT_EQ(child.reason(), scheduler::StopReason::Solved) << "the first reason recorded wins";

  // A grandparent's deadline reaches the grandchild, which records it as its own time limit.
  scheduler::StopToken root;
  scheduler::StopToken middle(&root);
  scheduler::StopToken leaf(&middle);
  root.setDeadline(Clock::now() - std::chrono::seconds(1));
  EXPECT_TRUE(leaf.stopRequested());
  EXPECT_EQ(leaf.reason(), scheduler::StopReason::TimeLimit);
  EXPECT_EQ(middle.reason(), scheduler::StopReason::None) << "ancestors are only read";
}

TEST(Stop, ResetLetsACancelledTokenServeAgain) {
  scheduler::StopToken token;
  token.requestStop(scheduler::StopReason::Cancelled);
  EXPECT_TRUE(token.stopRequested());
  token.reset();
  EXPECT_FALSE(token.stopRequested());
  EXPECT_EQ(token.reason(), scheduler::StopReason::None);
}

TEST(Stop, TheFirstSolveToFinishDoesNotStopAnotherSharingTheCallersToken) {
  const engine::Problem quick = scenarios::loadText(fibtree::testing::kTwoDiskProbe, "probe");
  const engine::Problem walled = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in");
  scheduler::StopToken shared;
  engine::PlannerSettings slow_settings;
  slow_settings.tree = engine::TreeChoice::Decomposition;
  slow_settings.time_limit_s = 1.5;  // only its own limit may end it
  const auto t0 = Clock::now();
  auto slow = std::async(std::launch::async, [&] { return engine::solve(walled, slow_settings, &shared); });
  engine::PlannerSettings quick_settings;
  quick_settings.seed = 1;
  quick_settings.time_limit_s = 0.5;  // a shorter limit of one solve must not end the other early
  for (int k = 0; k < 3; ++k) {
    const engine::Result r = engine::solve(quick, quick_settings, &shared);
    EXPECT_TRUE(r.solved()) << "solve " << k << ": " << engine::toString(r.status);
  }
  const engine::Result s = slow.get();
  EXPECT_EQ(s.status, engine::Status::Timeout) << engine::toString(s.status);
  EXPECT_GE(secondsSince(t0), 1.45) << "the walled-in solve ended before its own time limit";
  EXPECT_EQ(shared.reason(), scheduler::StopReason::None) << "solve() wrote into the caller's token";
}

TEST(Stop, ATokenServesOneSolveAfterAnother) {
  const engine::Problem quick = scenarios::loadText(fibtree::testing::kTwoDiskProbe, "probe");
  scheduler::StopToken token;
  for (engine::PlannerKind planner : {engine::PlannerKind::FibrationRrt, engine::PlannerKind::Rrt,
                                      engine::PlannerKind::OmplRrt, engine::PlannerKind::FibrationRrt}) {
    engine::PlannerSettings settings;
    settings.planner = planner;
    settings.seed = 2;
    settings.time_limit_s = 30;
    const engine::Result r = engine::solve(quick, settings, &token);
    ASSERT_TRUE(r.solved()) << engine::toString(planner) << ": " << engine::toString(r.status);
    EXPECT_TRUE(engine::checkPath(quick, r.path).valid) << engine::toString(planner);
  }
  EXPECT_EQ(token.reason(), scheduler::StopReason::None);
}

TEST(Stop, CancellingASharedTokenStopsEverySolveOnIt) {
  const engine::Problem walled = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in");
  scheduler::StopToken shared;
  auto launch = [&](engine::PlannerKind planner, int threads) {
    return std::async(std::launch::async, [&walled, &shared, planner, threads] {
      engine::PlannerSettings settings;
      settings.planner = planner;
      settings.tree = engine::TreeChoice::Decomposition;
      settings.threads = threads;
      settings.time_limit_s = 60;
      const engine::Result r = engine::solve(walled, settings, &shared);
      return std::make_pair(r, Clock::now());
    });
  };
  auto a = launch(engine::PlannerKind::FibrationRrt, 2);
  auto b = launch(engine::PlannerKind::FibrationRrt, 1);
  auto c = launch(engine::PlannerKind::OmplRrt, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto tripped = Clock::now();
  shared.requestStop(scheduler::StopReason::Cancelled);
  for (auto* f : {&a, &b, &c}) {
    const auto [r, returned] = f->get();
    EXPECT_EQ(r.status, engine::Status::Cancelled) << r.planner << ": " << engine::toString(r.status);
    const double latency_ms = 1e3 * std::chrono::duration<double>(returned - tripped).count();
    std::printf("%s: returned %.2f ms after the cancel\n", r.planner.c_str(), latency_ms);
    // Generous: other processes may hold the cores; perf/cancel_latency.cpp measures the latency.
    EXPECT_LT(latency_ms, 1000.0) << r.planner;
  }
}

}  // namespace
