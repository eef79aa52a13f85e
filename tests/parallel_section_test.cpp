// The budgeted parallel section search (engine/src/parallel_section.cpp; issue 13, drones-in-pipe).
#include <gtest/gtest.h>

#include <thread>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "node_planner.hpp"
#include "node_planner_fixture.hpp"
#include "parallel_section.hpp"
#include "section_search.hpp"

namespace fibtree {
namespace {

using engine::detail::ParallelSection;
using engine::detail::ParallelSections;

// Three disks (radius 0.5) in an empty room. A drives (-4,0) -> (4,0) straight through B's
// start (0,0); B moves up to (0,1.2), 1.2 from A's lane; C drives along y = 3. All at once, A
// meets B halfway; A first meets B at its start; only B before A gets through.
engine::Problem blockedLane() {
  return scenarios::loadText(R"(name: BlockedLane
obstacles: {}
robots:
  All: {name: MultiRobot, robots: [A, B, C], root: True}
  A: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  B: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  C: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
problem:
  start: {type: joint, config: [-4, 0, 0, 0, -4, 3]}
  goal: {type: joint, config: [4, 0, 0, 1.2, 4, 3], threshold: 0.1}
)",
                             "blocked-lane");
}

std::unique_ptr<engine::NodePlanner> makePlanner(const engine::Problem& p, const engine::FibrationTree& tree, int i,
                                                 double threshold) {
  return fibtree::testing::makeNodePlanner(p, tree, i, threshold, /*stop_when_solved=*/i != 0);
}

// The decomposition tree of `p` with every child solved by its straight path, in four pieces.
struct Fixture {
  engine::Problem problem;
  engine::FibrationTree tree;
  std::vector<std::unique_ptr<engine::NodePlanner>> planners;
  explicit Fixture(engine::Problem p)
      : problem(std::move(p)), tree(engine::buildTree(problem, engine::TreeChoice::Decomposition)) {
    planners.resize(tree.size());
    for (int i = tree.size() - 1; i >= 0; --i) planners[i] = makePlanner(problem, tree, i, i == 0 ? problem.goal_threshold : 0.05);
    for (int c = 1; c < tree.size(); ++c) {
      collision::CollisionContext ctx;
      bool reached = false;
      const auto from = tree.projectFromRoot(c, problem.start.data());
      const auto to = tree.projectFromRoot(c, problem.goal.data());
      std::vector<std::vector<double>> pieces;
      for (int k = 1; k <= 4; ++k) {
        pieces.push_back(from);
        for (std::size_t d = 0; d < from.size(); ++d) pieces.back()[d] += (to[d] - from[d]) * k / 4.0;
      }
      planners[c]->addChain(0, pieces, ctx, &reached);
      EXPECT_TRUE(reached);
    }
  }
  std::vector<const engine::NodePlanner*> children() const {
    std::vector<const engine::NodePlanner*> out;
    for (int c : tree.node(0).children) out.push_back(planners[c].get());
    return out;
  }
  engine::NodePlanner& root() { return *planners[0]; }
};

void expectValidSolution(Fixture& f) {
  ASSERT_TRUE(f.root().solved());
  const auto path = f.root().path();
  EXPECT_EQ(path.front(), f.problem.start);
  const auto check = engine::checkPath(f.problem, path);  // at 10x the planner's resolution
  EXPECT_TRUE(check.valid) << check.reason;
}

TEST(ParallelSection, FindsTheOrderABlockedRobotNeedsWhereAlgSixsFirstOrderFails) {
  // Alg. 6 with one order (sync pass, then A, B, C): A runs into B's start.
  {
    Fixture f(blockedLane());
    engine::PlannerSettings settings;
    settings.max_permutations = 1;
    spaces::Rng rng(1);
    collision::CollisionContext ctx;
    EXPECT_FALSE((engine::detail::SectionSearch{f.tree, 0, f.root(), f.children(), settings, rng, ctx}.run()));
  }
  // One greedy pass from the same first order: A is blocked, B goes, then A, then C.
  Fixture f(blockedLane());
  ParallelSection search(f.tree, 0, f.children(), 1, 7);
  collision::CollisionContext ctx;
  EXPECT_EQ(search.resume(f.root(), ctx, ~0ULL, nullptr), ParallelSection::State::Solved);
  EXPECT_EQ(search.passes(), 2);  // the synchronised pass, then one greedy pass
  expectValidSolution(f);
  // In the path B has reached (0,1.2) before A is past x = -1.
  for (const auto& q : f.root().path()) {
    if (q[0] > -1.0) {
      EXPECT_NEAR(q[3], 1.2, 1e-9);
    }
  }
}

TEST(ParallelSection, StopsWithinItsWorkBudgetAndResumesWhereItStopped) {
  // Reference: the whole search in one call.
  Fixture whole(blockedLane());
  ParallelSection reference(whole.tree, 0, whole.children(), 10, 7);
  collision::CollisionContext whole_ctx;
  ASSERT_EQ(reference.resume(whole.root(), whole_ctx, ~0ULL, nullptr), ParallelSection::State::Solved);

  // The same search in slices of 100 link checks (one disk state check is one link check).
  Fixture f(blockedLane());
  ParallelSection search(f.tree, 0, f.children(), 10, 7);
  collision::CollisionContext ctx;
  // No segment here is longer than all three robots' straight moves to their goals at once.
  const auto& motion = f.root().motion();
  const std::uint64_t one_segment = static_cast<std::uint64_t>(
      motion.segmentCount(f.problem.start.data(), f.problem.goal.data(), ctx) + 1) * motion.checker().linkCount();
  const std::uint64_t budget = 100;
  int slices = 0;
  ParallelSection::State state = ParallelSection::State::Running;
  while (state == ParallelSection::State::Running && slices < 10000) {
    const std::uint64_t before = search.linkChecks();
    state = search.resume(f.root(), ctx, budget, nullptr);
    EXPECT_LE(search.linkChecks() - before, budget + one_segment) << "slice " << slices;
    ++slices;
  }
  EXPECT_EQ(state, ParallelSection::State::Solved);
  EXPECT_GT(slices, 8);  // it did stop and resume
  // Resuming continues exactly where the slice stopped: the same vertices and the same path.
  EXPECT_EQ(f.root().vertices(), whole.root().vertices());
  EXPECT_EQ(f.root().path(), whole.root().path());
  EXPECT_EQ(search.linkChecks(), reference.linkChecks());
  expectValidSolution(f);
}

TEST(ParallelSection, ChecksOnlyTheRobotThatMoves) {
  // Robot after robot, a segment moves one disk of three: the search checks about a third of
  // the links a whole-team check of the same segments would (Alg. 6 with B, A, C first would).
  Fixture f(blockedLane());
  ParallelSection search(f.tree, 0, f.children(), 1, 7);
  collision::CollisionContext ctx;
  ASSERT_EQ(search.resume(f.root(), ctx, ~0ULL, nullptr), ParallelSection::State::Solved);
  std::uint64_t whole_team = 0;
  const auto path = f.root().path();
  collision::CollisionContext count;
  for (std::size_t i = 1; i < path.size(); ++i)
    whole_team += static_cast<std::uint64_t>(f.root().motion().segmentCount(path[i - 1].data(), path[i].data(), count)) *
                  f.root().motion().checker().linkCount();
  // Its whole work (the failed sync pass and A's blocked try included) stays below the path's.
  EXPECT_LT(search.linkChecks(), whole_team);
}

TEST(ParallelSections, TwoWorkersShareOneSearchWithinTheFloor) {
  Fixture f(blockedLane());
  // A floor of 50 team checks (150 link checks) and no RRT work: the search stops at the floor.
  ParallelSections sections(f.tree, f.planners, 10, 50, 7);
  ASSERT_TRUE(sections.covers(0));
  EXPECT_FALSE(sections.covers(1));
  scheduler::StopToken stop;
  std::atomic<int> solved{0};
  auto worker = [&] {
    collision::CollisionContext ctx;
    for (int k = 0; k < 200; ++k)
      if (sections.run(0, f.root(), ctx, &stop)) solved.fetch_add(1);
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  EXPECT_EQ(solved.load(), 0);
  EXPECT_FALSE(f.root().solved());
  const auto& motion = f.root().motion();
  collision::CollisionContext ctx;
  const std::uint64_t one_segment = static_cast<std::uint64_t>(
      motion.segmentCount(f.problem.start.data(), f.problem.goal.data(), ctx) + 1) * motion.checker().linkCount();
  EXPECT_GE(sections.linkChecks(0), 150u);
  EXPECT_LE(sections.linkChecks(0), 150u + one_segment);
  // With a floor that covers it, two workers finish it (one at a time; the other returns).
  ParallelSections ample(f.tree, f.planners, 10, 100000, 7);
  auto finisher = [&] {
    collision::CollisionContext own;
    for (int k = 0; k < 200 && !f.root().solved(); ++k)
      if (ample.run(0, f.root(), own, &stop)) solved.fetch_add(1);
  };
  std::thread c(finisher), d(finisher);
  c.join();
  d.join();
  EXPECT_GE(solved.load(), 1);
  expectValidSolution(f);
}

}  // namespace
}  // namespace fibtree
