// URDF robots: joint kinds, forward kinematics (the KUKA LWR chain against hand-computed poses),
// meshes with scale and rpy, and meshes against the primitives that approximate them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "fibtree/collision/checker.hpp"
#include "fibtree/scenarios/urdf.hpp"
#include "fibtree/spaces/rng.hpp"
#include "scratch_files.hpp"
#include "test_seed.hpp"

using namespace fibtree;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

constexpr const char* kScratch = "fibtree-urdf-test";
fs::path scratchDir() { return test::scratchDir(kScratch); }
fs::path writeFile(const std::string& name, const std::string& text) { return test::writeScratchFile(kScratch, name, text); }

// An ASCII STL of the unit cube centred at the origin (12 triangles).
std::string unitCubeStl() {
  const double v[8][3] = {{-.5, -.5, -.5}, {.5, -.5, -.5}, {.5, .5, -.5}, {-.5, .5, -.5},
                          {-.5, -.5, .5},  {.5, -.5, .5},  {.5, .5, .5},  {-.5, .5, .5}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k)
      s += "   vertex " + std::to_string(v[t[k]][0]) + " " + std::to_string(v[t[k]][1]) + " " + std::to_string(v[t[k]][2]) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

// Every joint kind: x/y slides (the base), a revolute arm, a prismatic slide, a continuous wrist,
// a fixed tip.
const char* kAllJoints = R"(<?xml version="1.0"?>
<robot name="probe">
  <link name="world"/>
  <link name="lx"/>
  <link name="body"><collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0.5 0 0"/><geometry><cylinder radius="0.05" length="1.0"/></geometry></collision></link>
  <link name="slide"/>
  <link name="wrist"/>
  <link name="tip"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="lx"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="y" type="prismatic"><parent link="lx"/><child link="body"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="shoulder" type="revolute"><parent link="body"/><child link="arm"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="extend" type="prismatic"><parent link="arm"/><child link="slide"/><origin xyz="1 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="continuous"><parent link="slide"/><child link="wrist"/><axis xyz="0 0 1"/></joint>
  <joint name="tool" type="fixed"><parent link="wrist"/><child link="tip"/><origin xyz="0.2 0 0"/></joint>
</robot>
)";

scenarios::UrdfRobotOptions options(int dof) {
  scenarios::UrdfRobotOptions o;
  o.type_name = "Probe";
  o.dof = dof;
  return o;
}

std::size_t linkIndex(const collision::RobotModel& m, const std::string& name) {
  for (std::size_t l = 0; l < m.links().size(); ++l)
    if (m.links()[l].name == name) return l;
  ADD_FAILURE() << "no link " << name;
  return 0;
}

Eigen::Isometry3d linkPose(const collision::RobotModel& m, const std::vector<double>& q, const std::string& name) {
  std::vector<Eigen::Isometry3d> poses(m.links().size());
  m.linkPoses(q.data(), poses.data());
  return poses[linkIndex(m, name)];
}

