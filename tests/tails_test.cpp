// Issue 13: the paper's mode stays the landed search, the tail remedies' claim on the case that
// stalled, the search trace, and path shortcutting (never invalid, never longer, off on request).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/engine/shortcut.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "cli_run.hpp"
#include "run_table.hpp"
#include "root_restarts.hpp"
#include "test_seed.hpp"

namespace {

using namespace fibtree;

// A built-in scenario, found as `fibtree solve NAME` finds it.
engine::Problem scenario(const std::string& name) { return scenarios::loadFile(scenarios::resolve(name)); }

constexpr std::uint64_t kCubeSwapSeed = 3;

engine::PlannerSettings oneThread(std::uint64_t seed) {
  engine::PlannerSettings s;
  s.planner = engine::PlannerKind::FibrationRrt;
  s.threads = 1;
  s.seed = seed;
  s.time_limit_s = 60;
  return s;
}

// What the landed search (commit 2247560) returned at one thread: `fibtree solve SCENARIO
// --threads 1 --seed S`, before any of issue 13's changes. The paper's mode must reproduce it bit
// for bit: iterations, every tree's size, and the path.
struct Landed {
  const char* scenario;
  std::uint64_t seed;
  std::uint64_t iterations, vertices;
  std::vector<std::uint64_t> node_vertices;
  std::size_t path_states;
  double path_length;
};

const Landed kLanded[] = {
    {"multi-disks-decomposition", 1, 9506, 4447, {110, 532, 521, 534, 594, 541, 662, 536, 417}, 10, 35.4882476798684},
    {"multi-disks-decomposition", 2, 14899, 6548, {268, 722, 734, 828, 689, 837, 905, 711, 854}, 14, 48.54702544768907},
    {"cube-robots-prioritization", 1, 796, 738, {32, 36, 41, 53, 175, 138, 127, 136}, 19, 156.23259023479895},
    {"cube-robots-prioritization", 2, 723, 646, {28, 44, 38, 82, 109, 124, 125, 96}, 20, 171.04238196696213},
    {"disks-in-crossing", 1, 445, 69, {69}, 27, 25.478917730638734},
};

TEST(PaperDefaults, OneThreadIsTheLandedSearchBitForBit) {
  for (const Landed& want : kLanded) {
    SCOPED_TRACE(std::string(want.scenario) + " seed " + std::to_string(want.seed));
    const engine::Problem problem = scenario(want.scenario);
    engine::PlannerSettings s = oneThread(want.seed);
    s.paper_defaults = true;
    const engine::Result r = engine::solve(problem, s);
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(r.iterations, want.iterations);
    EXPECT_EQ(r.vertices, want.vertices);
    ASSERT_EQ(r.nodes.size(), want.node_vertices.size());
    for (std::size_t i = 0; i < r.nodes.size(); ++i) EXPECT_EQ(r.nodes[i].vertices, want.node_vertices[i]) << "node " << i;
    EXPECT_EQ(r.path.size(), want.path_states);
    EXPECT_EQ(r.path_length, want.path_length);
    EXPECT_TRUE(r.raw_path.empty()) << "the paper's mode does not shortcut";
    EXPECT_EQ(r.root_restarts, 0);
  }
}

// The diagnosis (docs/DESIGN.md, "Search tails"): on airship-coordination's decomposition tree,
// seed 1, the root's section search fails on leaf paths that wander through the other airships'
// starts and goals, and restriction sampling around those paths then never gets the fleet to its
// goal; shortcut leaf paths (and the goal test of kept partial segments) let the section search
// through. A vertex budget (not the clock) makes it the same on every machine.
TEST(TailRemedies, SolveTheStalledAirshipSeedWithinABudgetThePapersModeCannot) {
  const engine::Problem problem = scenario("airship-coordination-decomposition");
  engine::PlannerSettings s = oneThread(1);
  s.max_vertices = 1000;  // per tree
  s.time_limit_s = 600;   // the vertex budget decides, not the clock (seconds on an idle core)
  s.simplify = false;
  s.paper_defaults = true;
  const engine::Result paper = engine::solve(problem, s);
  EXPECT_FALSE(paper.solved()) << "the paper's mode solved it in " << paper.vertices << " vertices";
  EXPECT_EQ(paper.status, engine::Status::VertexLimit);
  s.paper_defaults = false;
  const engine::Result remedied = engine::solve(problem, s);
  ASSERT_TRUE(remedied.solved()) << engine::toString(remedied.status);
  EXPECT_TRUE(engine::checkPath(problem, remedied.path).valid);
  EXPECT_LT(remedied.nodes[0].vertices, 1000u);
}

// The swap (docs/DESIGN.md, "Search tails"): cube-robots' leaf paths run through each other's
// starts (robot A's goal is robot D's start), so no robot order of the root's section search and
// no restriction around those paths gets the cubes past each other; the prioritized chain, whose
// nodes add one cube at a time and let it move anywhere while the others follow their plans,
// does. Within one vertex budget per tree (not the clock: the same on every machine) the paper's
// mode and the engine without the chain stall, the engine with it solves. The frontier's share is
// the paper's (1) throughout: at 16 the root alone solves the swap too (next test).
TEST(PrioritizedFallback, SolvesTheCubeSwapWithinABudgetThePapersModeAndTheRootAloneCannot) {
  const engine::Problem problem = scenario("cube-robots-decomposition");
  engine::PlannerSettings s = oneThread(kCubeSwapSeed);
  s.max_vertices = 3000;  // per tree
  s.time_limit_s = 600;   // the vertex budget decides, not the clock (10-30 s on this machine)
  s.simplify = false;
  s.unsolved_share = 1.0;
  s.paper_defaults = true;
  const engine::Result paper = engine::solve(problem, s);
  EXPECT_EQ(paper.status, engine::Status::VertexLimit) << "the paper's mode: " << engine::toString(paper.status);
  s.paper_defaults = false;
  s.fallback_after_iterations = 0;
  const engine::Result root_alone = engine::solve(problem, s);
  EXPECT_EQ(root_alone.status, engine::Status::VertexLimit) << "without the chain: " << engine::toString(root_alone.status);
  EXPECT_TRUE(root_alone.fallback_nodes.empty());
  s.fallback_after_iterations = engine::PlannerSettings{}.fallback_after_iterations;
  const engine::Result chained = engine::solve(problem, s);
  ASSERT_TRUE(chained.solved()) << engine::toString(chained.status);
  EXPECT_TRUE(engine::checkPath(problem, chained.path).valid);
  ASSERT_EQ(chained.fallback_nodes.size(), 7u) << "chain nodes of 8..2 cubes (the 1-cube node is the leaf itself)";
  EXPECT_EQ(chained.fallback_nodes[0].dimension, 24);
  EXPECT_EQ(chained.fallback_nodes[6].dimension, 6);
  std::uint64_t chain_iterations = 0;
  for (const auto& n : chained.fallback_nodes) chain_iterations += n.iterations;
  EXPECT_GT(chain_iterations, 0u);
}

// The chain's nodes plan the robot they add along the chain below (the prioritized section search,
// its hinted samples from that robot's own decomposition node) where Alg. 6's straight fiber move
// fails. airship-coordination-decomposition seed 4, whose root stalls (the test above the
// stall-trigger tests): within 700 vertices per tree the chain solves with them, and its plain
// RRT nodes do not.
TEST(PrioritizedFallback, PrioritizedSectionsSolveTheAirshipStallWithinABudgetTheChainsRrtCannot) {
  const engine::Problem problem = scenario("airship-coordination-decomposition");
  engine::PlannerSettings s = oneThread(4);
  s.max_vertices = 700;  // per tree
  s.time_limit_s = 600;  // the vertex budget decides, not the clock
  s.simplify = false;
  s.prioritized_sections = false;
  const engine::Result plain = engine::solve(problem, s);
  EXPECT_EQ(plain.status, engine::Status::VertexLimit) << "plain chain nodes: " << engine::toString(plain.status);
  s.prioritized_sections = true;
  const engine::Result prioritized = engine::solve(problem, s);
  ASSERT_TRUE(prioritized.solved()) << engine::toString(prioritized.status);
  EXPECT_TRUE(prioritized.solved_by_fallback);
  EXPECT_TRUE(engine::checkPath(problem, prioritized.path).valid);
  std::printf("seed 4: %llu iterations with prioritized chain sections; %llu without (vertex limit)\n",
              static_cast<unsigned long long>(prioritized.iterations), static_cast<unsigned long long>(plain.iterations));
}

// The frontier's share (settings.unsolved_share): once the cubes' leaves are solved the root is
// the one unsolved node, and at the paper's weight it gets a fifth of the iterations while its
// eight solved leaves keep growing. Weighted 16x, the root alone (no prioritized chain) gets the
// cubes past each other within the budget that it cannot meet at 1 (the test above).
TEST(UnsolvedShare, TheRootAloneSolvesTheCubeSwapWithinTheBudgetAtSixteenAndNotAtOne) {
  const engine::Problem problem = scenario("cube-robots-decomposition");
  engine::PlannerSettings s = oneThread(kCubeSwapSeed);
  s.max_vertices = 3000;  // per tree
  s.time_limit_s = 600;   // the vertex budget decides, not the clock
  s.simplify = false;
  s.fallback_after_iterations = 0;
  s.fallback_stall_iterations = 0;
  s.unsolved_share = 1.0;
  const engine::Result paper_weight = engine::solve(problem, s);
  EXPECT_EQ(paper_weight.status, engine::Status::VertexLimit) << engine::toString(paper_weight.status);
  s.unsolved_share = 16.0;
  const engine::Result frontier = engine::solve(problem, s);
  ASSERT_TRUE(frontier.solved()) << engine::toString(frontier.status);
  EXPECT_TRUE(frontier.fallback_nodes.empty());
  EXPECT_TRUE(engine::checkPath(problem, frontier.path).valid);
  std::printf("root alone: %llu iterations at 16x, %llu at 1x (vertex limit)\n",
              static_cast<unsigned long long>(frontier.iterations), static_cast<unsigned long long>(paper_weight.iterations));
}

// Free-running workers share the leaves with the chain (run under ThreadSanitizer by make
// test-tsan): whatever solves, the path is valid; the chain did run.
TEST(PrioritizedFallback, TwoFreeRunningThreadsShareTheLeavesWithTheChain) {
  const engine::Problem problem = scenario("cube-robots-decomposition");
  engine::PlannerSettings s = oneThread(fibtree::testing::testSeed(7));
  s.threads = 2;
  s.time_limit_s = 4;
  s.fallback_after_iterations = 1;  // the chain starts after the root's first quantum
  s.simplify = false;
  const engine::Result r = engine::solve(problem, s);
  ASSERT_FALSE(r.fallback_nodes.empty()) << engine::toString(r.status);
  if (r.solved()) {
    EXPECT_TRUE(engine::checkPath(problem, r.path).valid);
  } else {
    EXPECT_TRUE(r.status == engine::Status::Approximate || r.status == engine::Status::Timeout) << engine::toString(r.status);
  }
}

TEST(RootRestarts, LubySequence) {
  const std::uint64_t want[] = {1, 1, 2, 1, 1, 2, 4, 1, 1, 2, 1, 1, 2, 4, 8, 1};
  for (std::uint64_t i = 1; i <= 16; ++i) EXPECT_EQ(engine::detail::luby(i), want[i - 1]) << "i = " << i;
}

TEST(SearchTrace, WritesNodesSamplesSectionsAndEndWithoutChangingTheSearch) {
  const engine::Problem problem = scenario("multi-disks-decomposition");
  const std::string file = (std::filesystem::temp_directory_path() / "fibtree-trace-test.jsonl").string();
  engine::PlannerSettings s = oneThread(1);
  s.simplify = false;  // its budget is wall time; the search alone is a function of the seed
  const engine::Result plain = engine::solve(problem, s);
  s.trace_path = file;
  s.trace_interval_s = 0.001;
  const engine::Result traced = engine::solve(problem, s);
  ASSERT_TRUE(plain.solved());
  ASSERT_TRUE(traced.solved());
  EXPECT_EQ(traced.iterations, plain.iterations);
  EXPECT_EQ(traced.path, plain.path);
  std::ifstream in(file);
  std::string line;
  int nodes = 0, samples = 0, sections = 0, ends = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    const std::string kind = j.at("event");
    if (kind == "nodes") {
      ++nodes;
      EXPECT_EQ(j.at("nodes").size(), problem.robots.size() + 1);
    } else if (kind == "sample") {
      ++samples;
      ASSERT_EQ(j.at("nodes").size(), problem.robots.size() + 1);
      for (const auto& n : j.at("nodes")) {
        EXPECT_GE(n.at("acceptance").get<double>(), 0.0);
        EXPECT_LE(n.at("quanta_share").get<double>(), 1.0);
      }
      EXPECT_EQ(j.at("root").at("child_path_progress").size(), problem.robots.size());
    } else if (kind == "section") {
      ++sections;
    } else if (kind == "end") {
      ++ends;
      EXPECT_EQ(j.at("status"), "solved");
    }
  }
  EXPECT_EQ(nodes, 1);
  EXPECT_GE(samples, 2);
  EXPECT_GE(sections, 1);
  EXPECT_EQ(ends, 1);
  std::filesystem::remove(file);

