// Collision checking: closed forms against FCL, the checker against hand-made cases, and the
// motion validator's resolution and order.
#include <gtest/gtest.h>

#include "fibtree/collision/checker.hpp"
#include "test_seed.hpp"

using namespace fibtree;
using collision::Shape;

namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

TEST(ClosedForms, AgreeWithFclOnUprightCylindersAndBoxes) {
  spaces::Rng rng(fibtree::testing::testSeed());
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Shape cyl = Shape::cylinder(rng.uniform(0.1, 2.0), rng.uniform(0.1, 1.0));
    const Shape other = rng.uniform01() < 0.5 ? Shape::box({rng.uniform(0.1, 3), rng.uniform(0.1, 3), rng.uniform(0.1, 3)})
                                              : Shape::cylinder(rng.uniform(0.1, 2.0), rng.uniform(0.1, 1.0));
    const auto pa = pose(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1), rng.uniform(-3, 3));
    const auto pb = pose(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1), rng.uniform(-3, 3));
    const bool ours = collision::shapesIntersect(cyl, pa, other, pb);
    const bool fcl = collision::fclShapesIntersect(cyl, pa, other, pb);
    // Grazing contacts are where GJK's tolerance and the closed form may differ: nudge and skip.
    const bool grazing = collision::shapesIntersect(cyl, pa, other, pose(pb.translation().x() + 1e-6,
                                                                           pb.translation().y(), pb.translation().z())) != ours;
    if (grazing) continue;
    ASSERT_EQ(ours, fcl) << "trial " << trial;
    (ours ? hits : misses)++;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
}

TEST(ClosedForms, MatchAnalyticDistances) {
  const Shape disk = Shape::cylinder(1.0, 0.3);
  const Shape wall = Shape::box({2.0, 2.0, 2.0});
  // Disk centre 1.999 from the box centre along x: the face is at 1.0, the disk reaches 0.999 past... touching by 1 mm.
  EXPECT_TRUE(collision::shapesIntersect(disk, pose(1.999, 0, 0), wall, pose(0, 0, 0)));
  EXPECT_FALSE(collision::shapesIntersect(disk, pose(2.001, 0, 0), wall, pose(0, 0, 0)));
  // Near a corner the distance is Euclidean: (1.7, 1.7) is 0.99 from the corner (1, 1).
  EXPECT_TRUE(collision::shapesIntersect(disk, pose(1.7, 1.7, 0), wall, pose(0, 0, 0)));
  EXPECT_FALSE(collision::shapesIntersect(disk, pose(1.72, 1.72, 0), wall, pose(0, 0, 0)));
  // Above the box: no contact.
  EXPECT_FALSE(collision::shapesIntersect(disk, pose(0, 0, 1.2), wall, pose(0, 0, 0)));
  // A box rotated by 45 degrees reaches sqrt(2) along x.
  EXPECT_TRUE(collision::shapesIntersect(disk, pose(2.4, 0, 0), wall, pose(0, 0, 0, 0.785398163)));
}

std::shared_ptr<const collision::ValidityChecker> twoDisks(double radius) {
  auto world = std::make_shared<collision::World>();
  world->add("wall", Shape::box({1, 10, 1}), pose(0, 0, 0));
  const double lo[] = {-5, -5}, hi[] = {5, 5};
  spaces::Space space;
  space.addReal(lo, hi, 0).addReal(lo, hi, 1);
  auto disk = std::make_shared<collision::RobotModel>(collision::makeDiskRobot(radius, 0.3));
  return std::make_shared<collision::ValidityChecker>(space, world,
                                                      std::vector<collision::RobotPlacement>{{disk, 0}, {disk, 2}});
}

TEST(ValidityChecker, SeesBoundsObstaclesAndOtherRobots) {
  const auto checker = twoDisks(0.5);
  collision::CollisionContext ctx;
  const double free_state[] = {-3, 0, 3, 0};
  const double in_wall[] = {-0.8, 0, 3, 0};
  const double overlapping[] = {-3, 0, -3, 0.9};
  const double outside[] = {-6, 0, 3, 0};
  const double not_finite[] = {std::nan(""), 0, 3, 0};
  EXPECT_TRUE(checker->isValid(free_state, ctx));
  EXPECT_FALSE(checker->isValid(in_wall, ctx));
  EXPECT_FALSE(checker->isValid(overlapping, ctx));
  EXPECT_FALSE(checker->isValid(outside, ctx));
  EXPECT_FALSE(checker->isValid(not_finite, ctx));
  EXPECT_NE(checker->explainInvalid(in_wall).find("wall"), std::string::npos);
  EXPECT_NE(checker->explainInvalid(overlapping).find("robot 0 hits robot 1"), std::string::npos);
  EXPECT_EQ(ctx.state_checks, 5u);
}

TEST(MotionValidator, CutsSegmentsAtTheResolutionOfEachRobotsExtent) {
  const auto checker = twoDisks(0.5);
  const collision::MotionValidator motion(checker, 0.001);
  collision::CollisionContext ctx;
  // Each robot's extent is the diagonal of its 10 x 10 box: 14.14; steps of 0.01414.
  const double a[] = {-4, -4, 3, 0}, b[] = {-4, 4, 3, 0};
  EXPECT_EQ(motion.segmentCount(a, b, ctx), static_cast<int>(std::ceil(8.0 / (0.001 * std::sqrt(200.0)))));
  EXPECT_TRUE(motion.checkMotion(a, b, ctx));
  // Through the wall: found, and the end state is checked first.
  const double c[] = {-3, 0, 3, 0}, d[] = {3, 0, 3, 1};
  collision::CollisionContext ctx2;
  EXPECT_FALSE(motion.checkMotion(c, d, ctx2));
  EXPECT_LT(ctx2.state_checks, 10u) << "bisection order should hit the wall within a few checks";
  // A thin wall crossed in one long step is still found at the resolution.
  const double e[] = {-0.6, -4.5, 3, 0}, f[] = {0.6, 4.5, 3, 0};
  EXPECT_FALSE(motion.checkMotion(e, f, ctx2));
}

TEST(MotionValidator, AnInterruptEndsALongCheckWithoutPassingIt) {
  const auto checker = twoDisks(0.5);
  const collision::MotionValidator motion(checker, 0.001);
  const double a[] = {-4, -4, 3, 0}, b[] = {-4, 4, 3, 0};  // free, 566 states
  struct Polls {
    int count = 0, fire_at = 0;
  };
  const auto poll = [](const void* arg) {
    auto* p = const_cast<Polls*>(static_cast<const Polls*>(arg));
    return ++p->count >= p->fire_at;
  };
  for (int fire_at : {1, 3}) {
    Polls polls{0, fire_at};
    collision::CollisionContext ctx;
    ctx.interrupt = {poll, &polls};
    EXPECT_FALSE(motion.checkMotion(a, b, ctx)) << "an interrupted check must not report the segment free";
    EXPECT_EQ(polls.count, fire_at);
    EXPECT_EQ(ctx.state_checks, static_cast<std::uint64_t>(fire_at * collision::Interrupt::kInterruptStride))
        << "the end state plus the interior states checked before the poll that fired";
    polls = {0, fire_at};
    collision::CollisionContext walk;
    walk.interrupt = {poll, &polls};
    const double f = motion.validFraction(a, b, walk);
    EXPECT_NEAR(f, (fire_at * collision::Interrupt::kInterruptStride - 1.0) / motion.segmentCount(a, b, walk), 1e-12);
  }
  // No interrupt set: the same segment passes.
  collision::CollisionContext plain;
  EXPECT_TRUE(motion.checkMotion(a, b, plain));
}

}  // namespace
