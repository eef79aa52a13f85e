// The front-end robot classes that load from a scenario file: SE3Robot (a URDF body on SE(3),
// `urdf_filename`) and MobileCarDisk (the disk car). Each loads from a small file and plans, with
// a path the independent re-check accepts; their conventions are compared with the original's
// (the x, y, z, yaw, pitch, roll chain; car_disk.urdf from ../shared, skipped when absent).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "cli_run.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fibtree/scenarios/urdf.hpp"
#include "fibtree/spaces/rng.hpp"
#include "scratch_files.hpp"
#include "test_seed.hpp"
#include "urdf_import.hpp"

using namespace fibtree;
namespace fs = std::filesystem;

namespace {

// The authors' data: FIBTREE_REFERENCE_DIR in the environment, else ../shared next to the source tree.
const fs::path kReference = std::getenv("FIBTREE_REFERENCE_DIR") ? std::getenv("FIBTREE_REFERENCE_DIR") : FIBTREE_REFERENCE_DIR;

constexpr const char* kScratch = "fibtree-robot-classes";
fs::path scratchDir() { return test::scratchDir(kScratch); }
fs::path writeFile(const std::string& name, const std::string& text) { return test::writeScratchFile(kScratch, name, text); }

// The original's SE3Robot URDF layout (its Twistycool robot): x, y, z slides, then yaw, pitch,
// roll, then the body, here a rod with a knob off its axis so that every rotation shows.
const char* kRodChain = R"(<?xml version="1.0"?>
<robot name="rod">
  <link name="world"/><link name="lx"/><link name="ly"/><link name="lz"/><link name="lyaw"/><link name="lpitch"/>
  <link name="body">
    <collision><geometry><box size="0.8 0.1 0.1"/></geometry></collision>
    <collision><origin xyz="0.3 0.15 0.05"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="lx"/><axis xyz="1 0 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="y" type="prismatic"><parent link="lx"/><child link="ly"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="z" type="prismatic"><parent link="ly"/><child link="lz"/><axis xyz="0 0 1"/><limit lower="-0.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="yaw" type="revolute"><parent link="lz"/><child link="lyaw"/><axis xyz="0 0 1"/><limit lower="-3.1415" upper="3.1415" effort="1" velocity="1"/></joint>
  <joint name="pitch" type="revolute"><parent link="lyaw"/><child link="lpitch"/><axis xyz="0 1 0"/><limit lower="-1.57" upper="1.57" effort="1" velocity="1"/></joint>
  <joint name="roll" type="revolute"><parent link="lpitch"/><child link="body"/><axis xyz="1 0 0"/><limit lower="-3.1415" upper="3.1415" effort="1" velocity="1"/></joint>
</robot>
)";

// A body and nothing else: SE3Robot places it by its state, the scenario gives the bounds.
const char* kRodBody = R"(<?xml version="1.0"?>
<robot name="rod_body">
  <link name="body"><collision><geometry><box size="0.8 0.1 0.1"/></geometry></collision></link>
</robot>
)";

// Two rods swap sides of a wall through a window only 0.3 high: each must pass it lying flat,
// and the second turns by a quarter about z on the way.
std::string se3Scenario(const std::string& urdf, bool limits) {
  const std::string bounds = limits ? "    lower_limits: [-1.5, -1.5, -0.5]\n    upper_limits: [1.5, 1.5, 1.5]\n" : "";
  return "name: RodsThroughAWindow\n"
         "obstacles:\n"
         "  Below: {type: box, position: [0, 0, -0.3], size: [0.1, 3.0, 0.8]}\n"
         "  Above: {type: box, position: [0, 0, 1.0], size: [0.1, 3.0, 1.0]}\n"
         "robots:\n"
         "  Robot1:\n    name: SE3Robot\n    urdf_filename: " + urdf + "\n" + bounds +
         "  Robot2:\n    name: SE3Robot\n    urdf_filename: " + urdf + "\n" + bounds +
         "  Both: {name: MultiRobot, robots: [Robot1, Robot2], root: True}\n"
         "problem:\n"
         "  start: {type: joint, config: [-1.0, -0.8, 0.25, 1.57, 1.57, 0.0,  1.0, 0.8, 0.25, 0.0, 1.57, 0.0]}\n"
         "  goal: {type: joint, threshold: 0.2, config: [1.0, -0.8, 0.25, 0.0, 0.0, 0.0,  -1.0, 0.8, 0.25, 1.57, 0.0, 0.0]}\n";
}