  s.trace_path = "/nonexistent-folder/trace.jsonl";
  const engine::Result bad = engine::solve(problem, s);
  EXPECT_EQ(bad.status, engine::Status::InvalidInput);
  EXPECT_NE(bad.message.find("/nonexistent-folder/trace.jsonl"), std::string::npos) << bad.message;
}

// 1000 raw planner paths (RRT, robots crossing each other), each shortcut with its own seed and
// re-checked from scratch at 10x the planners' resolution: never invalid, never longer, same ends.
TEST(Shortcut, ThousandSeededPathsStayValidAtTenTimesFinerAndNeverGetLonger) {
  const std::uint64_t seed = fibtree::testing::testSeed(13);
  const engine::Problem problem = scenario("disks-in-crossing");
  double before = 0.0, after = 0.0;
  int shortened = 0;
  for (int k = 0; k < 1000; ++k) {
    engine::PlannerSettings s;
    s.planner = engine::PlannerKind::Rrt;
    s.seed = seed + static_cast<std::uint64_t>(k);
    s.simplify = false;
    const engine::Result raw = engine::solve(problem, s);
    ASSERT_TRUE(raw.solved()) << "seed " << s.seed;
    // The planners' own validator: grown robots (the safety margin) at the planners' resolution.
    std::vector<collision::RobotPlacement> placements;
    for (const auto& r : problem.robots) placements.push_back({r.model, r.state_offset});
    auto grown = std::make_shared<collision::ValidityChecker>(
        problem.space, problem.world,
        collision::inflateForResolution(problem.space, placements, s.motion_resolution_fraction, 1.0));
    const collision::MotionValidator motion(grown, s.motion_resolution_fraction);
    engine::ShortcutSettings shortcut;
    shortcut.seed = s.seed;
    shortcut.time_limit_s = 1e9;
    shortcut.max_attempts = 300;
    const engine::ShortcutResult r = engine::shortcutPath(motion, raw.path, shortcut);
    const engine::PathCheck check = engine::checkPath(problem, r.path, 0.0001);
    ASSERT_TRUE(check.valid) << "seed " << s.seed << ": " << check.reason;
    ASSERT_LE(r.length_after, r.length_before + 1e-12) << "seed " << s.seed;
    ASSERT_EQ(r.path.front(), raw.path.front());
    ASSERT_EQ(r.path.back(), raw.path.back());
    before += r.length_before;
    after += r.length_after;
    shortened += r.length_after < r.length_before;
  }
  std::printf("shortcut: 1000 paths, %d shortened, total length %.1f -> %.1f\n", shortened, before, after);
  EXPECT_GT(shortened, 900);  // RRT paths wander: nearly all get shorter
}

