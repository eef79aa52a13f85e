// Partial fibrations: KUKA forward kinematics, the positional Jacobian, position-only IK, the
// task-space edge in the tree model, Jacobian propagation, and Fibration-RRT on partial edges.
#include <gtest/gtest.h>

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <numbers>

#include "fibtree/collision/kinematics.hpp"
#include "cli_run.hpp"
#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/partial_map.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "fibtree/scenarios/urdf.hpp"
#include "fixtures.hpp"
#include "goal_postures.hpp"
#include "task_steering.hpp"
#include "test_seed.hpp"

using namespace fibtree;
namespace fs = std::filesystem;

namespace {

constexpr const char* kTcp = "kuka_arm_7_point";

struct Arm {
  std::shared_ptr<const collision::RobotModel> model;
  spaces::Space space;
  std::shared_ptr<const collision::FrameKinematics> kinematics;
};

Arm loadArm(bool mobile, const Eigen::Vector3d& translation = Eigen::Vector3d::Zero()) {
  const fs::path dir = fs::path(FIBTREE_SOURCE_DIR) / "scenarios/data/robots/kuka_lwr";
  scenarios::UrdfRobotOptions o;
  o.type_name = mobile ? "MobileKukaRobotTaskSpace" : "KukaRobotTaskSpace";
  o.dof = mobile ? 10 : 7;
  if (mobile) {
    o.angle_coordinates = {2};
    o.root_translation = Eigen::Vector3d(0, 0, -0.2);
  } else if (!translation.isZero()) {
    o.root_translation = translation;
  }
  auto urdf = scenarios::loadUrdfRobot((dir / (mobile ? "kuka_endeffector_mobile.urdf" : "kuka_endeffector.urdf")).string(), o);
  Arm arm;
  arm.model = urdf.model;
  arm.space = urdf.model->makeSpace(urdf.lower, urdf.upper, 0);
  arm.kinematics = std::make_shared<collision::FrameKinematics>(arm.model, arm.space, kTcp);
  return arm;
}

}  // namespace

TEST(Kinematics, ToolPointAtZeroJoints) {
  const Arm fixed = loadArm(false);
  std::vector<double> q(7, 0.0);
  EXPECT_TRUE(fixed.kinematics->position(q.data()).isApprox(Eigen::Vector3d(0, 0, 1.229), 1e-12));
  const Arm mobile = loadArm(true);
  std::vector<double> m(10, 0.0);
  EXPECT_TRUE(mobile.kinematics->position(m.data()).isApprox(Eigen::Vector3d(0, 0, 1.029), 1e-12));
  const Arm shifted = loadArm(false, Eigen::Vector3d(0, -0.15, 0));
  EXPECT_TRUE(shifted.kinematics->position(q.data()).isApprox(Eigen::Vector3d(0, -0.15, 1.229), 1e-12));
}

TEST(Kinematics, ToolPointAgreesWithTheLinkChain) {
  const std::uint64_t seed = fibtree::testing::testSeed(11);
  spaces::Rng rng(seed);
  for (bool mobile : {false, true}) {
    const Arm arm = loadArm(mobile);
    const auto& links = arm.model->links();
    const auto point = std::find_if(links.begin(), links.end(), [](const auto& l) { return l.name == kTcp; });
    ASSERT_NE(point, links.end());
    std::vector<Eigen::Isometry3d> poses(links.size());
    std::vector<double> q(static_cast<std::size_t>(arm.space.storageSize()));
    for (int k = 0; k < 1000; ++k) {
      arm.space.sampleUniform(rng, q.data());
      arm.model->linkPoses(q.data(), poses.data());
      const Eigen::Vector3d chain = poses[static_cast<std::size_t>(point - links.begin())].translation();
      EXPECT_LT((chain - arm.kinematics->position(q.data())).norm(), 1e-12);
    }
  }
}

TEST(Kinematics, UnknownFrameIsNamed) {
  const Arm arm = loadArm(false);
  try {
    collision::FrameKinematics bad(arm.model, arm.space, "kuka_arm_9_point");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kuka_arm_9_point"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(kTcp), std::string::npos) << e.what();  // lists the frames it has
  }
}

TEST(Kinematics, JacobianMatchesCentralDifferences) {
  const std::uint64_t seed = fibtree::testing::testSeed(12);
  spaces::Rng rng(seed);
  for (bool mobile : {false, true}) {
    const Arm arm = loadArm(mobile);
    const int n = arm.space.storageSize();
    std::vector<double> q(static_cast<std::size_t>(n));
    Eigen::Matrix<double, 3, Eigen::Dynamic> jac;
    double worst = 0.0;
    const double h = 1e-6;
    for (int k = 0; k < 1000; ++k) {
      arm.space.sampleUniform(rng, q.data());
      arm.kinematics->jacobian(q.data(), jac);
      for (int i = 0; i < n; ++i) {
        std::vector<double> a = q, b = q;
        a[static_cast<std::size_t>(i)] += h;
        b[static_cast<std::size_t>(i)] -= h;
        const Eigen::Vector3d fd = (arm.kinematics->position(a.data()) - arm.kinematics->position(b.data())) / (2 * h);
        worst = std::max(worst, (fd - jac.col(i)).cwiseAbs().maxCoeff());
      }
    }
    std::printf("%s arm: worst Jacobian error %.3g\n", mobile ? "mobile" : "fixed", worst);
    EXPECT_LT(worst, 1e-6);
  }
}

TEST(Kinematics, InverseKinematicsRoundTrips) {
  const std::uint64_t seed = fibtree::testing::testSeed(13);
  spaces::Rng rng(seed);
  for (bool mobile : {false, true}) {
    const Arm arm = loadArm(mobile);
    const collision::IkSettings ik;
    std::vector<double> q(static_cast<std::size_t>(arm.space.storageSize())), sol(q.size());
    collision::IkStats stats;
    int solved = 0;
    double worst = 0.0;
    for (int k = 0; k < 1000; ++k) {
      arm.space.sampleUniform(rng, q.data());
      const Eigen::Vector3d target = arm.kinematics->position(q.data());
      if (!arm.kinematics->solve(target, rng, sol.data(), ik, &stats)) continue;
      ++solved;
      worst = std::max(worst, (arm.kinematics->position(sol.data()) - target).cwiseAbs().maxCoeff());
      EXPECT_TRUE(arm.space.satisfiesBounds(sol.data()));
    }
    std::printf("%s arm: %d / 1000 lifts, worst error %.3g m, %.2f restarts and %.1f steps per lift\n",
                mobile ? "mobile" : "fixed", solved, worst, double(stats.restarts) / 1000, double(stats.iterations) / 1000);
    EXPECT_GE(solved, 990);
    EXPECT_LE(worst, ik.tolerance);
    EXPECT_EQ(stats.lifts, 1000u);
    EXPECT_EQ(stats.failures, static_cast<std::uint64_t>(1000 - solved));
  }
}