engine::Result solveAndCheck(const engine::Problem& p, engine::PlannerKind planner, engine::TreeChoice tree,
                             std::uint64_t seed) {
  engine::PlannerSettings settings;
  settings.planner = planner;
  settings.tree = tree;
  settings.seed = seed;
  settings.threads = 1;
  settings.time_limit_s = 60;
  const engine::Result r = engine::solve(p, settings);
  EXPECT_EQ(r.status, engine::Status::Exact) << engine::toString(r.status) << ": " << r.message;
  if (r.solved()) {
    const auto check = engine::checkPath(p, r.path);
    EXPECT_TRUE(check.valid) << check.reason;
  }
  return r;
}

TEST(SE3Robot, LoadsTheOriginalsChainAsARigidBodyOnSE3) {
  const fs::path urdf = writeFile("rod.urdf", kRodChain);
  const auto p = scenarios::loadText(se3Scenario(urdf.string(), false), "rods.yaml");
  ASSERT_EQ(p.robots.size(), 2u);
  for (const auto& robot : p.robots) {
    EXPECT_EQ(robot.model->typeName(), "SE3Robot");
    EXPECT_EQ(robot.model->base(), collision::BaseJoint::Rigid3);
    EXPECT_EQ(robot.space.dof(), 6);
    EXPECT_EQ(robot.space.storageSize(), 7);
    // The URDF's slide limits are the translation bounds when the scenario gives none.
    EXPECT_DOUBLE_EQ(robot.space.lowerBound(2), -0.5);
    EXPECT_DOUBLE_EQ(robot.space.upperBound(2), 1.5);
  }
  EXPECT_EQ(p.space.dof(), 12);
}

TEST(SE3Robot, RotatesAsTheOriginalsYawPitchRollChain) {
  // The same URDF as the original drives it (slides, then yaw, pitch and roll joints, as DART
  // fills a configuration) against SE3Robot's quaternion state: every link at the same pose.
  const fs::path urdf = writeFile("rod.urdf", kRodChain);
  scenarios::UrdfRobotOptions chain_options;
  chain_options.type_name = "Chain";
  chain_options.dof = 6;
  chain_options.angle_coordinates = {3, 4, 5};
  const auto chain = scenarios::loadUrdfRobot(urdf.string(), chain_options).model;
  scenarios::UrdfRobotOptions rigid_options = chain_options;
  rigid_options.type_name = "SE3Robot";
  rigid_options.rigid_body = true;
  const auto rigid = scenarios::loadUrdfRobot(urdf.string(), rigid_options).model;
  ASSERT_EQ(chain->links().size(), rigid->links().size());
  const std::vector<double> lo{-1.5, -1.5, -0.5}, hi{1.5, 1.5, 1.5};
  const spaces::Space chain_space = chain->makeSpace(lo, hi, 0), rigid_space = rigid->makeSpace(lo, hi, 0);
  spaces::Rng rng(fibtree::testing::testSeed());
  std::vector<Eigen::Isometry3d> a(chain->links().size()), b(rigid->links().size());
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> config(6);
    for (int i = 0; i < 3; ++i) config[i] = rng.uniform(lo[i], hi[i]);
    for (int i = 3; i < 6; ++i) config[i] = rng.uniform(-3.1, 3.1);
    const std::vector<double> qa = chain_space.fromConfig(config), qb = rigid_space.fromConfig(config);
    chain->linkPoses(qa.data(), a.data());
    rigid->linkPoses(qb.data(), b.data());
    for (std::size_t l = 0; l < a.size(); ++l)
      ASSERT_TRUE(a[l].isApprox(b[l], 1e-9)) << "link " << l << " at trial " << trial;
  }
}

