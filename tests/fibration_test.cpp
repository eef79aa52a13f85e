// Fibration trees and Fibration-RRT's parts: the tree model and its maps, the scheduler's
// selection rules, restriction sampling, goals, and the path-section search.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "fibration_rrt.hpp"
#include "fibtree/scheduler/quantum_sizer.hpp"
#include "node_planner.hpp"
#include "node_planner_fixture.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scheduler/scheduler.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "restriction.hpp"
#include "section_search.hpp"
#include "test_seed.hpp"

using namespace fibtree;
using engine::FibrationKind;

namespace {

// Three disks of radius 0.5 in a 10 x 10 room with an optional wall; robot r has group r.
engine::Problem threeDisks(bool wall) {
  std::string text = "name: Three\n";
  text += wall ? "obstacles:\n  Wall: {type: box, position: [0, 0, 0], size: [0.4, 6, 1]}\n" : "obstacles: {}\n";
  text += R"(robots:
  All: {name: MultiRobot, robots: [A, B, C], root: True}
  A: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  B: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  C: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
problem:
  start: {type: joint, config: [-4, -3, -4, 0, -4, 3]}
  goal: {type: joint, config: [4, -3, 4, 0, 4, 3], threshold: 0.2}
)";
  return scenarios::loadText(text, "three-disks");
}

TEST(FibrationTree, BuildersMakeTheExpectedShapes) {
  const engine::Problem p = threeDisks(false);
  const auto none = engine::buildTree(p, engine::TreeChoice::None);
  EXPECT_EQ(none.size(), 1);
  const auto dec = engine::buildTree(p, engine::TreeChoice::Decomposition);
  ASSERT_EQ(dec.size(), 4);
  EXPECT_EQ(dec.kindBelow(0), FibrationKind::Parallel);
  for (int c = 1; c < 4; ++c) EXPECT_EQ(dec.node(c).space.dof(), 2);
  const auto pri = engine::buildTree(p, engine::TreeChoice::Prioritization);
  ASSERT_EQ(pri.size(), 3);
  EXPECT_EQ(pri.kindBelow(0), FibrationKind::Sequential);
  EXPECT_EQ(pri.node(1).space.dof(), 4);
  EXPECT_EQ(pri.node(2).space.dof(), 2);
  EXPECT_EQ(pri.node(2).robots[0].name, "A");  // robot 1 has the highest priority
  EXPECT_EQ(pri.fiberAxes(0), (std::vector<int>{4, 5}));
  EXPECT_NE(pri.describe().find("sequential"), std::string::npos);
  EXPECT_NE(dec.dot().find("digraph"), std::string::npos);
}

TEST(FibrationTree, ProjectThenLiftAndLiftThenProjectRoundTrip) {
  const engine::Problem p = threeDisks(false);
  spaces::Rng rng(fibtree::testing::testSeed());
  for (auto choice : {engine::TreeChoice::Decomposition, engine::TreeChoice::Prioritization}) {
    const auto tree = engine::buildTree(p, choice);
    for (int c = 1; c < tree.size(); ++c) {
      const int parent = tree.node(c).parent;
      const auto& ps = tree.node(parent).space;
      const auto& cs = tree.node(c).space;
      std::vector<double> a(ps.storageSize()), b(cs.storageSize()), a2(ps.storageSize()), b2(cs.storageSize());
      for (int trial = 0; trial < 100; ++trial) {
        ps.sampleUniform(rng, a.data());
        tree.project(c, a.data(), b.data());
        a2 = a;
        tree.insert(c, b.data(), a2.data());  // lift with the state's own fiber
        EXPECT_EQ(a2, a);
        cs.sampleUniform(rng, b.data());
        ps.sampleUniform(rng, a.data());
        tree.insert(c, b.data(), a.data());  // lift with a random fiber
        tree.project(c, a.data(), b2.data());
        EXPECT_EQ(b2, b);
      }
      // Composition: projecting from the root equals projecting edge by edge.
      std::vector<double> root(p.space.storageSize());
      p.space.sampleUniform(rng, root.data());
      std::vector<double> down = tree.projectFromRoot(parent, root.data()), child(cs.storageSize());
      tree.project(c, down.data(), child.data());
      EXPECT_EQ(child, tree.projectFromRoot(c, root.data()));
    }
  }
}