TEST(UrdfRobot, EveryJointKindMovesItsLinksAsHandComputed) {
  const auto robot = scenarios::loadUrdfRobot(writeFile("probe.urdf", kAllJoints).string(), options(5));
  const auto& m = *robot.model;
  EXPECT_EQ(m.base(), collision::BaseJoint::Planar);  // the yaw-less slides become the base
  EXPECT_EQ(robot.lower, (std::vector<double>{-2, -3}));
  EXPECT_EQ(robot.upper, (std::vector<double>{2, 3}));
  const spaces::Space space = m.makeSpace(robot.lower, robot.upper, 0);
  // x, y, shoulder, extend as intervals; the continuous wrist wraps.
  ASSERT_EQ(space.components().size(), 3u);
  EXPECT_EQ(space.components()[0].kind, spaces::ComponentKind::Real);
  EXPECT_EQ(space.components()[1].kind, spaces::ComponentKind::Real);
  EXPECT_EQ(space.components()[1].size, 2);
  EXPECT_EQ(space.components()[2].kind, spaces::ComponentKind::SO2);
  EXPECT_DOUBLE_EQ(space.lowerBound(2), -1.5);
  EXPECT_DOUBLE_EQ(space.upperBound(3), 0.5);

  // All zero: the tip sits 1.2 m along x from the shoulder, 0.3 above the base.
  std::vector<double> q = {1.0, -1.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(linkPose(m, q, "tip").translation().isApprox(Eigen::Vector3d(1.0 + 1.2, -1.0, 0.3), 1e-12));
  EXPECT_TRUE(linkPose(m, q, "arm").translation().isApprox(Eigen::Vector3d(1.5, -1.0, 0.3), 1e-12));
  // Shoulder about +y by pi/2 turns +x into -z.
  q = {0.0, 0.0, kPi / 2, 0.0, 0.0};
  EXPECT_TRUE(linkPose(m, q, "tip").translation().isApprox(Eigen::Vector3d(0, 0, 0.3 - 1.2), 1e-12));
  // The slide adds along the arm; the wrist turns the tool offset about the arm frame's z.
  q = {0.0, 0.0, 0.0, 0.5, kPi / 2};
  EXPECT_TRUE(linkPose(m, q, "tip").translation().isApprox(Eigen::Vector3d(1.5, 0.2, 0.3), 1e-12));
  EXPECT_TRUE(m.rotates());
}

TEST(UrdfRobot, JointsBeyondTheStatesCoordinatesStayAtZero) {
  const auto robot = scenarios::loadUrdfRobot(writeFile("probe.urdf", kAllJoints).string(), options(3));
  const spaces::Space space = robot.model->makeSpace(robot.lower, robot.upper, 0);
  EXPECT_EQ(space.dof(), 3);
  const std::vector<double> q = {0.0, 0.0, 0.0};
  EXPECT_TRUE(linkPose(*robot.model, q, "tip").translation().isApprox(Eigen::Vector3d(1.2, 0, 0.3), 1e-12));
}

TEST(UrdfRobot, TooFewMovableJointsIsAnError) {
  EXPECT_THROW(scenarios::loadUrdfRobot(writeFile("probe.urdf", kAllJoints).string(), options(6)), scenarios::UrdfError);
}

// The KUKA LWR on its mobile base (FRONTEND-NOTES 2.5): state x, y, yaw, q1..q7.
class KukaChain : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const fs::path file = fs::path(GetParam()) / "robots/kuka_lwr/kuka_endeffector_mobile.urdf";
    // The project ships its own KUKA file; the authors' is checked when ../shared is there.
    if (!fs::exists(file) && GetParam() == FIBTREE_REFERENCE_DIR) GTEST_SKIP() << file << " absent";
    ASSERT_TRUE(fs::exists(file)) << file;
    scenarios::UrdfRobotOptions o;
    o.type_name = "MobileKukaRobot";
    o.dof = 10;
    o.angle_coordinates = {2};
    o.root_translation = Eigen::Vector3d(0, 0, -0.2);
    model_ = scenarios::loadUrdfRobot(file.string(), o).model;
  }
  Eigen::Vector3d tcp(const std::vector<double>& q) const { return linkPose(*model_, q, "kuka_arm_7_point").translation(); }
  std::shared_ptr<const collision::RobotModel> model_;
};

