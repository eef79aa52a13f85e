// Bad input reaches the user as exit code 2 and one line naming the file and the field.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using fibtree::testing::CliRun;
using fibtree::testing::runCli;

// A valid two-disk scenario; tests break one piece of it at a time.
const char* kValid = R"(name: Probe
obstacles:
  Wall: {type: box, position: [0, 0, 0], size: [1, 1, 1]}
robots:
  Pair: {name: MultiRobot, robots: [A, B], root: True}
  A: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  B: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
problem:
  start: {type: joint, config: [-3, -3, 3, 3]}
  goal: {type: joint, config: [3, -3, -3, 3]}
)";

class BadInput : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("fibtree-bad-input-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml");
    std::ofstream(file) << text;
    return file.string();
  }
  static std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
  void expectBadInput(const std::string& args, const std::string& must_mention_1, const std::string& must_mention_2 = "") {
    const CliRun run = runCli(args);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(must_mention_1), std::string::npos) << run.output;
    if (!must_mention_2.empty()) {
      EXPECT_NE(run.output.find(must_mention_2), std::string::npos) << run.output;
    }
    // One line: the message, nothing else.
    EXPECT_LE(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  }
};

TEST_F(BadInput, TheValidProbeSolves) {
  const CliRun run = runCli("solve " + write(kValid) + " --time-limit 20 --seed 1 --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST_F(BadInput, MissingFile) { expectBadInput("solve /nonexistent/scenario.yaml", "/nonexistent/scenario.yaml"); }

TEST_F(BadInput, UnknownBuiltInName) { expectBadInput("solve no-such-scenario", "no-such-scenario", "fibtree list"); }

TEST_F(BadInput, YamlSyntaxError) {
  const std::string f = write(replace(kValid, "name: Probe", "name: [Probe"));
  expectBadInput("solve " + f, f, "line");
}

TEST_F(BadInput, UnknownRobotType) {
  const std::string f = write(replace(kValid, "A: {name: DiskRobot", "A: {name: HoverBoard"));
  expectBadInput("solve " + f, f, "robots.A.name");
}

TEST_F(BadInput, UnknownObstacleType) {
  const std::string f = write(replace(kValid, "type: box", "type: pyramid"));
  expectBadInput("solve " + f, f, "obstacles.Wall.type");
}

TEST_F(BadInput, MissingRequiredField) {
  const std::string f = write(replace(kValid, "lower_limits: [-5, -5], upper_limits: [5, 5]}\n  B", "upper_limits: [5, 5]}\n  B"));
  expectBadInput("solve " + f, f, "robots.A.lower_limits");
}

TEST_F(BadInput, MissingProblem) {
  std::string text = kValid;
  text = text.substr(0, text.find("problem:"));
  const std::string f = write(text);
  expectBadInput("solve " + f, f, "problem");
}

TEST_F(BadInput, StartOfTheWrongLength) {
  const std::string f = write(replace(kValid, "[-3, -3, 3, 3]", "[-3, -3, 3]"));
  expectBadInput("solve " + f, f, "problem.start.config");
}

TEST_F(BadInput, GoalOfTheWrongLength) {
  const std::string f = write(replace(kValid, "[3, -3, -3, 3]", "[3, -3, -3, 3, 0]"));
  expectBadInput("solve " + f, f, "problem.goal.config");
}

TEST_F(BadInput, StartInCollision) {
  const std::string f = write(replace(kValid, "[-3, -3, 3, 3]", "[0.2, 0, 3, 3]"));
  expectBadInput("solve " + f, f, "problem.start.config");
}

TEST_F(BadInput, GoalRobotsOverlap) {
  const std::string f = write(replace(kValid, "[3, -3, -3, 3]", "[3, 3, 3, 3.2]"));
  expectBadInput("solve " + f, f, "problem.goal.config");
}

TEST_F(BadInput, StartOutOfBounds) {
  const std::string f = write(replace(kValid, "[-3, -3, 3, 3]", "[-7, -3, 3, 3]"));
  expectBadInput("solve " + f, f, "problem.start.config");
}

TEST_F(BadInput, NonNumericValue) {
  const std::string f = write(replace(kValid, "radius: 0.5, lower", "radius: wide, lower"));
  expectBadInput("solve " + f, f, "robots.A.radius");
}

TEST_F(BadInput, NegativeTimeLimit) { expectBadInput("solve " + write(kValid) + " --time-limit -1", "--time-limit"); }

TEST_F(BadInput, NonNumericTimeLimit) { expectBadInput("solve " + write(kValid) + " --time-limit soon", "--time-limit"); }

// Every numeric option states its range; a value outside it is one line naming the option.
TEST_F(BadInput, OptionsOutsideTheirRange) {
  const std::string f = write(kValid);
  for (const char* option : {"--threads 0", "--threads -2", "--threads 1.5", "--range 0", "--range -1", "--range nan",
                             "--goal-bias 1.5", "--goal-bias -0.1", "--max-vertices 0", "--max-memory 0",
                             "--max-memory -10", "--max-memory lots", "--max-memory inf", "--time-limit nan"}) {
    SCOPED_TRACE(option);
    const std::string name = std::string(option).substr(0, std::string(option).find(' '));
    expectBadInput("solve " + f + " " + option, name);
  }
}

TEST_F(BadInput, UnknownGoalModeAndSelector) {
  expectBadInput("solve " + write(kValid) + " --goal-mode sideways", "--goal-mode", "sideways");
  expectBadInput("solve " + write(kValid) + " --selector dice", "--selector", "dice");
}

TEST_F(BadInput, CheckResolutionOutsideItsRange) {
  const fs::path result = fs::temp_directory_path() / "fibtree-any-path.json";
  std::ofstream(result) << R"({"path": [[-3, -3, 3, 3]]})";
  for (const char* r : {"0", "-0.001", "1e-9", "2", "nan"}) {
    SCOPED_TRACE(r);
    expectBadInput("check " + write(kValid) + " " + result.string() + " --resolution " + r, "--resolution");
  }
}

TEST_F(BadInput, UnknownPlanner) { expectBadInput("solve " + write(kValid) + " --planner magic", "--planner", "magic"); }

TEST_F(BadInput, NoRootRobot) {
  const std::string f = write(replace(kValid, ", root: True}", "}"));
  expectBadInput("solve " + f, f, "root");
}

TEST_F(BadInput, CompositeNamesAnUnknownRobot) {
  const std::string f = write(replace(kValid, "robots: [A, B]", "robots: [A, C]"));
  expectBadInput("solve " + f, f, "robots.Pair.robots");
}

TEST_F(BadInput, CheckRejectsAResultWithoutPath) {
  const fs::path result = fs::temp_directory_path() / "fibtree-no-path.json";
  std::ofstream(result) << R"({"solved": true})";
  expectBadInput("check " + write(kValid) + " " + result.string(), result.string(), "path");
}

// A three-robot scenario with a tree; tests break its projections.
const char* kTree = R"(name: TreeProbe
obstacles: {}
robots:
  All: {name: MultiRobot, robots: [Pair, C], root: True}
  Pair: {name: MultiRobot, robots: [A, B]}
  A: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  B: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  C: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  Cube: {name: CubeRobot, lower_limits: [-5, -5], upper_limits: [5, 5]}
projections:
  First: {name: ProjectionMultiRobot, parent: All, children: [Pair]}
  Second: {name: ProjectionMultiRobot, parent: Pair, children: [A]}
problem:
  start: {type: joint, config: [-3, -3, -3, 0, -3, 3]}
  goal: {type: joint, config: [3, -3, 3, 0, 3, 3], threshold: 0.5}
)";

TEST_F(BadInput, TheValidTreeSolves) {
  const CliRun run = runCli("solve " + write(kTree) + " --time-limit 30 --seed 2 --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST_F(BadInput, ProjectionChildrenThatDoNotMatchTheParentsRobots) {
  const std::string f = write(replace(kTree, "parent: All, children: [Pair]", "parent: All, children: [A, B, C]"));
  expectBadInput("solve " + f, f, "projections.First.children");
}

TEST_F(BadInput, ProjectionsFormingACycle) {
  const std::string f = write(replace(kTree, "parent: Pair, children: [A]", "parent: Pair, children: [All]"));
  expectBadInput("solve " + f, f, "projections.Second");
}

TEST_F(BadInput, ARobotInTwoParallelBranches) {
  const std::string f = write(replace(kTree, "parent: Pair, children: [A]", "parent: Pair, children: [A, A]"));
  expectBadInput("solve " + f, f, "two branches");
}

TEST_F(BadInput, AFibrationBetweenIncompatibleSpaces) {
  const std::string f = write(replace(kTree, "parent: Pair, children: [A]", "parent: Pair, children: [Cube]"));
  expectBadInput("solve " + f, f, "projections.Second.children");
}

TEST_F(BadInput, AProjectionBelowNoNodeOfTheTree) {
  const std::string f = write(replace(kTree, "parent: Pair, children: [A]", "parent: Cube, children: [A]"));
  expectBadInput("solve " + f, f, "projections.Second");
}

TEST_F(BadInput, UnknownTreeChoice) { expectBadInput("solve " + write(kTree) + " --tree forest", "--tree", "forest"); }

}  // namespace