TEST(Kinematics, OutOfReachFailsAndIsCounted) {
  const Arm arm = loadArm(false);
  spaces::Rng rng(fibtree::testing::testSeed(14));
  std::vector<double> q(7);
  collision::IkStats stats;
  EXPECT_FALSE(arm.kinematics->solve(Eigen::Vector3d(3.2, 0, 0.5), rng, q.data(), {}, &stats));
  EXPECT_EQ(stats.lifts, 1u);
  EXPECT_EQ(stats.failures, 1u);
  EXPECT_EQ(stats.restarts, 10u);
  EXPECT_LE(stats.iterations, 10u * 501u);
}

TEST(Kinematics, AnInterruptedLiftStopsBeforeItsNextRestart) {
  // A stopping solve must not wait out ten restarts of a target out of reach: the interrupt is
  // polled before every restart after the first, and an interrupted lift is a failed one.
  const Arm arm = loadArm(false);
  std::vector<double> q(7);
  for (int polls_until_stop : {0, 3}) {
    spaces::Rng rng(fibtree::testing::testSeed(15));
    int polls = 0;
    struct Countdown {
      int* polls;
      int limit;
    } const countdown{&polls, polls_until_stop};
    const auto stopAfterLimit = [](const void* p) {
      const auto* c = static_cast<const Countdown*>(p);
      return ++*c->polls > c->limit;
    };
    collision::IkStats stats;
    EXPECT_FALSE(arm.kinematics->solve(Eigen::Vector3d(3.2, 0, 0.5), rng, q.data(), {}, &stats,
                                       collision::Interrupt{stopAfterLimit, &countdown}));
    EXPECT_EQ(stats.restarts, static_cast<std::uint64_t>(polls_until_stop + 1)) << polls_until_stop;
    EXPECT_EQ(stats.failures, 1u);
    EXPECT_EQ(polls, polls_until_stop + 1);
  }
}

TEST(Kinematics, SameSeedSameLift) {
  const Arm arm = loadArm(true);
  std::vector<double> a(10), b(10);
  spaces::Rng r1(5), r2(5);
  ASSERT_TRUE(arm.kinematics->solve(Eigen::Vector3d(0.5, 0.3, 0.7), r1, a.data(), {}));
  ASSERT_TRUE(arm.kinematics->solve(Eigen::Vector3d(0.5, 0.3, 0.7), r2, b.data(), {}));
  EXPECT_EQ(a, b);
}

namespace {

// A fixed KUKA arm (no floor: the arm base's cover reaches 1 mm below z = 0) in front of a wall (front face x = 0.425), a bar sticking out of the wall
// between the start and goal TCPs, and the TCP node on the slab x in [0.39, 0.43] (VerticalMaze's
// box without the maze). Start and goal are lifted from TCP targets by IK and checked.
struct WallProblem {
  engine::Problem problem;
  Arm arm;
};

std::vector<double> liftValid(const Arm& arm, const collision::ValidityChecker& checker, const Eigen::Vector3d& tcp,
                              spaces::Rng& rng) {
  collision::CollisionContext ctx;
  std::vector<double> q(static_cast<std::size_t>(arm.space.storageSize()));
  for (int attempt = 0; attempt < 200; ++attempt)
    if (arm.kinematics->solve(tcp, rng, q.data(), {}) && checker.isValid(q.data(), ctx)) return q;
  ADD_FAILURE() << "no valid lift of " << tcp.transpose();
  return q;
}

WallProblem wallProblem(bool with_bar) {
  WallProblem w;
  w.arm = loadArm(false);
  auto world = std::make_shared<collision::World>();
  world->add("wall", collision::Shape::box({0.15, 2.0, 1.5}), Eigen::Isometry3d(Eigen::Translation3d(0.5, 0, 0.75)));
  if (with_bar)
    world->add("bar", collision::Shape::box({0.08, 0.1, 0.3}), Eigen::Isometry3d(Eigen::Translation3d(0.41, 0.05, 0.95)));
  engine::Problem& p = w.problem;
  p.name = "ArmAtWall";
  p.world = world;
  p.space = w.arm.space;
  p.space.setMetric(spaces::Metric::LInfinity);
  p.robots.push_back({"Robot1", w.arm.model, w.arm.space, 0, 0, {}, {}});
  const std::vector<double> lo{0.39, -0.5, 0.0}, hi{0.43, 0.5, 2.0};
  auto sphere = std::make_shared<const collision::RobotModel>(collision::makeSphereRobot(0.01));
  engine::FibrationTree tree;
  std::vector<int> axes(7);
  for (int i = 0; i < 7; ++i) axes[static_cast<std::size_t>(i)] = i;
  tree.addNode("Robot1", {{"Robot1", w.arm.model, w.arm.space, axes}});
  const int tcp = tree.addNode("Robot2", {{"Robot2", sphere, sphere->makeSpace(lo, hi, 0), {0, 1, 2}}});
  tree.connectPartial(0, tcp, std::make_shared<engine::TaskSpaceMap>(std::vector<engine::TaskArm>{{w.arm.kinematics, 0}}));
  tree.finish(spaces::Metric::LInfinity);
  p.tree = tree;
  spaces::Rng rng(3);
  const auto checker = p.makeChecker();
  p.start = liftValid(w.arm, *checker, {0.4, 0.35, 0.95}, rng);
  p.goal = liftValid(w.arm, *checker, {0.4, -0.25, 0.95}, rng);
  p.goal_threshold = 0.025;  // VerticalMaze's, on the TCP
  p.goal_map = tree.node(1).partial;
  p.goal_task = {0.4, -0.25, 0.95};
  p.validate();
  return w;
}

}  // namespace

TEST(PartialEdge, TreeModelProjectsAndLifts) {
  const WallProblem w = wallProblem(false);
  const engine::FibrationTree& tree = w.problem.tree;
  EXPECT_EQ(tree.kindBelow(0), engine::FibrationKind::Partial);
  EXPECT_TRUE(tree.fiberAxes(0).empty());
  ASSERT_NE(tree.partialMap(1), nullptr);
  EXPECT_NE(tree.describe().find("partial"), std::string::npos) << tree.describe();
  const auto tcp = tree.projectFromRoot(1, w.problem.start.data());
  EXPECT_TRUE(Eigen::Vector3d(tcp[0], tcp[1], tcp[2]).isApprox(w.arm.kinematics->position(w.problem.start.data()), 1e-12));
  // project(lift(x)) = x on the TCP node.
  spaces::Rng rng(fibtree::testing::testSeed(21));
  std::vector<double> x(3), q(7), back(3);
  int lifted = 0;
  for (int k = 0; k < 200; ++k) {
    tree.node(1).space.sampleUniform(rng, x.data());
    if (!tree.partialMap(1)->lift(x.data(), rng, q.data())) continue;
    ++lifted;
    ASSERT_TRUE(tree.project(1, q.data(), back.data()));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)], 1e-6);
  }
  EXPECT_GT(lifted, 90);  // z in [0, 2]: the upper part of the slab is out of reach
  // Out of the joint limits: no image.
  std::vector<double> outside(7, 0.0);
  outside[1] = 2.0;  // q2 in [-1.5708, 1.5708]
  EXPECT_FALSE(tree.project(1, outside.data(), back.data()));
  EXPECT_TRUE(std::isnan(back[0]));
  EXPECT_THROW(tree.insert(1, x.data(), q.data()), std::logic_error);
}