TEST(SE3Robot, PlansThroughAWindowWithAPathTheRecheckAccepts) {
  const fs::path urdf = writeFile("rod.urdf", kRodChain);
  const auto p = scenarios::loadText(se3Scenario(urdf.string(), false), "rods.yaml");
  // Upright, a rod (0.8 long) cannot pass the 0.3 window: the start is valid only lying down.
  EXPECT_TRUE(p.makeChecker()->explainInvalid(p.start.data()).empty());
  const auto seed = fibtree::testing::testSeed(3);
  solveAndCheck(p, engine::PlannerKind::FibrationRrt, engine::TreeChoice::Decomposition, seed);
  solveAndCheck(p, engine::PlannerKind::OmplRrt, engine::TreeChoice::None, seed);
}

TEST(SE3Robot, ABodyWithoutJointsTakesTheScenariosBoundsAndPlans) {
  const fs::path urdf = writeFile("rod_body.urdf", kRodBody);
  const auto p = scenarios::loadText(se3Scenario(urdf.string(), true), "rods.yaml");
  EXPECT_EQ(p.robots.front().model->base(), collision::BaseJoint::Rigid3);
  solveAndCheck(p, engine::PlannerKind::FibrationRrt, engine::TreeChoice::Prioritization,
                fibtree::testing::testSeed(5));
  // Without a chain there are no URDF bounds to fall back on.
  try {
    scenarios::loadText(se3Scenario(urdf.string(), false), "rods.yaml");
    FAIL() << "loaded without translation bounds";
  } catch (const scenarios::ScenarioError& e) {
    EXPECT_EQ(e.field(), "robots.Robot1.lower_limits") << e.what();
  }
}

TEST(SE3Robot, RefusesAMissingFileAndChainsItCannotDrive) {
  auto error = [](const std::string& yaml) -> std::string {
    try {
      scenarios::loadText(yaml, "bad.yaml");
    } catch (const scenarios::ScenarioError& e) {
      return e.field() + " | " + e.what();
    }
    return "loaded";
  };
  const std::string tail =
      "  Both: {name: MultiRobot, robots: [Robot1], root: True}\n"
      "problem:\n  start: {type: joint, config: [0, 0, 0, 0, 0, 0]}\n  goal: {type: joint, config: [0.5, 0, 0, 0, 0, 0]}\n";
  EXPECT_NE(error("robots:\n  Robot1: {name: SE3Robot}\n" + tail).find("robots.Robot1.urdf_filename | "), std::string::npos);
  // x, y, z and yaw but no pitch and roll (the zeppelin's chain): the state could not drive it.
  std::string partial = kRodChain;
  partial.replace(partial.find("type=\"revolute\"><parent link=\"lyaw\""), 15, "type=\"fixed\"   ");
  const fs::path file = writeFile("partial.urdf", partial);
  const std::string message = error("robots:\n  Robot1: {name: SE3Robot, urdf_filename: " + file.string() + "}\n" + tail);
  EXPECT_NE(message.find("robots.Robot1.urdf_filename | "), std::string::npos) << message;
  EXPECT_NE(message.find("joint 'pitch'"), std::string::npos) << message;
  // A movable joint below the body: SE3Robot moves one rigid body.
  std::string arm = kRodBody;
  arm.replace(arm.find("</robot>"), 8,
              "<link name=\"arm\"><collision><geometry><sphere radius=\"0.1\"/></geometry></collision></link>"
              "<joint name=\"elbow\" type=\"revolute\"><parent link=\"body\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
              "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>");
  const fs::path arm_file = writeFile("arm.urdf", arm);
  const std::string arm_message =
      error("robots:\n  Robot1: {name: SE3Robot, urdf_filename: " + arm_file.string() +
            ", lower_limits: [-1, -1, -1], upper_limits: [1, 1, 1]}\n" + tail);
  EXPECT_NE(arm_message.find("joint 'elbow'"), std::string::npos) << arm_message;
}

// Two disk cars swap ends of a corridor too narrow to pass side by side except in a bay.
const char* kDiskCars = R"(name: DiskCarsInACorridor
obstacles:
  Floor: {type: floor, height: -0.15, width: 4}
  North: {type: box, position: [0, 0.75, 0], size: [3.0, 0.5, 0.4]}
  SouthWest: {type: box, position: [-0.9, -0.55, 0], size: [1.2, 0.5, 0.4]}
  SouthEast: {type: box, position: [0.9, -0.55, 0], size: [1.2, 0.5, 0.4]}