TEST_P(KukaChain, ToolPointMatchesHandComputedPoses) {
  const Eigen::Vector3d base(0.4, -0.3, -0.2);  // arm base frame: the state's (x, y) at z = -0.2
  std::vector<double> q(10, 0.0);
  q[0] = base.x();
  q[1] = base.y();
  // All joints zero: straight up, 0.11 + 4 x 0.2 + 0.19 + 0.078 + 0.026 + 0.025 = 1.229 m.
  EXPECT_TRUE(tcp(q).isApprox(base + Eigen::Vector3d(0, 0, 1.229), 1e-9)) << tcp(q).transpose();
  // q2 (axis -y, 0.31 above the base) by +pi/2 lays the remaining 0.919 m along -x.
  q[4] = kPi / 2;
  EXPECT_TRUE(tcp(q).isApprox(base + Eigen::Vector3d(-0.919, 0, 0.31), 1e-9)) << tcp(q).transpose();
  // The base yaw turns it with the arm: -x becomes -y.
  q[2] = kPi / 2;
  EXPECT_TRUE(tcp(q).isApprox(base + Eigen::Vector3d(0, -0.919, 0.31), 1e-9)) << tcp(q).transpose();
  // q4 (axis +y, 0.71 above the base) by +pi/2 lays the last 0.519 m along +x.
  std::fill(q.begin() + 2, q.end(), 0.0);
  q[6] = kPi / 2;
  EXPECT_TRUE(tcp(q).isApprox(base + Eigen::Vector3d(0.519, 0, 0.71), 1e-9)) << tcp(q).transpose();
  // q1 and q7 turn about the vertical axis through the tool: the point stays where it is.
  std::fill(q.begin() + 2, q.end(), 0.0);
  q[3] = 1.0;
  q[9] = -2.0;
  EXPECT_TRUE(tcp(q).isApprox(base + Eigen::Vector3d(0, 0, 1.229), 1e-9)) << tcp(q).transpose();
}

INSTANTIATE_TEST_SUITE_P(Files, KukaChain,
                         ::testing::Values(std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data", std::string(FIBTREE_REFERENCE_DIR)),
                         [](const auto& info) { return info.index == 0 ? std::string("Project") : std::string("Reference"); });

TEST(UrdfMesh, ScaleAndRpyApplyToTheMesh) {
  writeFile("meshes/cube.stl", unitCubeStl());
  const fs::path urdf = writeFile("mesh_robot.urdf", R"(<?xml version="1.0"?>
<robot name="m">
  <link name="world"/>
  <link name="lx"/>
  <link name="body"><collision><origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
    <geometry><mesh filename="meshes/cube.stl" scale="2 1 0.5"/></geometry></collision></link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="lx"/><axis xyz="1 0 0"/><limit lower="-5" upper="5" effort="1" velocity="1"/></joint>
  <joint name="y" type="prismatic"><parent link="lx"/><child link="body"/><axis xyz="0 1 0"/><limit lower="-5" upper="5" effort="1" velocity="1"/></joint>
</robot>)");
  const auto robot = scenarios::loadUrdfRobot(urdf.string(), options(2));
  ASSERT_EQ(robot.model->links().size(), 1u);
  const collision::Link& link = robot.model->links()[0];
  ASSERT_EQ(link.shape.type, collision::Shape::Type::Mesh);
  EXPECT_EQ(link.shape.triangles.size(), 12u);
  const std::vector<double> q = {1.0, 2.0};
  Eigen::Vector3d lo, hi;
  link.shape.worldBounds(linkPose(*robot.model, q, "body"), lo, hi);
  // Scaled to 2 x 1 x 0.5, turned a quarter about z (x and y swap), lifted 0.5, moved to (1, 2).
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(1 - 0.5, 2 - 1.0, 0.25), 1e-6)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(1 + 0.5, 2 + 1.0, 0.75), 1e-6)) << hi.transpose();
}