TEST(PartialEdge, MixedTreeParallelOverArmsWithPartialChildren) {
  const Arm a = loadArm(false, {0, -0.15, 0}), b = loadArm(false, {0, 0.15, 0});
  auto sphere = std::make_shared<const collision::RobotModel>(collision::makeSphereRobot(0.01));
  const std::vector<double> lo{0.38, -0.5, 0.0}, hi{0.43, 0.5, 2.0};
  std::vector<int> first(7), second(7);
  for (int i = 0; i < 7; ++i) {
    first[static_cast<std::size_t>(i)] = i;
    second[static_cast<std::size_t>(i)] = 7 + i;
  }
  engine::FibrationTree tree;
  tree.addNode("RobotAll", {{"Robot1", a.model, a.space, first}, {"Robot2", b.model, b.space, second}});
  const int n1 = tree.addNode("Robot1", {{"Robot1", a.model, a.space, first}});
  const int n2 = tree.addNode("Robot2", {{"Robot2", b.model, b.space, second}});
  tree.connect(0, n1);
  tree.connect(0, n2);
  const int t1 = tree.addNode("Robot1Tcp", {{"Robot1Tcp", sphere, sphere->makeSpace(lo, hi, 0), {0, 1, 2}}});
  const int t2 = tree.addNode("Robot2Tcp", {{"Robot2Tcp", sphere, sphere->makeSpace(lo, hi, 0), {0, 1, 2}}});
  // The arm nodes' coordinates are root coordinates 0..6 and 7..13: each map reads those.
  tree.connectPartial(n1, t1, std::make_shared<engine::TaskSpaceMap>(std::vector<engine::TaskArm>{{a.kinematics, 0}}));
  tree.connectPartial(n2, t2, std::make_shared<engine::TaskSpaceMap>(std::vector<engine::TaskArm>{{b.kinematics, 0}}));
  tree.finish(spaces::Metric::LInfinity);
  EXPECT_EQ(tree.kindBelow(0), engine::FibrationKind::Parallel);
  EXPECT_EQ(tree.kindBelow(n1), engine::FibrationKind::Partial);
  EXPECT_EQ(tree.kindBelow(n2), engine::FibrationKind::Partial);
  EXPECT_EQ(tree.node(t2).anchor, t2);
  std::vector<double> root(14, 0.0);
  root[7 + 1] = 0.5;
  const auto x2 = tree.projectFromRoot(t2, root.data());
  EXPECT_TRUE(Eigen::Vector3d(x2[0], x2[1], x2[2]).isApprox(b.kinematics->position(root.data() + 7), 1e-12));
  const auto x1 = tree.projectFromRoot(t1, root.data());
  EXPECT_TRUE(Eigen::Vector3d(x1[0], x1[1], x1[2]).isApprox(Eigen::Vector3d(0, -0.15, 1.229), 1e-12));
}

TEST(PartialEdge, BadPartialEdgesAreRefused) {
  const Arm a = loadArm(false);
  auto sphere = std::make_shared<const collision::RobotModel>(collision::makeSphereRobot(0.01));
  std::vector<int> axes(7);
  for (int i = 0; i < 7; ++i) axes[static_cast<std::size_t>(i)] = i;
  auto map = std::make_shared<engine::TaskSpaceMap>(std::vector<engine::TaskArm>{{a.kinematics, 0}});
  {  // a TCP node of 2 coordinates
    engine::FibrationTree tree;
    tree.addNode("Arm", {{"Arm", a.model, a.space, axes}});
    spaces::Space plane = spaces::Space::realVector(std::vector<double>{0, 0}, std::vector<double>{1, 1});
    tree.connectPartial(0, tree.addNode("Tcp", {{"Tcp", sphere, plane, {0, 1}}}), map);
    EXPECT_THROW(tree.finish(spaces::Metric::LInfinity), engine::TreeError);
  }
  {  // a map that reads coordinates the parent does not have
    engine::FibrationTree tree;
    tree.addNode("Arm", {{"Arm", a.model, a.space, axes}});
    auto far = std::make_shared<engine::TaskSpaceMap>(std::vector<engine::TaskArm>{{a.kinematics, 3}});
    const std::vector<double> lo{0, 0, 0}, hi{1, 1, 1};
    tree.connectPartial(0, tree.addNode("Tcp", {{"Tcp", sphere, sphere->makeSpace(lo, hi, 0), {0, 1, 2}}}), far);
    EXPECT_THROW(tree.finish(spaces::Metric::LInfinity), engine::TreeError);
  }
}

namespace {

// The wall problem's arm with its task-space map, in an empty world (so that every edge can
// arrive unless a joint limit stops it), with a checker and a motion validator over it.
struct UnobstructedArm {
  WallProblem wall;
  std::shared_ptr<const engine::TaskSpaceMap> map;
  std::shared_ptr<collision::ValidityChecker> checker;
  std::shared_ptr<collision::MotionValidator> motion;
};

UnobstructedArm unobstructedArm() {
  UnobstructedArm u{wallProblem(false), nullptr, nullptr, nullptr};
  const engine::FibrationTree& tree = u.wall.problem.tree;
  u.map = std::dynamic_pointer_cast<const engine::TaskSpaceMap>(tree.node(1).partial);
  u.checker = std::make_shared<collision::ValidityChecker>(tree.node(0).space, std::make_shared<collision::World>(),
                                                           std::vector<collision::RobotPlacement>{{u.wall.arm.model, 0}}, true);
  u.motion = std::make_shared<collision::MotionValidator>(u.checker, 0.001);
  return u;
}

}  // namespace

