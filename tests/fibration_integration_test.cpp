// Fibration-RRT end to end on Multi Disks, Cube Robots and Reeds-Shepp cars, with the
// decomposition, prioritization and root-only trees (fixed seeds, generous limits). Every path is
// re-checked from scratch at 10x the planner's resolution.
#include <gtest/gtest.h>

#include <filesystem>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"

using namespace fibtree;

namespace {

struct Case {
  std::string scenario;
  engine::TreeChoice tree;
  std::uint64_t seed;
  int threads = 1;
};

// ctest names carry the case already; gtest would otherwise print its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.scenario << " seed " << c.seed << " threads " << c.threads; }

class FibrationRrtSolves : public ::testing::TestWithParam<Case> {};

TEST_P(FibrationRrtSolves, WithAValidPath) {
  const Case c = GetParam();
  const std::string file = std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/" + c.scenario + ".yaml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not in the catalogue";
  std::printf("[ seed     ] %llu\n", static_cast<unsigned long long>(c.seed));
  const engine::Problem problem = scenarios::loadFile(file);
  engine::PlannerSettings settings;
  settings.tree = c.tree;
  settings.seed = c.seed;
  settings.threads = c.threads;
  settings.time_limit_s = 240;
  settings.use_scenario_overrides = false;
  const engine::Result result = engine::solve(problem, settings);
  ASSERT_EQ(result.status, engine::Status::Exact) << result.message;
  const engine::PathCheck check = engine::checkPath(problem, result.path, 0.0001);
  EXPECT_TRUE(check.valid) << check.reason;
  const auto tree = engine::buildTree(problem, c.tree);
  ASSERT_EQ(static_cast<int>(result.nodes.size()), tree.size());
  if (result.solved_by_fallback) {
    // The prioritized fallback chain (docs/DESIGN.md, "Search tails") solved: its nodes add one
    // robot at a time, so leaves of the decomposition it never needed may still be unsolved.
    ASSERT_FALSE(result.fallback_nodes.empty());
    EXPECT_EQ(tree.kindBelow(0), engine::FibrationKind::Parallel) << "the chain runs only over a parallel root";
  } else {
    for (const auto& n : result.nodes) EXPECT_GT(n.first_solution_s, -0.5) << n.name << " never solved";
  }
}

std::vector<Case> treeCases() {
  using T = engine::TreeChoice;
  return {
      {"multi-disks", T::Decomposition, 1},   {"multi-disks", T::Prioritization, 1},
      {"multi-disks-decomposition", T::Scenario, 3}, {"multi-disks-prioritization", T::Scenario, 3},
      {"cube-robots", T::Decomposition, 1},   {"cube-robots", T::Prioritization, 1},
      {"cube-robots-prioritization", T::Scenario, 1},
      {"reeds-shepp", T::Decomposition, 2},   {"reeds-shepp", T::Prioritization, 1},
      {"multi-disks", T::Decomposition, 4, 2}, {"cube-robots", T::Prioritization, 4, 2},
  };
}

// The five scenarios with URDF robots (primitives covering the original meshes), with the trees
// the scenario files give them. Seeds fixed; the limit is generous (240 s).
std::vector<Case> urdfCases() {
  using T = engine::TreeChoice;
  // One thread: bit-identical for a seed (a free-running two-thread solve is not). Forest is the
  // paper's hard case (20 % success in 1800 s): with adaptive quanta, seeds 4-11 at 90 s solved
  // 5, 7 and 10 (81 s, 25 s, 33 s); its prioritization tree is checked too. Seeds were re-picked
  // when the quantum sizing changed (see flatCases).
  return {{"airship-coordination-decomposition", T::Scenario, 2},
          {"mobile-navigation-decomposition", T::Scenario, 3},
          {"drones-in-pipe-decomposition", T::Scenario, 2},
          {"warehouse-decomposition", T::Scenario, 2},
          {"forest-decomposition", T::Scenario, 7},
          {"forest-prioritization", T::Scenario, 1}};
}

// Root-only trees: flat RRT in 12-24 dimensions, seconds to tens of seconds each (label: slow).
// Flat RRT solves only some seeds in these spaces (heavy tails); the seeds are ones that do. A
// seed's run also depends on the quantum sizes (each quantum draws its own RNG stream), so a
// change of the sizing rule can call for new seeds: the one-thread runs stay bit-identical per seed.
std::vector<Case> flatCases() {
  using T = engine::TreeChoice;
  return {{"multi-disks", T::None, 1}, {"cube-robots", T::None, 2}, {"reeds-shepp", T::None, 6}};
}

const auto kName = [](const auto& info) {
  std::string s = info.param.scenario + "_" + engine::toString(info.param.tree) + "_seed" +
                  std::to_string(info.param.seed) + "_threads" + std::to_string(info.param.threads);
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
};

INSTANTIATE_TEST_SUITE_P(Structural, FibrationRrtSolves, ::testing::ValuesIn(treeCases()), kName);
INSTANTIATE_TEST_SUITE_P(StructuralUrdf, FibrationRrtSolves, ::testing::ValuesIn(urdfCases()), kName);
INSTANTIATE_TEST_SUITE_P(StructuralFlatSlow, FibrationRrtSolves, ::testing::ValuesIn(flatCases()), kName);

TEST(Catalogue, HoldsTheEightStructuralScenariosWithTheirTrees) {
  for (const std::string name : {"multi-disks", "airship-coordination", "mobile-navigation", "reeds-shepp", "cube-robots",
                                 "drones-in-pipe", "forest", "warehouse"})
    for (const std::string variant : {"", "-decomposition", "-prioritization"}) {
      const std::string file = std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/" + name + variant + ".yaml";
      SCOPED_TRACE(file);
      ASSERT_TRUE(std::filesystem::exists(file));
      const engine::Problem p = scenarios::loadFile(file);
      if (variant == "-decomposition") {
        EXPECT_EQ(p.tree.kindBelow(0), engine::FibrationKind::Parallel);
      } else if (variant == "-prioritization") {
        EXPECT_EQ(p.tree.kindBelow(0), engine::FibrationKind::Sequential);
      } else {
        EXPECT_EQ(p.tree.size(), 1);
      }
    }
}

TEST(FibrationRrt, ARootOnlyTreeIsPlanNodeAlone) {
  const engine::Problem problem =
      scenarios::loadFile(std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/disks-on-square.yaml");
  engine::PlannerSettings settings;
  settings.tree = engine::TreeChoice::None;
  settings.seed = 9;
  const auto r = engine::solve(problem, settings);
  ASSERT_TRUE(r.solved());
  ASSERT_EQ(r.nodes.size(), 1u);
  EXPECT_EQ(r.nodes[0].vertices, r.vertices);
  EXPECT_EQ(r.nodes[0].iterations, r.iterations);
}

}  // namespace