TEST(UrdfMesh, MeshAndPrimitiveBoxAgreeWhereTheSurfaceDecides) {
  // FCL meshes are surfaces: a sphere wholly inside the mesh box touches no triangle, while the
  // primitive box reports it. Everywhere else the two must agree; spheres within 1e-6 of a
  // tangent are skipped.
  const fs::path stl = writeFile("meshes/cube.stl", unitCubeStl());
  const collision::Shape mesh = scenarios::loadMesh(stl.string(), Eigen::Vector3d(1.0, 2.0, 0.5));
  const collision::Shape box = collision::Shape::box({1.0, 2.0, 0.5});
  const auto seed = fibtree::testing::testSeed(7);
  spaces::Rng rng(seed);
  Eigen::Isometry3d pose_box = Eigen::Isometry3d::Identity();
  pose_box.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose_box.translation() = Eigen::Vector3d(0.2, -0.1, 0.4);
  int compared = 0, agreed = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d c(rng.uniform(-1.5, 1.5), rng.uniform(-2, 2), rng.uniform(-1, 2));
    const double r = rng.uniform(0.02, 0.4);
    // Signed distance from the sphere centre to the box (negative inside).
    const Eigen::Vector3d local = pose_box.inverse() * c;
    const Eigen::Vector3d half(0.5, 1.0, 0.25);
    const Eigen::Vector3d d = local.cwiseAbs() - half;
    const double outside = d.cwiseMax(0.0).norm();
    const double signed_distance = outside > 0 ? outside : d.maxCoeff();
    if (signed_distance < -r - 1e-6) continue;       // wholly inside: the surface cannot see it
    if (std::abs(signed_distance - r) < 1e-6) continue;  // tangent
    Eigen::Isometry3d pose_sphere = Eigen::Isometry3d::Identity();
    pose_sphere.translation() = c;
    const collision::Shape sphere = collision::Shape::sphere(r);
    const bool with_mesh = collision::fclShapesIntersect(mesh, pose_box, sphere, pose_sphere);
    const bool with_box = collision::shapesIntersect(box, pose_box, sphere, pose_sphere);
    ++compared;
    agreed += with_mesh == with_box;
    EXPECT_EQ(with_mesh, with_box) << "seed " << seed << " sample " << i << " centre " << c.transpose() << " r " << r;
  }
  EXPECT_GT(compared, 2000);
  EXPECT_EQ(agreed, compared);
}

TEST(UrdfMesh, ErrorsNameTheFile) {
  const std::string missing = (scratchDir() / "nope.urdf").string();
  try {
    scenarios::loadUrdfRobot(missing, options(2));
    FAIL();
  } catch (const scenarios::UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.urdf"), std::string::npos) << e.what();
  }
  const fs::path garbage = writeFile("meshes/garbage.stl", "this is not a mesh\n\x01\x02");
  EXPECT_THROW(scenarios::loadMesh(garbage.string(), Eigen::Vector3d::Ones()), scenarios::UrdfError);
}

TEST(UrdfMesh, GrownMeshLinksKeepTheirMarginAsClearance) {
  // A mesh cannot be grown like a primitive; the grown model keeps the margin as a distance.
  const fs::path stl = writeFile("meshes/cube.stl", unitCubeStl());
  collision::RobotModel cube("MeshCube", collision::BaseJoint::Spatial);
  cube.addLink("cube", scenarios::loadMesh(stl.string(), Eigen::Vector3d::Ones()), Eigen::Isometry3d::Identity());
  const collision::RobotModel grown = cube.inflated(0.1);
  EXPECT_DOUBLE_EQ(grown.links()[0].clearance, 0.1);
  auto world = std::make_shared<collision::World>();
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
  world->add("Post", collision::Shape::box({1.0, 1.0, 1.0}), at);  // its face at x = 1.5
  spaces::Space space;
  const std::vector<double> lo = {-5, -5, -5}, hi = {5, 5, 5};
  space.addReal(lo, hi, 0);
  auto check = [&](const collision::RobotModel& model, double x) {
    const collision::ValidityChecker checker(space, world, {{std::make_shared<collision::RobotModel>(model), 0}});
    collision::CollisionContext ctx;
    const std::vector<double> q = {x, 0.0, 0.0};
    return checker.isValid(q.data(), ctx);
  };
  // The cube's face at x + 0.5: gaps of 0.05 and 0.2 to the post.
  EXPECT_TRUE(check(cube, 0.95));
  EXPECT_FALSE(check(grown, 0.95));
  EXPECT_TRUE(check(grown, 0.8));
  EXPECT_FALSE(check(cube, 1.1));  // overlapping faces: a contact for both
  EXPECT_FALSE(check(grown, 1.1));
}

}  // namespace