TEST(PartialEdge, PropagationFollowsTheTcpLine) {
  const UnobstructedArm u = unobstructedArm();
  const WallProblem& w = u.wall;
  const engine::FibrationTree& tree = w.problem.tree;
  const auto& map = u.map;
  ASSERT_TRUE(map);
  const auto& checker = u.checker;
  const auto& motion = u.motion;
  const engine::detail::TaskSteering steering(map, tree.node(1).space, motion);
  spaces::Rng rng(fibtree::testing::testSeed(22));
  collision::CollisionContext ctx;
  int arrived = 0, edges = 0;
  std::vector<double> qa(7), qb(7), out;
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d xa(0.4, rng.uniform(-0.4, 0.4), rng.uniform(0.6, 1.1));
    const Eigen::Vector3d xb(0.4, rng.uniform(-0.4, 0.4), rng.uniform(0.6, 1.1));
    if (!w.arm.kinematics->solve(xa, rng, qa.data(), {}) || !w.arm.kinematics->solve(xb, rng, qb.data(), {})) continue;
    if (!checker->isValid(qa.data(), ctx)) continue;
    out.clear();
    steering.steer(qa.data(), qb.data(), ctx, out);
    if (out.empty()) continue;
    ++edges;
    const std::size_t states = out.size() / 7;
    const double* prev = qa.data();
    for (std::size_t s = 0; s < states; ++s) {
      const double* q = out.data() + 7 * s;
      const Eigen::Vector3d x = w.arm.kinematics->position(q);
      // Distance from the segment xa-xb.
      const Eigen::Vector3d d = xb - xa;
      const double t = std::clamp((x - xa).dot(d) / d.squaredNorm(), 0.0, 1.0);
      EXPECT_LT((x - (xa + t * d)).norm(), 0.005) << "edge " << k << " state " << s;
      EXPECT_TRUE(checker->isValid(q, ctx));
      EXPECT_TRUE(motion->checkMotion(prev, q, ctx));
      if (s + 1 < states) {
        double gap = 0.0;
        for (int i = 0; i < 7; ++i) gap += (q[i] - prev[i]) * (q[i] - prev[i]);
        EXPECT_GE(std::sqrt(gap), 0.05 - 1e-12);
      }
      prev = q;
    }
    if ((w.arm.kinematics->position(prev) - xb).norm() < 1e-3) ++arrived;
  }
  std::printf("%d edges, %d arrived within 1 mm\n", edges, arrived);
  EXPECT_GT(edges, 40);
  EXPECT_GT(arrived, edges / 2);  // the others stop where a joint would cross its limit
}

// Limit saturation holds a joint at its limit instead of ending the edge; a steered tool axis
// arrives at the target's axis. Edges start at lifts with a joint near its limit (as the first
// valid start lift of vertical-maze was).
TEST(PartialEdge, SaturatedControllerPassesJointLimitsAndSteersTheToolAxis) {
  const UnobstructedArm u = unobstructedArm();
  const WallProblem& w = u.wall;
  const engine::FibrationTree& tree = w.problem.tree;
  const auto& map = u.map;
  ASSERT_TRUE(map);
  const auto& motion = u.motion;
  engine::detail::PropagationSettings authors, steered;
  authors.saturate_limits = false;
  steered.steer_tool_axis = true;
  const engine::detail::TaskSteering saturating(map, tree.node(1).space, motion), stopping(map, tree.node(1).space, motion, authors),
      axis(map, tree.node(1).space, motion, steered);
  const std::uint64_t seed = fibtree::testing::testSeed(23);
  spaces::Rng rng(seed);
  const spaces::Space& arm = w.arm.space;
  int edges = 0, arrived_saturating = 0, arrived_stopping = 0, arrived_axis = 0, axis_on_target = 0;
  std::vector<double> qa(7), qb(7);
  Eigen::Matrix<double, 3, Eigen::Dynamic> jac(3, 7);
  Eigen::Matrix3d ra, rb, rend;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d xa(0.4, rng.uniform(-0.4, 0.4), rng.uniform(0.6, 1.1));
    const Eigen::Vector3d xb(0.4, rng.uniform(-0.4, 0.4), rng.uniform(0.6, 1.1));
    const int joint = static_cast<int>(rng.below(7));
    bool found = false;  // a lift of xa with `joint` within 0.05 rad of a limit
    for (int t = 0; t < 50 && !found; ++t) {
      if (!w.arm.kinematics->solve(xa, rng, qa.data(), {})) continue;
      const double lo = arm.lowerBound(joint), hi = arm.upperBound(joint);
      found = qa[static_cast<std::size_t>(joint)] < lo + 0.05 || qa[static_cast<std::size_t>(joint)] > hi - 0.05;
    }
    if (!found || !w.arm.kinematics->solve(xb, rng, qb.data(), {})) continue;
    ++edges;
    auto arrives = [&](const engine::detail::TaskSteering& s, Eigen::Matrix3d* end_rotation) {
      const auto iterates = s.controller(0, qa.data(), qb.data());
      for (const auto& q : iterates) EXPECT_TRUE(arm.satisfiesBounds(q.data())) << "seed " << seed << " edge " << k;
      if (iterates.empty()) return false;
      if (end_rotation) w.arm.kinematics->jacobians(iterates.back().data(), jac, nullptr, end_rotation);
      return (w.arm.kinematics->position(iterates.back().data()) - xb).norm() < 1e-3;
    };
    arrived_saturating += arrives(saturating, nullptr);
    arrived_stopping += arrives(stopping, nullptr);
    if (arrives(axis, &rend)) {
      ++arrived_axis;
      w.arm.kinematics->jacobians(qb.data(), jac, nullptr, &rb);
      axis_on_target += rend.col(2).dot(rb.col(2)) > std::cos(0.05);
    }
  }
  std::printf("%d edges from near a limit: %d arrive saturated, %d stopping at the limit; with the tool axis steered %d "
              "arrive, %d of them within 0.05 rad of the target's axis\n",
              edges, arrived_saturating, arrived_stopping, arrived_axis, axis_on_target);
  EXPECT_GT(edges, 40) << "seed " << seed;
  EXPECT_GT(arrived_saturating, arrived_stopping) << "seed " << seed;
  EXPECT_GT(arrived_saturating, edges * 2 / 3) << "seed " << seed;
  EXPECT_GT(arrived_axis, edges / 2) << "seed " << seed;
  EXPECT_GT(axis_on_target, arrived_axis * 3 / 4) << "seed " << seed;
}

TEST(PartialEdge, FibrationRrtSolvesAnArmAtAWall) {
  const WallProblem w = wallProblem(true);
  engine::PlannerSettings s;
  s.seed = 2;  // about 2.5 s at one thread (seed 1: 11 s)
  s.threads = 1;
  s.time_limit_s = 120;
  const engine::Result r = engine::solve(w.problem, s);
  ASSERT_TRUE(r.solved()) << engine::toString(r.status) << " " << r.message;
  const engine::PathCheck check = engine::checkPath(w.problem, r.path);
  EXPECT_TRUE(check.valid) << check.reason;
  ASSERT_EQ(r.nodes.size(), 2u);
  // Restriction samples of the arm are lifted TCP samples; part of the TCP box is out of reach.
  EXPECT_GT(r.nodes[0].lift_attempts, 0u);
  EXPECT_GT(r.nodes[0].lift_failures, 0u);
  EXPECT_LT(r.nodes[0].lift_failures, r.nodes[0].lift_attempts);
  EXPECT_LE((w.arm.kinematics->position(r.path.back().data()) - Eigen::Vector3d(0.4, -0.25, 0.95)).norm(), 0.025);
  std::printf("time %.2f s, iterations %llu, lifts %llu (failed %llu)\n", r.time_s,
              static_cast<unsigned long long>(r.iterations), static_cast<unsigned long long>(r.nodes[0].lift_attempts),
              static_cast<unsigned long long>(r.nodes[0].lift_failures));
}