engine::NodeRobot robotOf(const engine::Problem& p, int r) {
  engine::NodeRobot nr{p.robots[r].name, p.robots[r].model, p.robots[r].space, {}};
  for (int i = 0; i < p.robots[r].space.storageSize(); ++i) nr.root_axes.push_back(p.robots[r].state_offset + i);
  return nr;
}

TEST(FibrationTree, RejectsBadTrees) {
  const engine::Problem p = threeDisks(false);
  {  // a robot in two branches of one parallel fibration
    auto t = p.rootOnlyTree();
    t.connect(0, t.addNode("A", {robotOf(p, 0)}));
    t.connect(0, t.addNode("AB", {robotOf(p, 0), robotOf(p, 1)}));
    t.connect(0, t.addNode("C", {robotOf(p, 2)}));
    EXPECT_THROW(t.finish(p.space.metric()), engine::TreeError);
  }
  {  // children of a parallel fibration that do not cover the parent
    auto t = p.rootOnlyTree();
    t.connect(0, t.addNode("A", {robotOf(p, 0)}));
    t.connect(0, t.addNode("B", {robotOf(p, 1)}));
    EXPECT_THROW(t.finish(p.space.metric()), engine::TreeError);
  }
  {  // a child with coordinates its parent does not have
    auto t = p.rootOnlyTree();
    const int ab = t.addNode("AB", {robotOf(p, 0), robotOf(p, 1)});
    t.connect(0, ab);
    t.connect(ab, t.addNode("C", {robotOf(p, 2)}));
    EXPECT_THROW(t.finish(p.space.metric()), engine::TreeError);
  }
  {  // a node not reachable from the root
    auto t = p.rootOnlyTree();
    t.addNode("A", {robotOf(p, 0)});
    EXPECT_THROW(t.finish(p.space.metric()), engine::TreeError);
  }
  {  // a cycle: the second parent is refused
    auto t = p.rootOnlyTree();
    const int ab = t.addNode("AB", {robotOf(p, 0), robotOf(p, 1)});
    const int a = t.addNode("A", {robotOf(p, 0)});
    t.connect(0, ab);
    t.connect(ab, a);
    EXPECT_THROW(t.connect(a, ab), engine::TreeError);
  }
}

TEST(Scheduler, ImportanceFallsWithSamplingDensity) {
  EXPECT_DOUBLE_EQ(scheduler::Scheduler::importance(0, 2), 1.0);
  EXPECT_DOUBLE_EQ(scheduler::Scheduler::importance(100, 2), 1.0 / 11.0);
  EXPECT_DOUBLE_EQ(scheduler::Scheduler::importance(1000, 3), 1.0 / 11.0);
  EXPECT_GT(scheduler::Scheduler::importance(100, 16), scheduler::Scheduler::importance(100, 2));
}

// root(0) <- {1, 2} parallel; 2 <- 3 sequential.
std::vector<scheduler::WorkItem> fakeTree() { return {{-1, 4}, {0, 2}, {0, 2}, {2, 1}}; }

TEST(Scheduler, GivesEqualImportanceEqualIterationsWhateverTheQuantumSize) {
  // Two active leaves (1 and 3) of equal importance, quanta of 4 and 40 iterations: leaf 1 must be
  // selected about 10x as often, so that both get the same share of iterations.
  scheduler::Scheduler s(fakeTree());
  s.setVertexCount(1, 2500);  // dimension 2: 1 / (2500^(1/2) + 1)
  s.setVertexCount(3, 50);    // dimension 1: 1 / (50 + 1), the same
  s.setQuantumIterations(1, 4);
  s.setQuantumIterations(3, 40);
  spaces::Rng rng(fibtree::testing::testSeed(8));
  std::map<int, double> iterations;
  for (int k = 0; k < 200000; ++k) {
    const int node = s.select(rng);
    ASSERT_TRUE(node == 1 || node == 3);
    iterations[node] += node == 1 ? 4 : 40;
  }
  EXPECT_NEAR(iterations[1] / iterations[3], 1.0, 0.05);
}