TEST(Shortcut, SolveShortensByDefaultAndNoSimplifyReturnsTheRawPath) {
  const engine::Problem problem = scenario("multi-disks-decomposition");
  engine::PlannerSettings s = oneThread(1);
  const engine::Result simplified = engine::solve(problem, s);
  s.simplify = false;
  const engine::Result raw = engine::solve(problem, s);
  ASSERT_TRUE(simplified.solved());
  ASSERT_TRUE(raw.solved());
  // The same search: the shortened result keeps the planner's path, which is the raw result's.
  EXPECT_EQ(simplified.raw_path, raw.path);
  EXPECT_TRUE(raw.raw_path.empty());
  EXPECT_EQ(raw.raw_path_length, raw.path_length);
  EXPECT_EQ(raw.simplify_time_s, 0.0);
  EXPECT_LT(simplified.path_length, simplified.raw_path_length);
  EXPECT_EQ(simplified.raw_path_length, raw.path_length);
  EXPECT_GT(simplified.simplify_time_s, 0.0);
  EXPECT_TRUE(engine::checkPath(problem, simplified.path).valid);
}

// The CLI: --no-simplify writes the planner's path (on a root-only tree the default search is the
// paper's, so --paper-defaults gives the same raw path), and the default run reports both lengths.
TEST(Shortcut, CliNoSimplifyWritesTheRawPathAndTheDefaultReportsBothLengths) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string raw = (dir / "fibtree-tails-raw.json").string(), paper = (dir / "fibtree-tails-paper.json").string(),
                    shortened = (dir / "fibtree-tails-short.json").string();
  const std::string common = "solve disks-in-crossing --seed 1 --threads 1 --quiet --output ";
  ASSERT_EQ(fibtree::testing::runCli(common + raw + " --no-simplify").exit_code, 0);
  ASSERT_EQ(fibtree::testing::runCli(common + paper + " --paper-defaults").exit_code, 0);
  ASSERT_EQ(fibtree::testing::runCli(common + shortened).exit_code, 0);
  auto load = [](const std::string& f) { return nlohmann::json::parse(std::ifstream(f)); };
  const auto a = load(raw), b = load(paper), c = load(shortened);
  EXPECT_EQ(a.at("path"), b.at("path"));
  EXPECT_EQ(a.at("raw_path_length"), a.at("path_length"));
  EXPECT_EQ(a.at("simplify_time_s"), 0.0);
  EXPECT_EQ(c.at("raw_path_length"), a.at("path_length"));
  EXPECT_LT(c.at("path_length").get<double>(), c.at("raw_path_length").get<double>());
  EXPECT_EQ(fibtree::testing::runCli("check disks-in-crossing " + shortened).exit_code, 0);
  EXPECT_EQ(fibtree::testing::runCli(common + raw + " --trace /nonexistent-folder/t.jsonl").exit_code, 2);
  for (const auto& f : {raw, paper, shortened}) std::filesystem::remove(f);
}

}  // namespace

