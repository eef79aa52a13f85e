// Bad input reaches the user as exit code 2 and one line naming the file and the field.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "fixtures.hpp"

namespace {

namespace fs = std::filesystem;

using fibtree::testing::CliRun;
using fibtree::testing::runCli;

// A valid two-disk scenario; tests break one piece of it at a time.
const std::string kValid = fibtree::testing::kTwoDiskProbe;

class BadInput : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("fibtree-bad-input-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml");
    std::ofstream(file) << text;
    return file.string();
  }
  // A file next to the scenarios (URDFs and meshes they name).
  std::string writeAux(const std::string& name, const std::string& text) {
    const fs::path file = fs::temp_directory_path() / ("fibtree-bad-input-" + std::to_string(::getpid())) / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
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

TEST_F(BadInput, UnknownPlannerSettingsKeyOrPlanner) {
  // A typo must say so, not be ignored: the key and the planner name are both checked.
  const std::string typo_key = write(kValid + "planner_settings:\n  FibrationRrt: {range: 1.0, goal_bais: 0.1}\n");
  expectBadInput("solve " + typo_key, typo_key, "planner_settings.FibrationRrt.goal_bais");
  const std::string typo_planner = write(kValid + "planner_settings:\n  FibrationRRT: {range: 1.0}\n");
  expectBadInput("solve " + typo_planner, typo_planner, "planner_settings.FibrationRRT");
  const std::string bad_mode = write(kValid + "planner_settings:\n  FibrationRrt: {goal_mode: sideways}\n");
  expectBadInput("solve " + bad_mode, bad_mode, "planner_settings.FibrationRrt.goal_mode");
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

// Two mobile bases from a URDF of the test's own (the original's MobileKukaBase class).
const char* kUrdfBase = R"(<?xml version="1.0"?>
<robot name="base">
  <link name="world"/>
  <link name="lx"/>
  <link name="ly"/>
  <link name="body"><collision><geometry>GEOMETRY</geometry></collision></link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="lx"/><axis xyz="1 0 0"/><limit lower="-5" upper="5" effort="1" velocity="1"/></joint>
  <joint name="y" type="prismatic"><parent link="lx"/><child link="ly"/><axis xyz="0 1 0"/><limit lower="-5" upper="5" effort="1" velocity="1"/></joint>
  <joint name="yaw" type="JOINT_TYPE"><parent link="ly"/><child link="body"/><axis xyz="0 0 1"/></joint>
</robot>
)";

const char* kUrdfProbe = R"(name: UrdfProbe
obstacles:
  Post: {type: box, position: [0, 0, 0], size: [1, 1, 1]}
robots:
  Pair: {name: MultiRobot, robots: [A, B], root: True}
  A: {name: MobileKukaBase, urdf_filename: URDF_FILE}
  B: {name: MobileKukaBase, urdf_filename: URDF_FILE}
problem:
  start: {type: joint, config: [-3, -3, 3, 3]}
  goal: {type: joint, config: [3, -3, -3, 3], threshold: 0.2}
)";

class BadUrdf : public BadInput {
 protected:
  std::string scenario(const std::string& urdf_file, const std::string& yaml = kUrdfProbe) {
    std::string text = yaml;
    for (auto at = text.find("URDF_FILE"); at != std::string::npos; at = text.find("URDF_FILE"))
      text.replace(at, 9, urdf_file);
    return write(text);
  }
  std::string urdf(const std::string& name, const std::string& geometry = R"(<cylinder radius="0.25" length="0.1"/>)",
                   const std::string& joint_type = "continuous") {
    return writeAux(name, replace(replace(kUrdfBase, "GEOMETRY", geometry), "JOINT_TYPE", joint_type));
  }
};