namespace {

// FIBTREE_REFERENCE_DIR in the environment points a worktree's build at the shared data.
const fs::path kReference = std::getenv("FIBTREE_REFERENCE_DIR") ? std::getenv("FIBTREE_REFERENCE_DIR") : FIBTREE_REFERENCE_DIR;

scenarios::LoadOptions projectData() {
  scenarios::LoadOptions o;
  o.data_dir = (fs::path(FIBTREE_SOURCE_DIR) / "scenarios/data").string();
  return o;
}

// One fixed arm and its TCP sphere; FRAME, GOAL and EXTRA are replaced per case.
const std::string kArmScenario = R"(name: ArmProbe
obstacles:
  Box: {type: box, position: [0.5, 0, 0.75], size: [0.15, 2.0, 1.5]}
robots:
  Robot1: {name: KukaRobotTaskSpace, root: True}
  Robot2: {name: SphereRobot, lower_limits: [0.3, -1, 0], upper_limits: [3, 1, 2]}
projections:
  Projection1: {name: ProjectionTaskSpace, connection: [Robot1, Robot2]FRAME}
problem:
  start: {type: task, Robot2: {config: [0.4, 0.35, 0.95]}}
  goal: {type: task, threshold: 0.025, GOAL}
)";

std::string armScenario(const std::string& frame, const std::string& goal) {
  std::string s = kArmScenario;
  s.replace(s.find("FRAME"), 5, frame);
  s.replace(s.find("GOAL"), 4, goal);
  return s;
}