namespace {

nlohmann::json readJson(const std::string& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

// Item 4 of issue 13: `fibtree solve` and `fibtree bench` run a built-in scenario with the same
// settings (its planner_settings, disks-in-crossing: range 1, goal bias 0.1), so the same seed
// does the same search, and both say which settings ran; `bench --planner-defaults` ignores
// them, and a command-line value wins over the file's.
TEST(Defaults, SolveAndBenchUseTheSameSettingsAndSaySo) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fibtree-defaults-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string json = (dir / "solve.json").string();
  const auto solve = fibtree::testing::runCli("solve disks-in-crossing --threads 1 --seed 3 --output " + json);
  ASSERT_EQ(solve.exit_code, 0) << solve.output;
  EXPECT_NE(solve.output.find("range 1 from the scenario file, goal bias 0.1 from the scenario file"), std::string::npos)
      << solve.output;
  const nlohmann::json solved = readJson(json);
  EXPECT_EQ(solved["range"].get<double>(), 1.0);
  EXPECT_EQ(solved["range_source"], "scenario");
  EXPECT_EQ(solved["goal_bias_source"], "scenario");

  const auto bench = fibtree::testing::runCli("bench disks-in-crossing --planners fibration-rrt --runs 1 --seed 3 --out " +
                                              (dir / "scenario").string());
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  EXPECT_NE(bench.output.find("range 1, goal bias 0.1"), std::string::npos) << bench.output;
  const auto rows = cli::readRuns((dir / "scenario" / "runs.csv").string());
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].range, 1.0);
  EXPECT_EQ(rows[0].goal_bias, 0.1);
  EXPECT_EQ(rows[0].iterations, solved["iterations"].get<std::uint64_t>()) << "the same seed, the same search";

  const auto defaults = fibtree::testing::runCli("bench disks-in-crossing --planners fibration-rrt --runs 1 --seed 3 "
                                                 "--planner-defaults --out " + (dir / "defaults").string());
  ASSERT_EQ(defaults.exit_code, 0) << defaults.output;
  const auto default_rows = cli::readRuns((dir / "defaults" / "runs.csv").string());
  ASSERT_EQ(default_rows.size(), 1u);
  const engine::Problem problem = scenario("disks-in-crossing");
  EXPECT_DOUBLE_EQ(default_rows[0].range, engine::defaults::kRangeShareOfExtent * problem.space.maxExtent());
  EXPECT_EQ(default_rows[0].goal_bias, engine::defaults::kGoalBias);

  const auto caller = fibtree::testing::runCli("solve disks-in-crossing --threads 1 --seed 3 --range 2");
  EXPECT_NE(caller.output.find("range 2 from the command line, goal bias 0.1 from the scenario file"), std::string::npos)
      << caller.output;
  fs::remove_all(dir);
}