TEST(Scheduler, UnsolvedShareMultipliesTheFrontiersWeightOnly) {
  // Leaf 3 solved, so node 2 (its parent) and leaf 1 are the unsolved frontier and leaf 3 keeps
  // growing. Equal importance everywhere: with a factor of 8 the unsolved nodes are drawn 8x as
  // often as the solved one; with 1 (the paper's criterion) as often.
  for (double factor : {1.0, 8.0}) {
    scheduler::Scheduler s(fakeTree());
    s.setUnsolvedShare(factor);
    s.setVertexCount(1, 2500);  // dimension 2: 1 / (2500^(1/2) + 1)
    s.setVertexCount(2, 2500);
    s.setVertexCount(3, 50);    // dimension 1: 1 / (50 + 1), the same
    ASSERT_TRUE(s.markSolved(3));
    spaces::Rng rng(fibtree::testing::testSeed(9));
    std::map<int, double> drawn;
    for (int k = 0; k < 200000; ++k) ++drawn[s.select(rng)];
    EXPECT_EQ(drawn.count(0), 0u);  // not active
    EXPECT_NEAR(drawn[1] / drawn[3], factor, 0.05 * factor) << factor;
    EXPECT_NEAR(drawn[2] / drawn[3], factor, 0.05 * factor) << factor;
  }
}

TEST(Scheduler, ActivatesAParentExactlyWhenAllItsChildrenAreSolved) {
  scheduler::Scheduler s(fakeTree());
  EXPECT_TRUE(s.isActive(1));
  EXPECT_TRUE(s.isActive(3));
  EXPECT_FALSE(s.isActive(2));
  EXPECT_FALSE(s.isActive(0));
  EXPECT_TRUE(s.markSolved(3));
  EXPECT_TRUE(s.isActive(2));
  EXPECT_FALSE(s.isActive(0));
  EXPECT_TRUE(s.markSolved(1));
  EXPECT_FALSE(s.isActive(0));  // node 2 is active but unsolved
  EXPECT_FALSE(s.markSolved(1));  // only once
  EXPECT_TRUE(s.markSolved(2));
  EXPECT_TRUE(s.isActive(0));
}

TEST(Scheduler, SkipsASolvedNodeWhileItsSiblingsAreUnsolved) {
  scheduler::Scheduler s(fakeTree());
  s.markSolved(1);
  EXPECT_FALSE(s.selectable(1));  // sibling 2 is not solved
  EXPECT_TRUE(s.selectable(3));
  spaces::Rng rng(1);
  for (int k = 0; k < 1000; ++k) EXPECT_EQ(s.select(rng), 3);
  s.markSolved(3);
  s.markSolved(2);
  EXPECT_TRUE(s.selectable(1));  // all siblings solved: it may grow again
}

TEST(Scheduler, SelectsEveryActiveNodeAgainAndAgainInALongRun) {
  scheduler::Scheduler s(fakeTree());
  s.markSolved(3);
  s.markSolved(1);
  s.markSolved(2);
  // Trees grow at different speeds (10 vertices a pick); the exponential importance never
  // reaches zero, so every node keeps coming back: each of ten late windows sees every node.
  spaces::Rng rng(fibtree::testing::testSeed());
  std::vector<std::uint64_t> vertices{0, 0, 0, 0};
  auto pick = [&] {
    const int n = s.select(rng);
    vertices[n] += 10;
    s.setVertexCount(n, vertices[n]);
    return n;
  };
  for (int k = 0; k < 100000; ++k) ASSERT_GE(pick(), 0);
  for (int window = 0; window < 10; ++window) {
    std::set<int> seen;
    for (int k = 0; k < 20000; ++k) seen.insert(pick());
    EXPECT_EQ(seen.size(), 4u) << "window " << window;
  }
}

TEST(Scheduler, RunsQuantaUntilStoppedAndPassesWorkerExceptionsOn) {
  scheduler::Scheduler s(fakeTree());
  scheduler::StopToken stop;
  std::atomic<int> quanta{0};
  s.run(2, 7, stop, [&](int node, std::uint64_t, int) {
    if (++quanta > 500) stop.requestStop(scheduler::StopReason::Solved);
    if (quanta > 50) s.markSolved(node);
  });
  EXPECT_GT(quanta.load(), 500);
  scheduler::Scheduler t(fakeTree());
  scheduler::StopToken stop2;
  EXPECT_THROW(t.run(2, 7, stop2, [&](int, std::uint64_t, int) { throw std::runtime_error("boom"); }),
               std::runtime_error);
  EXPECT_EQ(stop2.reason(), scheduler::StopReason::Error);
}