void expectBadInput(const std::string& yaml, const std::string& field, const std::string& words) {
  try {
    scenarios::loadText(yaml, "probe.yaml", projectData());
    ADD_FAILURE() << "loaded";
  } catch (const scenarios::ScenarioError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("probe.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(TaskScenario, TaskStartAndGoalAreLiftedByIk) {
  const engine::Problem p = scenarios::loadText(armScenario("", "Robot2: {config: [0.4, -0.25, 0.95]}"), "probe.yaml", projectData());
  EXPECT_EQ(p.space.dof(), 7);
  EXPECT_EQ(p.tree.kindBelow(0), engine::FibrationKind::Partial);
  const auto start_tcp = p.tree.projectFromRoot(1, p.start.data());
  EXPECT_LT((Eigen::Vector3d(start_tcp[0], start_tcp[1], start_tcp[2]) - Eigen::Vector3d(0.4, 0.35, 0.95)).norm(), 1e-4);
  EXPECT_LT(p.goalDistance(p.goal.data()), 1e-4);
  EXPECT_TRUE(p.inGoal(p.goal.data()));
  EXPECT_FALSE(p.inGoal(p.start.data()));
  EXPECT_TRUE(p.makeChecker()->explainInvalid(p.start.data()).empty());
  // Seeded: the same file lifts to the same states.
  const engine::Problem again = scenarios::loadText(armScenario("", "Robot2: {config: [0.4, -0.25, 0.95]}"), "probe.yaml", projectData());
  EXPECT_EQ(p.start, again.start);
  EXPECT_EQ(p.goal, again.goal);
}

TEST(TaskScenario, BadInputNamesFileAndField) {
  expectBadInput(armScenario(", frame: kuka_arm_9_point", "Robot2: {config: [0.4, -0.25, 0.95]}"),
                 "projections.Projection1.frame", "has no frame 'kuka_arm_9_point'");
  expectBadInput(armScenario("", "Robot2: {config: [2.9, 0, 0.95]}"), "problem.goal", "out of reach");
  // In reach, but every solution puts the arm into the box (the TCP deep inside it).
  expectBadInput(armScenario("", "Robot2: {config: [0.5, 0, 0.9]}"), "problem.goal", "in collision");
  expectBadInput(armScenario("", "Robot1: {config: [0.4, -0.25, 0.95]}"), "problem.goal.Robot1", "not the TCP robot");
  expectBadInput(armScenario("", "max_iterations: 5"), "problem.goal.Robot2", "every TCP robot needs a target");
  expectBadInput(armScenario("", "Robot2: {config: [5, 0, 0.95]}"), "problem.goal.Robot2.config", "outside");
}

struct TaskFile {
  std::string file;
  int dof, nodes;
  engine::FibrationKind below_root;
  double threshold;
};

class TaskSpaceFiles : public ::testing::TestWithParam<TaskFile> {};

TEST_P(TaskSpaceFiles, LoadUnchanged) {
  if (!fs::is_directory(kReference)) GTEST_SKIP() << "reference data absent (" << kReference << ")";
  const TaskFile t = GetParam();
  scenarios::LoadOptions o;
  o.data_dir = kReference.string();
  const engine::Problem p = scenarios::loadFile((kReference / "scenarios/03_taskspace" / t.file).string(), o);
  EXPECT_EQ(p.space.dof(), t.dof);
  EXPECT_EQ(p.tree.size(), t.nodes);
  EXPECT_EQ(p.tree.kindBelow(0), t.below_root);
  EXPECT_DOUBLE_EQ(p.goal_threshold, t.threshold);
  int partial = 0;
  for (int i = 0; i < p.tree.size(); ++i) partial += p.tree.partialMap(i) != nullptr;
  EXPECT_EQ(partial, (t.nodes - 1) / 2 + (t.nodes == 2 ? 1 : 0));
  EXPECT_LT(p.goalDistance(p.goal.data()), 1e-4 * partial);
  EXPECT_TRUE(p.makeChecker()->explainInvalid(p.start.data()).empty());
  EXPECT_TRUE(p.makeChecker()->explainInvalid(p.goal.data()).empty());
}

INSTANTIATE_TEST_SUITE_P(Set03, TaskSpaceFiles,
                         ::testing::Values(TaskFile{"01_VerticalMaze.yaml", 7, 2, engine::FibrationKind::Partial, 0.025},
                                           TaskFile{"02_MultiRobotVerticalWall.yaml", 14, 5, engine::FibrationKind::Parallel, 0.05},
                                           TaskFile{"03_MobileManipulators.yaml", 30, 7, engine::FibrationKind::Parallel, 0.5}),
                         [](const auto& info) { return info.param.file.substr(3, info.param.file.size() - 8); });

// ---- Issue 11, task space: TCP-keyed nearest neighbours, Task-RRT, the built-in scenarios ----

TEST(TcpNearest, KeyedIndexMatchesBruteForce) {
  // Vertices of a 7-D arm state followed by their 3-D TCP key; the index searches the keys under
  // L-infinity. Compared with a brute-force scan over the keys (ties: the smaller id).
  const std::uint64_t seed = fibtree::testing::testSeed(31);
  spaces::Rng rng(seed);
  const Arm arm = loadArm(false);
  const int n = 7, k = 3;
  engine::TreeStore store(n + k, 1 << 14);
  std::vector<double> lo(3, -1e9), hi(3, 1e9);
  spaces::Space key = spaces::Space::realVector(lo, hi);
  key.setMetric(spaces::Metric::LInfinity);
  engine::NearestIndex index(key, store, n);
  std::vector<double> row(n + k), query(n), qkey(3);
  for (int v = 0; v < 3000; ++v) {
    arm.space.sampleUniform(rng, row.data());
    const Eigen::Vector3d p = arm.kinematics->position(row.data());
    for (int i = 0; i < 3; ++i) row[static_cast<std::size_t>(n + i)] = p[i];
    store.add(row.data(), v == 0 ? engine::kNoVertex : 0);
    index.update();
    if (v % 50 != 0) continue;
    for (int q = 0; q < 20; ++q) {
      arm.space.sampleUniform(rng, query.data());
      const Eigen::Vector3d x = arm.kinematics->position(query.data());
      for (int i = 0; i < 3; ++i) qkey[static_cast<std::size_t>(i)] = x[i];
      double best = std::numeric_limits<double>::infinity();
      engine::VertexId best_id = engine::kNoVertex;
      for (std::size_t id = 0; id < store.size(); ++id) {
        const double d = key.distance(qkey.data(), store.state(static_cast<engine::VertexId>(id)) + n);
        if (d < best) {
          best = d;
          best_id = static_cast<engine::VertexId>(id);
        }
      }
      double got = 0.0;
      ASSERT_EQ(index.nearest(qkey.data(), &got), best_id) << "seed " << seed << " vertices " << store.size();
      EXPECT_EQ(got, best);
    }
  }
}

namespace {

// Every state's TCPs inside their node boxes widened by the propagation's tolerance (5 mm).
void expectTcpsInBoxes(const engine::Problem& p, const std::vector<std::vector<double>>& path) {
  for (int i = 1; i < p.tree.size(); ++i) {
    if (!p.tree.partialMap(i)) continue;
    const spaces::Space& box = p.tree.node(i).space;
    for (std::size_t s = 0; s < path.size(); ++s) {
      const auto tcp = p.tree.projectFromRoot(i, path[s].data());
      for (int c = 0; c < box.storageSize(); ++c) {
        EXPECT_GE(tcp[static_cast<std::size_t>(c)], box.lowerBound(c) - 0.005 - 1e-9) << p.tree.node(i).name << " state " << s;
        EXPECT_LE(tcp[static_cast<std::size_t>(c)], box.upperBound(c) + 0.005 + 1e-9) << p.tree.node(i).name << " state " << s;
      }
    }
  }
}

// Fibration-RRT at one thread on built-in `name`: solved within `max_vertices` per tree (0: no
// bound) and `limit` seconds, with a path that re-checks and keeps every TCP in its box.
void expectSolvesAndChecks(const std::string& name, std::uint64_t seed, std::size_t max_vertices, double limit,
                           const std::function<void(engine::PlannerSettings&)>& adjust = {}) {
  const engine::Problem p = scenarios::loadFile(scenarios::resolve(name), scenarios::LoadOptions{});
  engine::PlannerSettings s;
  if (adjust) adjust(s);
  s.seed = seed;
  s.threads = 1;
  s.time_limit_s = limit;
  if (max_vertices) s.max_vertices = max_vertices;
  const engine::Result r = engine::solve(p, s);
  ASSERT_TRUE(r.solved()) << name << ": " << engine::toString(r.status) << " " << r.message;
  const engine::PathCheck check = engine::checkPath(p, r.path);
  EXPECT_TRUE(check.valid) << name << ": " << check.reason;
  expectTcpsInBoxes(p, r.path);
  std::printf("%s: %.2f s, %zu vertices, %zu states\n", name.c_str(), r.time_s, static_cast<std::size_t>(r.vertices),
              r.path.size());
}

}  // namespace

TEST(BuiltInTaskScenarios, MirrorTheAuthorsFiles) {
  struct Case {
    const char* name;
    int dof, nodes;
    engine::FibrationKind below_root;
    double threshold;
  };
  for (const Case& c : {Case{"vertical-maze", 7, 2, engine::FibrationKind::Partial, 0.025},
                        Case{"fixed-on-wall", 14, 5, engine::FibrationKind::Parallel, 0.05},
                        Case{"mobile-manipulators", 30, 7, engine::FibrationKind::Parallel, 0.5}}) {
    const engine::Problem p = scenarios::loadFile(scenarios::resolve(c.name), scenarios::LoadOptions{});
    EXPECT_EQ(p.space.dof(), c.dof) << c.name;
    EXPECT_EQ(p.tree.size(), c.nodes) << c.name;
    EXPECT_EQ(p.tree.kindBelow(0), c.below_root) << c.name;
    EXPECT_DOUBLE_EQ(p.goal_threshold, c.threshold) << c.name;
    EXPECT_TRUE(p.makeChecker()->explainInvalid(p.start.data()).empty()) << c.name;
    EXPECT_TRUE(p.makeChecker()->explainInvalid(p.goal.data()).empty()) << c.name;
    EXPECT_TRUE(p.inGoal(p.goal.data())) << c.name;
  }
}

// Seeds chosen once (one thread; a few seconds each on an idle core). The Wall and the maze are
// budgeted by vertices (one thread: the search of a seed does not depend on the clock); the maze's
// partial section search solves it with about 3,000.
// Seed 2 of the Wall is the root's own search as it was before the goal-posture schedules and the
// frontier's share (27,206 root vertices): with both it took 253,037 and 74 s (2026-12-22), with
// the schedules alone off it ran out of this budget (the root weighs 4 x 16 against its arms);
// seed 1 below runs the defaults.
TEST(BuiltInTaskScenarios, FixedOnWallSolvesAndChecks) {
  expectSolvesAndChecks("fixed-on-wall", 2, 40000, 600, [](engine::PlannerSettings& s) {
    s.goal_posture_share = 0.0;
    s.unsolved_share = 1.0;
  });
}

TEST(BuiltInTaskScenarios, VerticalMazeSolvesAndChecks) { expectSolvesAndChecks("vertical-maze", 1, 20000, 600); }

TEST(BuiltInTaskScenarios, MobileManipulatorsSolvesAndChecks) { expectSolvesAndChecks("mobile-manipulators", 3, 0, 60); }

// The arms' partial section searches move on at their first propagation that reaches the next
// waypoint (before, all five attempts at once: Robot3's search of seed 1 alone added 15,000
// vertices). 8,000 vertices per tree, the section searches measured alone: the goal-posture
// schedules keep their states in the root's tree and the frontier's share grows the root faster
// than its arms (with both, seed 1's root holds 8,192 vertices after 406 iterations and solves
// in 0.4-1 s without the bound).
TEST(BuiltInTaskScenarios, MobileManipulatorsSolvesAndChecksWithinEightThousandVerticesPerTree) {
  expectSolvesAndChecks("mobile-manipulators", 1, 8000, 600, [](engine::PlannerSettings& s) {
    s.goal_posture_share = 0.0;
    s.unsolved_share = 1.0;
  });
}

TEST(TaskRrt, SolvesAnArmAtAWallAndThePathChecks) {
  const WallProblem w = wallProblem(true);
  for (auto mode : {engine::PlannerSettings::TaskRrtMode::Fair, engine::PlannerSettings::TaskRrtMode::Authors}) {
    engine::PlannerSettings s;
    s.planner = engine::PlannerKind::TaskRrt;
    s.task_rrt_mode = mode;
    s.seed = 1;
    s.threads = 1;
    s.time_limit_s = 60;
    const engine::Result r = engine::solve(w.problem, s);
    ASSERT_TRUE(r.solved()) << engine::toString(r.status) << " " << r.message;
    EXPECT_EQ(r.planner, "task-rrt");
    const engine::PathCheck check = engine::checkPath(w.problem, r.path);
    if (mode == engine::PlannerSettings::TaskRrtMode::Fair) {
      EXPECT_TRUE(check.valid) << check.reason;
    } else if (!check.valid) {
      // The authors' RRTtask samples joint space for an arm without tcp_*_limits, so its path
      // may leave the task space; the check must say exactly that and find nothing else.
      EXPECT_NE(check.reason.find("leaves its box"), std::string::npos) << check.reason;
    }
    ASSERT_EQ(r.nodes.size(), 1u);
    if (mode == engine::PlannerSettings::TaskRrtMode::Fair) {
      expectTcpsInBoxes(w.problem, r.path);
      EXPECT_GT(r.nodes[0].lift_attempts, 0u);  // IK samples in the TCP box, part of it out of reach
      EXPECT_GT(r.nodes[0].lift_failures, 0u);
    } else {
      EXPECT_EQ(r.nodes[0].lift_attempts, 0u);  // the arm has no tcp_*_limits: joint-space samples, as the authors'
    }
    std::printf("task-rrt (%s): %.2f s, %llu iterations, %llu of %llu lifts failed\n",
                mode == engine::PlannerSettings::TaskRrtMode::Fair ? "fair" : "authors", r.time_s,
                static_cast<unsigned long long>(r.iterations), static_cast<unsigned long long>(r.nodes[0].lift_failures),
                static_cast<unsigned long long>(r.nodes[0].lift_attempts));
  }
}

TEST(TaskRrt, StopsWithinTheLimitWhenUnsolvable) {
  // A barrier across the whole TCP slab (every z, into the wall) between start and goal: the
  // propagation keeps the TCP in its box, so no edge crosses it.
  WallProblem w = wallProblem(false);
  auto world = std::make_shared<collision::World>(*w.problem.world);
  world->add("barrier", collision::Shape::box({0.1, 0.02, 2.0}), Eigen::Isometry3d(Eigen::Translation3d(0.41, 0.05, 1.0)));
  w.problem.world = world;
  ASSERT_TRUE(w.problem.makeChecker()->explainInvalid(w.problem.start.data()).empty());
  ASSERT_TRUE(w.problem.makeChecker()->explainInvalid(w.problem.goal.data()).empty());
  engine::PlannerSettings s;
  s.planner = engine::PlannerKind::TaskRrt;
  s.seed = 1;
  s.threads = 1;
  s.time_limit_s = 1.0;
  const engine::Result r = engine::solve(w.problem, s);
  std::printf("unsolvable wall: stopped after %.3f s of a 1 s limit, %llu iterations\n", r.time_s,
              static_cast<unsigned long long>(r.iterations));
  EXPECT_FALSE(r.solved());
  EXPECT_LE(r.time_s, 1.05);
  EXPECT_GT(r.iterations, 0u);
}

TEST(TaskRrt, RefusesAProblemWithoutArms) {
  const engine::Problem p = scenarios::loadText(fibtree::testing::kWalledInPair, "walled-in-pair");
  engine::PlannerSettings s;
  s.planner = engine::PlannerKind::TaskRrt;
  s.time_limit_s = 1.0;
  const engine::Result r = engine::solve(p, s);
  EXPECT_EQ(r.status, engine::Status::InvalidInput);
  EXPECT_NE(r.message.find("ProjectionTaskSpace"), std::string::npos) << r.message;
}

TEST(VerticalMazeCover, CoversTheMeshInFrontOfTheWall) {
  const fs::path stl = kReference / "objects/maze.stl";
  if (!fs::exists(stl)) GTEST_SKIP() << "reference data absent (" << stl << ")";
  const engine::Problem p = scenarios::loadFile(scenarios::resolve("vertical-maze"), scenarios::LoadOptions{});
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes;  // the world's boxes, as AABBs
  for (const auto& o : p.world->obstacles())
    if (o.shape.type == collision::Shape::Type::Box) boxes.push_back({o.aabb_lo, o.aabb_hi});
  ASSERT_GT(boxes.size(), 40u);
  // The mesh as VerticalMaze places it; points sampled on every triangle.
  std::ifstream in(stl);
  std::vector<Eigen::Vector3d> vertices;
  for (std::string word; in >> word;)
    if (word == "vertex") {
      Eigen::Vector3d v;
      in >> v.x() >> v.y() >> v.z();
      vertices.push_back(Eigen::Vector3d(0.55, 0.1, 0.85) + Eigen::AngleAxisd(1.57, Eigen::Vector3d::UnitZ()) * (0.15 * v));
    }
  ASSERT_EQ(vertices.size() % 3, 0u);
  std::size_t samples = 0, uncovered = 0;
  for (std::size_t t = 0; t + 2 < vertices.size(); t += 3)
    for (int a = 0; a <= 10; ++a)
      for (int b = 0; a + b <= 10; ++b) {
        const Eigen::Vector3d x = vertices[t] + (a / 10.0) * (vertices[t + 1] - vertices[t]) + (b / 10.0) * (vertices[t + 2] - vertices[t]);
        ++samples;
        bool inside = false;
        for (const auto& [lo, hi] : boxes)
          inside = inside || ((x.array() >= lo.array() - 1e-9).all() && (x.array() <= hi.array() + 1e-9).all());
        uncovered += !inside;
      }
  EXPECT_EQ(uncovered, 0u) << "of " << samples << " points on the mesh";
}

TEST(TaskScenarioCli, BadTaskTargetsExitTwoWithOneLine) {
  const fs::path dir = fs::temp_directory_path() / ("fibtree-task-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Case {
    std::string name, frame, goal, words;
  };
  for (const Case& c : {Case{"reach", "", "Robot2: {config: [2.9, 0, 0.95]}", "out of reach"},
                        Case{"collide", "", "Robot2: {config: [0.5, 0, 0.9]}", "in collision"},
                        Case{"frame", ", frame: kuka_arm_9_point", "Robot2: {config: [0.4, -0.25, 0.95]}", "kuka_arm_9_point"}}) {
    const fs::path file = dir / (c.name + ".yaml");
    std::ofstream(file) << armScenario(c.frame, c.goal);
    const fibtree::testing::CliRun run =
        fibtree::testing::runCli("solve " + file.string() + " --data-dir " + projectData().data_dir + " --time-limit 5");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(file.string()), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(c.words), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(c.name == "frame" ? "projections.Projection1.frame" : "problem.goal"), std::string::npos) << run.output;
    EXPECT_LE(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  }
  fs::remove_all(dir);
}

// Goal-posture schedules on the Wall (engine/src/goal_postures.hpp), driven by hand on node
// planners built as the engine builds them (exact checkers), without the root's RRT: attempts
// find collision-free goal states, every state they add to the root's tree is valid with its
// TCPs in their boxes, and within a budget of attempts (not a clock) the root reaches the goal;
// the path re-checks. The default seed solves at attempt 34 (2026-12-22); alone, the schedules
// solved 4 of seeds 1-5 within 200 attempts (the solver interleaves them with the root's RRT).
namespace {

struct WallPlanners {
  engine::Problem problem;
  std::vector<std::unique_ptr<engine::NodePlanner>> arms;
  std::unique_ptr<engine::NodePlanner> root;
  std::vector<std::vector<double>> targets;
};

std::unique_ptr<WallPlanners> wallPlanners() {
  auto w = std::make_unique<WallPlanners>();
  w->problem = scenarios::loadFile(scenarios::resolve("fixed-on-wall"), scenarios::LoadOptions{});
  const engine::Problem& p = w->problem;
  const engine::FibrationTree& tree = p.tree;
  auto checkerOf = [&](int i) {
    const auto& node = tree.node(i);
    std::vector<collision::RobotPlacement> placements;
    for (std::size_t r = 0; r < node.robots.size(); ++r) placements.push_back({node.robots[r].model, node.state_offsets[r]});
    return std::make_shared<collision::ValidityChecker>(node.space, p.world, placements);
  };
  std::vector<engine::TaskArm> arms;
  spaces::Space boxes;
  for (int c : tree.node(0).children) {
    const int tcp = tree.node(c).children.at(0);
    engine::NodeSetup setup;
    setup.motion = std::make_shared<collision::MotionValidator>(checkerOf(c));
    setup.start = tree.projectFromRoot(c, p.start.data());
    setup.goal = std::make_shared<engine::BallGoal>(setup.motion->checker().space(), tree.projectFromRoot(c, p.goal.data()), 0.1);
    setup.stop_when_solved = false;
    w->arms.push_back(std::make_unique<engine::NodePlanner>(std::move(setup)));
    w->targets.push_back(tree.projectFromRoot(tcp, p.goal.data()));
    const auto map = std::dynamic_pointer_cast<const engine::TaskSpaceMap>(tree.node(tcp).partial);
    for (const engine::TaskArm& arm : map->arms()) {
      const int axis = tree.node(c).root_axes[static_cast<std::size_t>(arm.parent_offset)];
      const auto& root_axes = tree.node(0).root_axes;
      arms.push_back({arm.kinematics, static_cast<int>(std::find(root_axes.begin(), root_axes.end(), axis) - root_axes.begin())});
    }
    boxes.append(tree.node(tcp).space);
  }
  engine::NodeSetup setup;
  setup.motion = std::make_shared<collision::MotionValidator>(checkerOf(0));
  setup.start = p.start;
  setup.goal = std::make_shared<engine::ProblemGoal>(p);
  setup.steering = std::make_shared<engine::detail::TaskSteering>(std::make_shared<engine::TaskSpaceMap>(std::move(arms)), boxes,
                                                                  setup.motion);
  w->root = std::make_unique<engine::NodePlanner>(std::move(setup));
  return w;
}

}  // namespace

TEST(GoalPostureSchedules, ApplyToTheWallsRootOnly) {
  const auto w = wallPlanners();
  EXPECT_TRUE(engine::detail::GoalPostureSchedules::applies(w->problem.tree, 0, *w->root));
  EXPECT_FALSE(engine::detail::GoalPostureSchedules::applies(w->problem.tree, w->problem.tree.node(0).children[0], *w->arms[0]));
}

TEST(GoalPostureSchedules, ReachTheWallsGoalWithinSixtyAttempts) {
  const std::uint64_t seed = fibtree::testing::testSeed(1);
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  const auto w = wallPlanners();
  const engine::Problem& p = w->problem;
  spaces::Rng rng(seed);
  collision::CollisionContext ctx;
  std::vector<const engine::NodePlanner*> children;
  for (const auto& a : w->arms) children.push_back(a.get());
  int attempts = 0, free_goals = 0;
  for (; attempts < 60 && !w->root->solved(); ++attempts) {
    bool free_goal = false;
    engine::detail::GoalPostureSchedules{p.tree, 0, *w->root, children, w->targets, rng, ctx}.attempt(&free_goal);
    free_goals += free_goal ? 1 : 0;
  }
  std::printf("%d attempts, %d free goal states, %zu root vertices\n", attempts, free_goals, w->root->vertices());
  EXPECT_GE(free_goals, 1);
  // Every root state is valid, its TCPs inside their boxes (widened by the propagation's 5 mm).
  const auto checker = p.makeChecker();
  std::vector<std::vector<double>> states;
  for (std::size_t v = 0; v < w->root->vertices(); ++v) {
    const double* q = w->root->store().state(static_cast<engine::VertexId>(v));
    states.emplace_back(q, q + p.space.storageSize());
    EXPECT_TRUE(checker->isValid(q, ctx)) << "root vertex " << v;
  }
  expectTcpsInBoxes(p, states);
  ASSERT_TRUE(w->root->solved()) << "seed " << seed;
  const engine::PathCheck check = engine::checkPath(p, w->root->path());
  EXPECT_TRUE(check.valid) << check.reason;
}

// Seed 1 of the Wall stayed unsolved for 180 s before the goal-posture schedules (one thread,
// 2026-12-22); with them it solves within 50,000 vertices per tree (44,319 in the root once the
// schedules' segments were checked 10x finer, 14 s).
TEST(BuiltInTaskScenarios, FixedOnWallSeedOneSolvesAndChecks) { expectSolvesAndChecks("fixed-on-wall", 1, 50000, 600); }
