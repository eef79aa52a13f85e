// Issue 13: the prioritized fallback chain starts when the root stalls (no gain on its goal),
// not only after a fixed count of root iterations that slow scenarios reach late or never.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "test_seed.hpp"

namespace {

using namespace fibtree;

// A built-in scenario, found as `fibtree solve NAME` finds it.
engine::Problem scenario(const std::string& name) { return scenarios::loadFile(scenarios::resolve(name)); }

engine::PlannerSettings oneThread(std::uint64_t seed) {
  engine::PlannerSettings s;
  s.planner = engine::PlannerKind::FibrationRrt;
  s.threads = 1;
  s.seed = seed;
  s.time_limit_s = 600;  // budgets decide, not the clock
  s.simplify = false;
  s.unsolved_share = 1.0;  // the paper's weights: at 16 the root alone solves the cube swap (tails_test)
  return s;
}

// The cube swap (docs/DESIGN.md, "Search tails"): the root's goal distance stops falling soon after
// its section search fails. With the iteration trigger out of reach (as it is where an iteration
// costs milliseconds), a root alone ends at the vertex budget; the stall trigger builds the chain,
// the root's solved children hand it half their quanta, and it solves within the same budget.
TEST(FallbackStall, AStalledRootStartsTheChainWithinABudgetThePapersModeAndTheIterationCountCannot) {
  const engine::Problem problem = scenario("cube-robots-decomposition");
  engine::PlannerSettings s = oneThread(3);
  s.max_vertices = 3000;  // per tree
  s.fallback_after_iterations = 1'000'000'000;
  s.paper_defaults = true;
  const engine::Result paper = engine::solve(problem, s);
  EXPECT_EQ(paper.status, engine::Status::VertexLimit) << "the paper's mode: " << engine::toString(paper.status);
  s.paper_defaults = false;
  s.fallback_stall_iterations = 0;
  const engine::Result without = engine::solve(problem, s);
  EXPECT_EQ(without.status, engine::Status::VertexLimit) << engine::toString(without.status);
  EXPECT_TRUE(without.fallback_nodes.empty());
  s.fallback_stall_iterations = engine::PlannerSettings{}.fallback_stall_iterations;
  const engine::Result stalled = engine::solve(problem, s);
  ASSERT_FALSE(stalled.fallback_nodes.empty()) << "the chain never started";
  ASSERT_TRUE(stalled.solved()) << engine::toString(stalled.status);
  EXPECT_TRUE(stalled.solved_by_fallback);
  EXPECT_TRUE(engine::checkPath(problem, stalled.path).valid);
}

// A root that keeps gaining never counts as stalled by its patience: a patience larger than the
// root's whole search gives the run of an unreachable one, bit for bit at one thread. (Both runs
// have the other trigger, the root's failed section search: multi-disks seed 1's root fails it,
// and the chain then solves in 824 iterations where the root alone took 27,976.) The
// iteration-count trigger is out of reach here.
TEST(FallbackStall, ARootThatSolvesBeforeItsPatienceRunsAsWithoutTheTrigger) {
  const engine::Problem problem = scenario("multi-disks-decomposition");
  engine::PlannerSettings s = oneThread(1);
  s.fallback_after_iterations = std::numeric_limits<std::uint64_t>::max();
  s.fallback_stall_iterations = std::numeric_limits<std::uint64_t>::max();
  const engine::Result unreachable = engine::solve(problem, s);
  ASSERT_TRUE(unreachable.solved());
  s.fallback_stall_iterations = unreachable.nodes[0].iterations + 1;
  const engine::Result patient = engine::solve(problem, s);
  ASSERT_TRUE(patient.solved());
  EXPECT_EQ(patient.iterations, unreachable.iterations);
  EXPECT_EQ(patient.vertices, unreachable.vertices);
  EXPECT_EQ(patient.path, unreachable.path);
  EXPECT_EQ(patient.fallback_nodes.size(), unreachable.fallback_nodes.size());
}

// airship-coordination-decomposition, seed 4 (docs/DESIGN.md, "Search tails"): the root's parallel
// section search finds no order of the airships' paths (the upper row parks over the lower row's
// goals), and the root's goal distance then stays where the search left it. That failure is
// itself the stall: with both the iteration trigger and the root's patience out of reach, the
// chain starts from it and solves; with the trigger off (patience 0) no chain is built.
TEST(FallbackStall, ARootWhoseSectionSearchFindsNoOrderStartsTheChain) {
  const engine::Problem problem = scenario("airship-coordination-decomposition");
  engine::PlannerSettings s = oneThread(4);
  s.unsolved_share = engine::PlannerSettings{}.unsolved_share;
  s.max_vertices = 3000;  // per tree
  s.fallback_after_iterations = 1'000'000'000;
  s.fallback_stall_iterations = 0;
  const engine::Result off = engine::solve(problem, s);
  EXPECT_TRUE(off.fallback_nodes.empty());
  s.fallback_stall_iterations = 1'000'000'000;
  const engine::Result failed_section = engine::solve(problem, s);
  ASSERT_FALSE(failed_section.fallback_nodes.empty()) << "the chain never started";
  ASSERT_TRUE(failed_section.solved()) << engine::toString(failed_section.status);
  EXPECT_TRUE(failed_section.solved_by_fallback);
  EXPECT_TRUE(engine::checkPath(problem, failed_section.path).valid);
  std::printf("seed 4: %llu iterations with the chain from the failed section search; without the chain %s after %llu\n",
              static_cast<unsigned long long>(failed_section.iterations), engine::toString(off.status),
              static_cast<unsigned long long>(off.iterations));
}

// Free-running workers: the root's children hand quanta to the chain while other workers grow
// them (run under ThreadSanitizer by make test-tsan). Whatever solves, the path is valid.
TEST(FallbackStall, TwoFreeRunningThreadsShareTheChildrensQuantaWithTheChain) {
  const engine::Problem problem = scenario("cube-robots-decomposition");
  engine::PlannerSettings s = oneThread(fibtree::testing::testSeed(11));
  s.threads = 2;
  s.time_limit_s = 3;
  s.fallback_stall_iterations = 1;  // the chain starts after the root's first quanta
  const engine::Result r = engine::solve(problem, s);
  ASSERT_FALSE(r.fallback_nodes.empty()) << engine::toString(r.status);
  if (r.solved()) {
    EXPECT_TRUE(engine::checkPath(problem, r.path).valid);
  } else {
    EXPECT_TRUE(r.status == engine::Status::Approximate || r.status == engine::Status::Timeout) << engine::toString(r.status);
  }
}

}  // namespace