robots:
  Car1: {name: MobileCarDisk}
  Car2: {name: MobileCarDisk}
  Both: {name: MultiRobot, robots: [Car1, Car2], root: True}
problem:
  start: {type: joint, config: [-1.2, 0.1, 0.0, 1.2, 0.1, 3.14]}
  goal: {type: joint, threshold: 0.5, config: [1.2, 0.1, 0.0, -1.2, 0.1, 3.14]}
)";

TEST(MobileCarDisk, LoadsAsAReedsSheppCarWithTheDiskBody) {
  const auto p = scenarios::loadText(kDiskCars, "cars.yaml");
  ASSERT_EQ(p.robots.size(), 2u);
  const auto& model = *p.robots.front().model;
  EXPECT_EQ(model.typeName(), "MobileCarDisk");
  EXPECT_EQ(model.base(), collision::BaseJoint::Car);
  ASSERT_EQ(model.links().size(), 1u);
  const auto& disk = model.links().front().shape;
  EXPECT_EQ(disk.type, collision::Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(disk.radius, 0.2);
  EXPECT_DOUBLE_EQ(disk.length, 0.2);
  // car_disk.urdf's slide limits when the scenario gives none.
  EXPECT_DOUBLE_EQ(p.robots.front().space.lowerBound(0), -1.5);
  EXPECT_DOUBLE_EQ(p.robots.front().space.upperBound(1), 1.5);
  EXPECT_EQ(p.robots.front().space.components().front().kind, spaces::ComponentKind::ReedsShepp);
}

TEST(MobileCarDisk, PlansAroundTheOtherCarWithAPathTheRecheckAccepts) {
  const auto p = scenarios::loadText(kDiskCars, "cars.yaml");
  // The corridor (0.5 wide) holds one disk (0.4) at a time: one car must wait in the bay.
  const auto seed = fibtree::testing::testSeed(2);
  solveAndCheck(p, engine::PlannerKind::FibrationRrt, engine::TreeChoice::Decomposition, seed);
}

TEST(MobileCarDisk, MatchesTheAuthorsCarDiskUrdf) {
  if (!fs::is_directory(kReference)) GTEST_SKIP() << "reference data absent (" << kReference << "): car_disk.urdf not compared";
  const auto shapes = scenarios::detail::importUrdfCollision((kReference / "robots/car_disk.urdf").string());
  ASSERT_EQ(shapes.size(), 1u);
  const auto model = collision::makeMobileCarDisk();
  const auto& link = model.links().front();
  EXPECT_EQ(shapes[0].shape.type, link.shape.type);
  EXPECT_DOUBLE_EQ(shapes[0].shape.radius, link.shape.radius);
  EXPECT_DOUBLE_EQ(shapes[0].shape.length, link.shape.length);
  // The original replaces the root joint's origin by z = -0.2; the URDF's own is zero.
  const double state[3] = {0.3, -0.4, 1.0};
  std::vector<Eigen::Isometry3d> poses(1);
  model.linkPoses(state, poses.data());
  const Eigen::Vector3d expected = Eigen::Vector3d(0.3, -0.4, -0.2) + shapes[0].pose.translation();
  EXPECT_TRUE(poses[0].translation().isApprox(expected, 1e-12)) << poses[0].translation().transpose();
}

TEST(RobotClasses, TheCliSolvesAndChecksAnSE3Scenario) {
  const fs::path urdf = writeFile("rod.urdf", kRodChain);
  const fs::path scenario = writeFile("rods.yaml", se3Scenario(urdf.string(), false));
  const fs::path result = scratchDir() / "rods.json";
  const auto solve = fibtree::testing::runCli("solve " + scenario.string() + " --tree decomposition --seed 3 --threads 1 "
                                              "--time-limit 60 --output " + result.string());
  ASSERT_EQ(solve.exit_code, 0) << solve.output;
  const auto check = fibtree::testing::runCli("check " + scenario.string() + " " + result.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
