// The authors' own scenario files load unchanged (tests against ../shared; skipped when absent).
#include <gtest/gtest.h>

#include <filesystem>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"

using namespace fibtree;
namespace fs = std::filesystem;

namespace {

const fs::path kReference = FIBTREE_REFERENCE_DIR;

std::vector<fs::path> referenceFiles(const std::string& set, const std::string& prefix) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(kReference / "scenarios" / set, ec))
    if (f.path().filename().string().rfind(prefix, 0) == 0) files.push_back(f.path());
  std::sort(files.begin(), files.end());
  return files;
}

#define SKIP_WITHOUT_REFERENCE()                                                                   \
  if (!fs::is_directory(kReference))                                                               \
  GTEST_SKIP() << "reference data absent (" << kReference << "): the authors' files are not checked"

struct Expect {
  std::string set, prefix;
  int robots, dof;
  int decomposition_nodes = 0;   ///< 0: the root and one node per robot
  int prioritization_nodes = 0;  ///< 0: one node per robot
};

class ReferenceFiles : public ::testing::TestWithParam<Expect> {};

TEST_P(ReferenceFiles, LoadUnchanged) {
  SKIP_WITHOUT_REFERENCE();
  const Expect e = GetParam();
  const auto files = referenceFiles(e.set, e.prefix);
  ASSERT_FALSE(files.empty()) << e.set << "/" << e.prefix;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const engine::Problem p = scenarios::loadFile(f.string());
    EXPECT_EQ(static_cast<int>(p.robots.size()), e.robots);
    EXPECT_EQ(p.space.dof(), e.dof);
    EXPECT_TRUE(p.makeChecker()->explainInvalid(p.start.data()).empty());
    EXPECT_TRUE(p.makeChecker()->explainInvalid(p.goal.data()).empty());
    const std::string name = f.filename().string();
    if (name.find("Decomposition") != std::string::npos && name.find("simplified") == std::string::npos) {
      EXPECT_EQ(p.tree.kindBelow(0), engine::FibrationKind::Parallel);
      EXPECT_EQ(p.tree.size(), e.decomposition_nodes ? e.decomposition_nodes : e.robots + 1);
    }
    if (name.find("Prioritization") != std::string::npos) {
      EXPECT_EQ(p.tree.size(), e.prioritization_nodes ? e.prioritization_nodes : e.robots);  // a chain
      EXPECT_EQ(p.tree.kindBelow(0), engine::FibrationKind::Sequential);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sets, ReferenceFiles,
                         ::testing::Values(Expect{"00_disks", "01_", 2, 4}, Expect{"00_disks", "02_", 3, 6},
                                           Expect{"00_disks", "03_", 2, 4}, Expect{"00_disks", "04_", 2, 4},
                                           Expect{"01_multirobots_easy", "01_MultiDisks_None", 8, 16},
                                           Expect{"01_multirobots_easy", "01_MultiDisks_Decomposition.", 8, 16},
                                           Expect{"01_multirobots_easy", "01_MultiDisks_Prioritization", 8, 16},
                                           Expect{"02_multirobots_hard", "01_CubeRobots", 8, 24},
                                           Expect{"01_multirobots_easy", "04_ReedsSheppSimple", 4, 12},
                                           // Robots from URDF and meshes; their trees also drop DoFs
                                           // (FRONTEND-NOTES 3.6, 3.7, 3.10-3.12 count the factors).
                                           Expect{"01_multirobots_easy", "02_DroneCoordination", 8, 32, 17, 16},
                                           Expect{"01_multirobots_easy", "03_MobileNavigation", 6, 60, 13, 12},
                                           Expect{"02_multirobots_hard", "02_Drones", 16, 96, 33, 32},
                                           Expect{"02_multirobots_hard", "03_MobileRobotForest", 4, 40, 9, 8},
                                           Expect{"02_multirobots_hard", "04_Warehouse", 5, 15}),
                         [](const auto& info) {
                           std::string s = info.param.set + "_" + info.param.prefix;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(ReferenceFiles, TheLargeToSmallPrioritizationPutsTheFirstStartOnTheLargestCube) {
  SKIP_WITHOUT_REFERENCE();
  const auto p = scenarios::loadFile(
      (kReference / "scenarios/02_multirobots_hard/01_CubeRobots_PrioritizationLargeToSmall.yaml").string());
  EXPECT_EQ(p.robots.front().name, "Robot8");
  EXPECT_EQ(p.tree.node(p.tree.size() - 1).robots.front().name, "Robot8");  // the chain's leaf
}

TEST(ReferenceFiles, TheMeshMazeSolvesWithAPathValidInTheMesh) {
  SKIP_WITHOUT_REFERENCE();
  const auto p = scenarios::loadFile((kReference / "scenarios/00_disks/04_DisksInMaze.yaml").string());
  engine::PlannerSettings settings;
  settings.seed = 2;
  settings.time_limit_s = 120;
  settings.use_scenario_overrides = false;
  const auto r = engine::solve(p, settings);
  ASSERT_TRUE(r.solved());
  const auto check = engine::checkPath(p, r.path);
  EXPECT_TRUE(check.valid) << check.reason;
}

}  // namespace

namespace {

// Every reference scenario of sets 00-02 solves unchanged with its meshes (decomposition and
// prioritization files; the flat _None files are the flat planners' benchmark). Minutes each with
// mesh-mesh checks, so the suite carries the slow label and CI skips it; the note records a run.
class ReferenceMeshSlow : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceMeshSlow, SolvesWithAPathValidAtThePlannersResolution) {
  SKIP_WITHOUT_REFERENCE();
  const fs::path file = kReference / "scenarios" / GetParam();
  const auto p = scenarios::loadFile(file.string());
  engine::PlannerSettings settings;
  settings.seed = 1;
  settings.time_limit_s = 600;
  settings.threads = 2;
  const auto r = engine::solve(p, settings);
  ASSERT_TRUE(r.solved()) << file << ": " << engine::toString(r.status) << " after " << r.time_s << " s";
  std::printf("[ solved   ] %s in %.2f s\n", GetParam().c_str(), r.time_s);
  // Mesh links are not grown by the safety margin, so the guarantee is the planner's resolution.
  const auto check = engine::checkPath(p, r.path, 0.001);
  EXPECT_TRUE(check.valid) << check.reason;
}

INSTANTIATE_TEST_SUITE_P(
    Sets, ReferenceMeshSlow,
    ::testing::Values("00_disks/04_DisksInMaze.yaml", "01_multirobots_easy/02_DroneCoordination_Decomposition.yaml",
                      "01_multirobots_easy/02_DroneCoordination_Prioritization.yaml",
                      "01_multirobots_easy/03_MobileNavigation_Decomposition.yaml",
                      "01_multirobots_easy/03_MobileNavigation_Prioritization.yaml",
                      "02_multirobots_hard/02_Drones_Decomposition.yaml",
                      "02_multirobots_hard/03_MobileRobotForest_Decomposition.yaml",
                      "02_multirobots_hard/03_MobileRobotForest_Prioritization.yaml",
                      "02_multirobots_hard/04_Warehouse_Decomposition.yaml",
                      "02_multirobots_hard/04_Warehouse_Prioritization.yaml"),
    [](const auto& info) {
      std::string s = info.param.substr(info.param.find('/') + 1);
      s = s.substr(0, s.find('.'));
      return s;
    });

}  // namespace