// A node planner for node `i` of `tree`, with a ball goal of the projected root goal.
std::unique_ptr<engine::NodePlanner> makePlanner(const engine::Problem& p, const engine::FibrationTree& tree, int i,
                                                 double threshold) {
  return fibtree::testing::makeNodePlanner(p, tree, i, threshold, /*stop_when_solved=*/false);
}

// ---- adaptive quantum size ------------------------------------------------------------------

using scheduler::QuantumMode;
using scheduler::QuantumSettings;
using scheduler::QuantumSizer;

QuantumSizer::Work proxyWork(std::uint64_t iterations, std::uint64_t checks, std::uint64_t distances) {
  return {.iterations = iterations, .state_checks = checks, .distance_evaluations = distances, .elapsed_ns = 0};
}

QuantumSizer::Work timedWork(std::uint64_t iterations, std::uint64_t ns) {
  return {.iterations = iterations, .state_checks = 0, .distance_evaluations = 0, .elapsed_ns = ns};
}

TEST(QuantumSizer, GrowsForCheapNodesAndShrinksForExpensiveOnesFromTheWorkCounters) {
  QuantumSizer sizer({1.0, 1.0, 8.0}, QuantumMode::Proxy);
  const std::uint64_t initial = sizer.settings().initial;
  for (int node = 0; node < 3; ++node) EXPECT_EQ(sizer.iterations(node), initial);
  for (int q = 0; q < 20; ++q) {
    sizer.record(0, proxyWork(sizer.iterations(0), sizer.iterations(0) * 1, sizer.iterations(0) * 10));     // cheap
    sizer.record(1, proxyWork(sizer.iterations(1), sizer.iterations(1) * 300, sizer.iterations(1) * 400));  // costly
    sizer.record(2, proxyWork(sizer.iterations(2), sizer.iterations(2) * 1, sizer.iterations(2) * 10));     // 8 robots
  }
  EXPECT_GT(sizer.iterations(0), initial);
  EXPECT_LT(sizer.iterations(1), initial);
  // The same counts on a node of 8 robots: every check tests 8 robots.
  EXPECT_LT(sizer.iterations(2), sizer.iterations(0));
  // K * cost per iteration lands on the target once the average has settled.
  const auto& st = sizer.settings();
  const double cheap_cost = 1.0 + 10 * st.units_per_distance + st.units_per_iteration;
  EXPECT_NEAR(static_cast<double>(sizer.iterations(0)) * cheap_cost, st.target_units, cheap_cost);
}