TEST_F(BadUrdf, TheValidUrdfProbeSolves) {
  urdf("probe_base.urdf");
  const CliRun run = runCli("solve " + scenario("probe_base.urdf") + " --time-limit 20 --seed 1 --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST_F(BadUrdf, MissingUrdf) {
  const std::string f = scenario("no_such_robot.urdf");
  expectBadInput("solve " + f, "robots.A.urdf_filename", "no_such_robot.urdf");
}

TEST_F(BadUrdf, MissingMesh) {
  urdf("mesh_missing.urdf", R"(<mesh filename="meshes/no_such_mesh.stl"/>)");
  expectBadInput("solve " + scenario("mesh_missing.urdf"), "robots.A.urdf_filename", "no_such_mesh.stl");
}

TEST_F(BadUrdf, UnreadableMesh) {
  const char garbage[] = "solid nothing\n\x7f\x01 not a mesh at all\n";
  writeAux("meshes/garbage.stl", std::string(garbage, sizeof garbage - 1));
  urdf("mesh_garbage.urdf", R"(<mesh filename="meshes/garbage.stl"/>)");
  expectBadInput("solve " + scenario("mesh_garbage.urdf"), "robots.A.urdf_filename", "garbage.stl");
}

TEST_F(BadUrdf, UnknownJointType) {
  urdf("screw_joint.urdf", R"(<cylinder radius="0.25" length="0.1"/>)", "screw");
  expectBadInput("solve " + scenario("screw_joint.urdf"), "robots.A.urdf_filename", "unknown joint type 'screw'");
}

TEST_F(BadUrdf, ARobotWithoutCollisionGeometry) {
  // A collision element without geometry: the robot would be invisible to every check.
  std::string text = replace(kUrdfBase, "<collision><geometry>GEOMETRY</geometry></collision>", "");
  writeAux("no_geometry.urdf", replace(text, "JOINT_TYPE", "continuous"));
  expectBadInput("solve " + scenario("no_geometry.urdf"), "robots.A.urdf_filename", "no link has collision geometry");
}

TEST_F(BadUrdf, ConfigOfTheWrongLength) {
  urdf("probe_base.urdf");
  const std::string f = scenario("probe_base.urdf", replace(kUrdfProbe, "config: [-3, -3, 3, 3]", "config: [-3, -3, 0, 3, 3, 0]"));
  expectBadInput("solve " + f, "problem.start.config", "has 6 values, the root robot has 4 DoF");
}

TEST_F(BadUrdf, ADofDroppingProjectionBetweenTheWrongRobots) {
  urdf("probe_base.urdf");
  std::string yaml = replace(kUrdfProbe, "problem:", R"(  Disk: {name: DiskRobot, radius: 0.2, lower_limits: [-5, -5], upper_limits: [5, 5]}
projections:
  Split: {name: ProjectionMultiRobot, parent: Pair, children: [A, B]}
  Drop: {name: Projection_SE2RN_R2, connection: [A, Disk]}
problem:)");
  const std::string f = scenario("probe_base.urdf", yaml);
  expectBadInput("solve " + f, "projections.Drop.connection", "Projection_SE2RN_R2 needs a parent robot on R2 x SO2");
}

// Primitives with a size <= 0 or not finite are bad input in a URDF as in a scenario, for robots
// and for obstacles alike.
TEST_F(BadUrdf, PrimitivesOfSizeZeroNegativeOrNotFinite) {
  const std::pair<const char*, const char*> cases[] = {
      {R"(<box size="0.4 -0.4 0.2"/>)", "box size y must be > 0"},
      {R"(<box size="0 0.4 0.2"/>)", "box size x must be > 0"},
      // urdfdom refuses these itself; its reason is in the line.
      {R"(<box size="0.4 0.4 nan"/>)", "urdfdom: Unable to parse component [nan]"},
      {R"(<cylinder radius="-0.25" length="0.1"/>)", "cylinder radius must be > 0"},
      {R"(<cylinder radius="0.25" length="inf"/>)", "urdfdom: length [inf] is not a valid float"},
      {R"(<sphere radius="-1"/>)", "sphere radius must be > 0"},
  };
  int k = 0;
  for (const auto& [geometry, message] : cases) {
    SCOPED_TRACE(geometry);
    const std::string name = "primitive_" + std::to_string(k++) + ".urdf";
    urdf(name, geometry);
    expectBadInput("solve " + scenario(name), "robots.A.urdf_filename", message);
    const bool urdfdoms = std::string(message).rfind("urdfdom", 0) == 0;
    expectBadInput("solve " + scenario(name), urdfdoms ? "Link [body]" : "link 'body'");
  }
  urdf("negative_obstacle.urdf", R"(<box size="1 1 -1"/>)");
  const std::string obstacle = replace(kUrdfProbe, "Post: {type: box, position: [0, 0, 0], size: [1, 1, 1]}",
                                       "Post: {type: urdf, filename: negative_obstacle.urdf}");
  urdf("probe_base.urdf");
  expectBadInput("solve " + scenario("probe_base.urdf", obstacle), "obstacles.Post.filename", "box size z must be > 0");
}

// A mesh scaled out of all proportion: its vertices lie beyond the bound fibtree states (FCL's fit
// would print Eigen warnings and build a box of infinities), as do origins that far out.
TEST_F(BadUrdf, GeometryBeyondTheStatedBound) {
  writeAux("meshes/cube.stl", "solid c\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                              "   vertex 0 1 0\n  endloop\n endfacet\nendsolid c\n");
  urdf("huge_mesh.urdf", R"(<mesh filename="meshes/cube.stl" scale="1e300 1e300 1e300"/>)");
  CliRun run = runCli("solve " + scenario("huge_mesh.urdf"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("robots.A.urdf_filename"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("beyond the 1000000"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("Eigen"), std::string::npos) << run.output;
  EXPECT_LE(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  urdf("zero_scale.urdf", R"(<mesh filename="meshes/cube.stl" scale="0 1 1"/>)");
  expectBadInput("solve " + scenario("zero_scale.urdf"), "robots.A.urdf_filename", "mesh scale must be finite and nonzero");
  std::string far = replace(kUrdfBase, "<collision><geometry>", R"(<collision><origin xyz="0 0 1e200"/><geometry>)");
  writeAux("far_origin.urdf", replace(replace(far, "GEOMETRY", R"(<sphere radius="0.2"/>)"), "JOINT_TYPE", "continuous"));
  expectBadInput("solve " + scenario("far_origin.urdf"), "robots.A.urdf_filename", "origin xyz must be finite and within");
  std::string far_joint = replace(kUrdfBase, R"(<joint name="yaw" type="JOINT_TYPE">)",
                                  R"(<joint name="yaw" type="JOINT_TYPE"><origin xyz="1e12 0 0"/>)");
  writeAux("far_joint.urdf", replace(replace(far_joint, "GEOMETRY", R"(<sphere radius="0.2"/>)"), "JOINT_TYPE", "continuous"));
  expectBadInput("solve " + scenario("far_joint.urdf"), "robots.A.urdf_filename", "joint 'yaw': origin xyz");
  // Within the bound, the same mesh loads (a 1 km triangle 500 km out is odd but not wrong).
  std::string big = replace(kUrdfBase, "<collision><geometry>", R"(<collision><origin xyz="5e5 0 0"/><geometry>)");
  writeAux("big_mesh.urdf", replace(replace(big, "GEOMETRY", R"(<mesh filename="meshes/cube.stl" scale="1000 1000 0.001"/>)"),
                                    "JOINT_TYPE", "continuous"));
  urdf("probe_base.urdf");
  const std::string far_obstacle = replace(kUrdfProbe, "Post: {type: box, position: [0, 0, 0], size: [1, 1, 1]}",
                                           "Post: {type: urdf, filename: big_mesh.urdf}");
  run = runCli("tree " + scenario("probe_base.urdf", far_obstacle));
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

// urdfdom's own console output (several lines of console_bridge) is silenced; its reason is in
// fibtree's one line, and a file it half-reads (a collision element it dropped) is refused.
TEST_F(BadUrdf, UrdfdomsReasonInOneLine) {
  urdf("two_sizes.urdf", R"(<box size="1 1"/>)");
  const std::string f = scenario("two_sizes.urdf");
  expectBadInput("solve " + f, "robots.A.urdf_filename", "urdfdom: ");
  expectBadInput("solve " + f, "3 expected");
  writeAux("not_xml.urdf", "<robot name='x'><link name='a'></robot>");
  expectBadInput("solve " + scenario("not_xml.urdf"), "robots.A.urdf_filename", "not a valid URDF (urdfdom: ");
  const CliRun run = runCli("solve " + scenario("not_xml.urdf"));
  EXPECT_EQ(run.output.find("at line"), std::string::npos) << run.output;  // console_bridge's trailer
}

TEST_F(BadInput, RenderWritesOneSvgPerFrameAndTheScene) {
  const std::string scenario = write(kValid);
  const std::string result = writeAux("render-result.json", "");
  CliRun run = runCli("solve " + scenario + " --time-limit 20 --seed 1 --quiet --output " + result);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path out = fs::path(result).parent_path() / "render-frames";
  fs::remove_all(out);
  run = runCli("render " + scenario + " " + result + " --frames 5 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (int k = 0; k < 5; ++k) {
    const fs::path frame = out / ("frame_00" + std::to_string(k) + ".svg");
    ASSERT_TRUE(fs::exists(frame)) << frame;
    std::ifstream in(frame);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(svg.find("<g id=\"robots\">"), std::string::npos);
    EXPECT_NE(svg.find("frame " + std::to_string(k + 1) + " of 5"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out / "frame_005.svg"));
  EXPECT_TRUE(fs::exists(out / "scene.svg"));
  expectBadInput("render " + scenario + " " + result + " --from up --out " + out.string(), "--from", "'up'");
}

TEST_F(BadInput, RenderKeepsTheResultsStatus) {
  const std::string scenario = write(kValid);
  const std::string result = writeAux("render-approximate.json", "");
  CliRun run = runCli("solve " + scenario + " --time-limit 20 --seed 1 --quiet --output " + result);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(result);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"exact\"");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 7, "\"approximate\"");
  writeAux("render-approximate.json", text);
  const fs::path out = fs::path(result).parent_path() / "render-approximate";
  run = runCli("render " + scenario + " " + result + " --frames 1 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream scene(out / "scene.svg");
  const std::string svg((std::istreambuf_iterator<char>(scene)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("&#8211; approximate</text>"), std::string::npos);
}

TEST_F(BadInput, RenderOfAResultWithoutPath) {
  const std::string result = writeAux("render-no-path.json", R"({"solved": false})");
  expectBadInput("render " + write(kValid) + " " + result, "render-no-path.json", "path");
}

// ---- fibtree view: results that do not fit the scenario, unreadable files, pages never half-written ----

class BadView : public BadUrdf {
 protected:
  // A real result of the two-disk probe, as fibtree solve writes it.
  nlohmann::json probeResult(std::string& scenario_file) {
    scenario_file = write(kValid);
    const std::string out = writeAux("view-probe-result.json", "");
    const CliRun run = runCli("solve " + scenario_file + " --time-limit 20 --seed 1 --threads 1 --quiet --output " + out);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    std::ifstream in(out);
    return nlohmann::json::parse(in);
  }
  std::string page() { return (fs::path(writeAux("view-out/.keep", "")).parent_path() / "view.html").string(); }
};

TEST_F(BadView, TheProbeResultViews) {
  std::string scenario_file;
  const std::string result = writeAux("view-good.json", probeResult(scenario_file).dump());
  const CliRun run = runCli("view " + scenario_file + " " + result + " --out " + page());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(page()));
}

TEST_F(BadView, PathOfTheWrongDimension) {
  std::string scenario_file;
  nlohmann::json j = probeResult(scenario_file);
  j["path"][1].erase(j["path"][1].size() - 1);
  const std::string result = writeAux("view-short-config.json", j.dump());
  expectBadInput("view " + scenario_file + " " + result + " --out " + page(), "view-short-config.json", "path[1]");
}

TEST_F(BadView, ResultOfAnotherScenario) {
  std::string scenario_file;
  const std::string result = writeAux("view-other-scenario.json", probeResult(scenario_file).dump());
  expectBadInput("view disks-in-crossing " + result + " --out " + page(), "view-other-scenario.json", "scenario_name");
}

TEST_F(BadView, UnreadableResultFile) {
  expectBadInput("view " + write(kValid) + " /nonexistent/result.json --out " + page(), "/nonexistent/result.json", "(file)");
  const std::string garbage = writeAux("view-garbage.json", "{\"path\": [[0, 1");
  expectBadInput("view " + write(kValid) + " " + garbage + " --out " + page(), "view-garbage.json", "(document)");
}

TEST_F(BadView, MissingMesh) {
  urdf("view_mesh_missing.urdf", R"(<mesh filename="meshes/no_such_mesh.stl"/>)");
  const std::string result = writeAux("view-any.json", R"({"path": []})");
  expectBadInput("view " + scenario("view_mesh_missing.urdf") + " " + result + " --out " + page(),
                 "robots.A.urdf_filename", "no_such_mesh.stl");
}

TEST_F(BadView, TreesAskedOfAResultWithout) {
  std::string scenario_file;
  const std::string result = writeAux("view-no-trees.json", probeResult(scenario_file).dump());
  expectBadInput("view " + scenario_file + " " + result + " --tree --out " + page(), "view-no-trees.json", "search_trees");
}

TEST_F(BadView, APageIsNeverHalfWritten) {
  std::string scenario_file;
  nlohmann::json j = probeResult(scenario_file);
  const std::string good = writeAux("view-keep.json", j.dump());
  // Bad input leaves an earlier page as it was.
  const std::string target = page();
  std::ofstream(target) << "earlier page";
  j["path"][2] = "not a configuration";
  const std::string bad = writeAux("view-bad-entry.json", j.dump());
  expectBadInput("view " + scenario_file + " " + bad + " --out " + target, "view-bad-entry.json", "path[2]");
  std::ifstream in(target);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "earlier page");
  // A page that cannot be put in place (a folder is in the way) fails and leaves no temporary file.
  const fs::path folder = fs::path(target).parent_path() / "in-the-way.html";
  fs::create_directories(folder / "child");
  expectBadInput("view " + scenario_file + " " + good + " --out " + folder.string(), "in-the-way.html", "(file)");
  for (const auto& entry : fs::directory_iterator(folder.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".in-the-way.html."), std::string::npos) << entry.path();
}

}  // namespace

// ---- bench campaigns, shards, time scale ----------------------------------------------------------

TEST_F(BadInput, BenchCampaignOptions) {
  const std::string tiny = std::string(FIBTREE_SOURCE_DIR) + "/tests/data/campaigns/tiny.yaml";
  expectBadInput("bench --campaign " + tiny + " --shard 3/2", "--shard", "3/2");
  expectBadInput("bench --campaign " + tiny + " --shard 0/0", "--shard", "0/0");
  expectBadInput("bench --campaign " + tiny + " --time-scale 0", "--time-scale");
  expectBadInput("bench --campaign /nonexistent/campaign.yaml", "/nonexistent/campaign.yaml");
  const std::string unknown = write("name: X\nscenarios:\n  S1: {name: A, filename: " + std::string(FIBTREE_SOURCE_DIR) +
                                    "/scenarios/data/disks-in-crossing.yaml, planners: [RRT, Magic]}\n");
  expectBadInput("bench --campaign " + unknown, unknown, "scenarios.S1.planners[1]");
  const std::string missing = write("name: X\nscenarios:\n  S1: {name: A, filename: no/such.yaml, planners: [RRT]}\n");
  expectBadInput("bench --campaign " + missing, missing, "scenarios.S1.filename");
  expectBadInput("bench multi-disks-prioritization --planners drrt --runs 1 --time-limit 1 --out " +
                     (fs::temp_directory_path() / ("fibtree-bad-input-" + std::to_string(::getpid())) / "drrt").string(),
                 "drrt", "decomposition");
  expectBadInput("graph /nonexistent/runs.csv", "/nonexistent/runs.csv");
}