TEST(QuantumSizer, FollowsWallTimeAndStaysWithinItsBounds) {
  QuantumSettings settings;
  settings.min = 2;
  settings.initial = 16;
  settings.max = 300;
  QuantumSizer sizer({1.0, 1.0, 1.0}, QuantumMode::WallTime, settings);
  for (int q = 0; q < 40; ++q) {
    sizer.record(0, timedWork(sizer.iterations(0), sizer.iterations(0) * 50));         // 50 ns per iteration
    sizer.record(1, timedWork(sizer.iterations(1), sizer.iterations(1) * 2'000'000));  // 2 ms per iteration
    sizer.record(2, timedWork(sizer.iterations(2), sizer.iterations(2) * 5'000));      // 5 us per iteration
  }
  EXPECT_EQ(sizer.iterations(0), 300u);  // would be 1500: clamped to max
  EXPECT_EQ(sizer.iterations(1), 2u);    // would be 0: clamped to min
  EXPECT_EQ(sizer.iterations(2), 15u);   // 75 us / 5 us
  // Random costs over six orders of magnitude never leave [min, max].
  spaces::Rng rng(fibtree::testing::testSeed(31));
  for (int q = 0; q < 10000; ++q) {
    const int node = static_cast<int>(rng.below(3));
    const std::uint64_t k = sizer.iterations(node);
    sizer.record(node, timedWork(k, static_cast<std::uint64_t>(k * std::pow(10.0, rng.uniform(0, 6)))));
    ASSERT_GE(sizer.iterations(node), settings.min) << "quantum " << q;
    ASSERT_LE(sizer.iterations(node), settings.max) << "quantum " << q;
  }
}

TEST(QuantumSizer, OnePreemptedQuantumDoesNotCollapseK) {
  QuantumSizer sizer({1.0}, QuantumMode::WallTime);
  for (int q = 0; q < 20; ++q) sizer.record(0, timedWork(sizer.iterations(0), sizer.iterations(0) * 2'000));
  const std::uint64_t settled = sizer.iterations(0);  // 75 us / 2 us
  EXPECT_NEAR(static_cast<double>(settled), 37.5, 1.0);
  sizer.record(0, timedWork(settled, 20'000'000));  // descheduled for 20 ms in the middle
  EXPECT_GT(sizer.iterations(0), settled / 2);
}

TEST(QuantumSizer, FixedModeAndEmptyQuantaLeaveKAlone) {
  QuantumSizer fixed({1.0}, QuantumMode::Fixed);
  fixed.record(0, proxyWork(16, 100000, 0));
  EXPECT_EQ(fixed.iterations(0), fixed.settings().initial);
  QuantumSizer proxy({1.0}, QuantumMode::Proxy);
  proxy.record(0, proxyWork(0, 0, 0));
  EXPECT_EQ(proxy.iterations(0), proxy.settings().initial);
  QuantumSettings bad;
  bad.min = 32;
  bad.initial = 16;
  EXPECT_THROW(QuantumSizer({1.0}, QuantumMode::Proxy, bad), std::invalid_argument);
  EXPECT_THROW(QuantumSizer({}, QuantumMode::Proxy), std::invalid_argument);
  EXPECT_THROW(QuantumSizer({-1.0}, QuantumMode::Proxy), std::invalid_argument);
}

TEST(QuantumSizer, ConcurrentRecordsKeepKWithinBounds) {
  QuantumSizer sizer({1.0, 1.0}, QuantumMode::WallTime);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (int q = 0; q < 20000; ++q) {
        const int node = q & 1;
        const std::uint64_t k = sizer.iterations(node);
        sizer.record(node, timedWork(k, k * (node ? 100 : 100000) * (t + 1)));
      }
    });
  for (auto& th : threads) th.join();
  for (int node = 0; node < 2; ++node) {
    EXPECT_GE(sizer.iterations(node), sizer.settings().min);
    EXPECT_LE(sizer.iterations(node), sizer.settings().max);
  }
  EXPECT_GT(sizer.iterations(1), sizer.iterations(0));
}

// Real nodes: two disks with closed-form checks against eight FCL cubes, quanta fed through the
// proxy as the engine does. K must come out larger for the cheap node, and identical on a rerun
// (the proxy reads counters, never the clock).
std::vector<std::uint64_t> proxyQuantaOf(const engine::Problem& p, int quanta) {
  const engine::FibrationTree tree = engine::buildTree(p, engine::TreeChoice::None);
  auto planner = makePlanner(p, tree, 0, 0.0);  // threshold 0: keeps growing
  QuantumSizer sizer({static_cast<double>(p.robots.size())}, QuantumMode::Proxy);
  spaces::Rng rng(5);
  collision::CollisionContext ctx;
  engine::ExtendScratch scratch;
  scratch.fit(p.space.storageSize(), p.space.storageSize());
  scheduler::StopToken stop;
  std::vector<std::uint64_t> ks;
  for (int q = 0; q < quanta; ++q) {
    const std::uint64_t checks = ctx.state_checks, distances = scratch.distance_evaluations;
    const std::uint64_t ran = planner->expand(sizer.iterations(0), rng, ctx, scratch, stop);
    sizer.record(0, proxyWork(ran, ctx.state_checks - checks, scratch.distance_evaluations - distances));
    ks.push_back(sizer.iterations(0));
  }
  return ks;
}

TEST(QuantumSizer, RealNodesGetLargerQuantaWhenTheirIterationsAreCheaper) {
  const auto load = [](const char* name) {
    return scenarios::loadFile(std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/" + name + ".yaml");
  };
  const engine::Problem disks = load("disks-on-square"), cubes = load("cube-robots");
  const auto cheap = proxyQuantaOf(disks, 30), costly = proxyQuantaOf(cubes, 30);
  EXPECT_GT(cheap.back(), costly.back());
  EXPECT_EQ(proxyQuantaOf(disks, 30), cheap);
  EXPECT_EQ(proxyQuantaOf(cubes, 30), costly);
}

// Solves a leaf with a straight segment to its goal (free in these worlds).
void solveStraight(engine::NodePlanner& leaf, const std::vector<double>& goal) {
  collision::CollisionContext ctx;
  bool reached = false;
  leaf.addChain(0, {goal}, ctx, &reached);
  ASSERT_TRUE(reached);
}

TEST(RestrictionSampling, SamplesLieInTheRestriction) {
  const engine::Problem p = threeDisks(false);
  const auto tree = engine::buildTree(p, engine::TreeChoice::Prioritization);
  auto leaf = makePlanner(p, tree, 2, 0.1);
  solveStraight(*leaf, tree.projectFromRoot(2, p.goal.data()));
  engine::PlannerSettings settings;
  const engine::detail::RestrictionSampler sampler(tree, 1, {leaf.get()}, settings);
  spaces::Rng rng(fibtree::testing::testSeed());
  const auto& node_space = tree.node(1).space;
  std::vector<double> q(node_space.storageSize()), base(2), scratch(4);
  const auto* path = leaf->solution();
  ASSERT_NE(path, nullptr);
  for (int k = 0; k < 2000; ++k) {
    sampler.sample(rng, q.data(), scratch.data());
    tree.project(2, q.data(), base.data());
    // The base part is within the path radius of the base path or the perturbation of a vertex.
    double nearest = 1e9;
    for (int s = 0; s <= 1000; ++s) {
      std::vector<double> on(2);
      path->at(leaf->space(), s / 1000.0, on.data());
      nearest = std::min(nearest, leaf->space().distance(base.data(), on.data()));
    }
    for (std::size_t v = 0; v < leaf->vertices(); ++v)
      nearest = std::min(nearest, leaf->space().distance(base.data(), leaf->store().state(static_cast<engine::VertexId>(v))));
    EXPECT_LE(nearest, settings.path_radius + 1e-3);
    EXPECT_TRUE(node_space.satisfiesBounds(q.data()));
  }
}

TEST(Goals, TopDownProjectsTheRootGoalAndBottomUpLiftsTheChildren) {
  const engine::Problem p = threeDisks(false);
  const auto tree = engine::buildTree(p, engine::TreeChoice::Decomposition);
  for (int c = 1; c < 4; ++c)
    EXPECT_EQ(tree.projectFromRoot(c, p.goal.data()),
              (std::vector<double>{p.goal[2 * (c - 1)], p.goal[2 * (c - 1) + 1]}));
  std::vector<std::unique_ptr<engine::NodePlanner>> leaves;
  std::vector<const engine::NodePlanner*> children;
  for (int c = 1; c < 4; ++c) {
    leaves.push_back(makePlanner(p, tree, c, 0.1));
    children.push_back(leaves.back().get());
  }
  const engine::detail::LiftableGoal goal(tree, 0, children, p.goal, 0.1, nullptr);
  std::vector<double> q = p.goal;
  EXPECT_TRUE(goal.satisfied(q.data()));
  q[0] += 0.09;  // robot A within its child's 0.1
  EXPECT_TRUE(goal.satisfied(q.data()));
  q[3] -= 0.2;  // robot B outside its child's goal
  EXPECT_FALSE(goal.satisfied(q.data()));
  EXPECT_NEAR(goal.distance(q.data()), 0.1, 1e-12);
  // Goal samples lift what the children reached.
  solveStraight(*leaves[0], {4.05, -3.0});
  std::vector<double> sample(6);
  spaces::Rng rng(1);
  goal.sampleGoal(rng, sample.data());
  EXPECT_DOUBLE_EQ(sample[0], 4.05);
  EXPECT_TRUE(goal.satisfied(sample.data()));
}

TEST(Goals, BottomUpSolvesAndEndsInTheUsersGoalRegion) {
  const engine::Problem p = threeDisks(true);
  for (auto choice : {engine::TreeChoice::Decomposition, engine::TreeChoice::Prioritization}) {
    engine::PlannerSettings settings;
    settings.tree = choice;
    settings.goal_mode = engine::GoalMode::BottomUp;
    settings.seed = 5;
    settings.time_limit_s = 60;
    const auto r = engine::solve(p, settings);
    ASSERT_TRUE(r.solved()) << engine::toString(choice);
    EXPECT_TRUE(engine::checkPath(p, r.path).valid);
  }
}

struct SectionFixture {
  engine::Problem problem;
  engine::FibrationTree tree;
  std::vector<std::unique_ptr<engine::NodePlanner>> planners;
  engine::PlannerSettings settings;
  spaces::Rng rng{3};
  collision::CollisionContext ctx;

  SectionFixture(engine::Problem p, engine::TreeChoice choice) : problem(std::move(p)), tree(engine::buildTree(problem, choice)) {
    planners.resize(tree.size());
    for (int i = tree.size() - 1; i >= 0; --i) planners[i] = makePlanner(problem, tree, i, i == 0 ? problem.goal_threshold : 0.1);
  }
  engine::detail::SectionSearch search(int node) {
    std::vector<const engine::NodePlanner*> children;
    for (int c : tree.node(node).children) children.push_back(planners[c].get());
    return engine::detail::SectionSearch{tree, node, *planners[node], children, settings, rng, ctx};
  }
};

TEST(SectionSearch, ParallelReturnsTheSynchronisedSectionWhenItIsFree) {
  SectionFixture f(threeDisks(false), engine::TreeChoice::Decomposition);
  for (int c = 1; c < 4; ++c) solveStraight(*f.planners[c], f.tree.projectFromRoot(c, f.problem.goal.data()));
  EXPECT_TRUE(f.search(0).run());
  EXPECT_TRUE(f.planners[0]->solved());
  // The three straight paths merged at the same parameter: start plus one state (then done).
  const auto path = f.planners[0]->path();
  EXPECT_EQ(path.size(), 2u);
  EXPECT_EQ(path.back(), f.problem.goal);
}

TEST(SectionSearch, SequentialInterpolatesAndStopsAtTheFirstInvalidState) {
  // Free: the fiber-first section reaches the goal.
  SectionFixture free_case(threeDisks(false), engine::TreeChoice::Prioritization);
  solveStraight(*free_case.planners[2], free_case.tree.projectFromRoot(2, free_case.problem.goal.data()));
  EXPECT_TRUE(free_case.search(1).run());
  // Blocked: A drives (-4,-3) -> (4,-3); B starts at (0,-3) and ends at (2,-3), on A's way both times,
  // so neither the fiber-first nor the fiber-last section gets through.
  engine::Problem blocked = threeDisks(false);
  blocked.start[2] = 0.0;
  blocked.start[3] = -3.0;
  blocked.goal[2] = 2.0;
  blocked.goal[3] = -3.0;
  SectionFixture f(blocked, engine::TreeChoice::Prioritization);
  f.settings.side_step_branching = 0;  // look at the plain sections alone
  solveStraight(*f.planners[2], f.tree.projectFromRoot(2, f.problem.goal.data()));
  EXPECT_FALSE(f.search(1).run());
  // Every vertex the sections added is valid, and the tree holds the valid prefix only.
  const auto& store = f.planners[1]->store();
  ASSERT_GT(store.size(), 1u);
  const auto& checker = f.planners[1]->motion().checker();
  for (std::size_t v = 0; v < store.size(); ++v)
    EXPECT_TRUE(checker.explainInvalid(store.state(static_cast<engine::VertexId>(v))).empty());
  // A never got past B: with B at (0,-3) A stays left of -1, with B at (2,-3) left of 1; and
  // both sections added their valid prefixes (states with A moved along its path).
  int with_b_at_start = 0, with_b_at_goal = 0;
  for (std::size_t v = 1; v < store.size(); ++v) {
    const double* s = store.state(static_cast<engine::VertexId>(v));
    if (s[2] == 0.0 && s[3] == -3.0) {
      EXPECT_LE(s[0], -1.0);
      ++with_b_at_start;
    }
    if (s[2] == 2.0 && s[3] == -3.0) {
      EXPECT_LE(s[0], 1.0);
      ++with_b_at_goal;
    }
  }
  EXPECT_GT(with_b_at_start, 0);
  EXPECT_GT(with_b_at_goal, 0);
}

TEST(SectionSearch, RespectsThePermutationBound) {
  SectionFixture f(threeDisks(false), engine::TreeChoice::Decomposition);
  auto s = f.search(0);
  const auto three = s.permutations(3);
  EXPECT_EQ(three.size(), 6u);  // 3! < 10
  EXPECT_EQ(std::set<std::vector<int>>(three.begin(), three.end()).size(), 6u);
  EXPECT_EQ(three.front(), (std::vector<int>{0, 1, 2}));
  const auto eight = s.permutations(8);
  EXPECT_EQ(eight.size(), 10u);
  EXPECT_EQ(std::set<std::vector<int>>(eight.begin(), eight.end()).size(), 10u);
  f.settings.max_permutations = 4;
  EXPECT_EQ(f.search(0).permutations(3).size(), 4u);
}

}  // namespace
