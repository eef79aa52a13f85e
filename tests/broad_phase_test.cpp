// The checker's per-robot broad phase (collision/src/checker.cpp: obstacles whose box meets the
// robot's box, then link by link) against the plain per-link test it replaced: the same verdict
// on seeded random states of forest's mobile manipulators among its pillars.
#include <gtest/gtest.h>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <string>
#include <vector>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/problem.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "test_seed.hpp"

namespace {

using namespace fibtree;

bool boxesMeet(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi, const Eigen::Vector3d& blo, const Eigen::Vector3d& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

bool fclHit(const collision::Geometry& a, const Eigen::Isometry3d& ta, const collision::Geometry& b,
            const Eigen::Isometry3d& tb, double clearance) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(&a, ta, &b, tb, request, result) > 0) return true;
  if (clearance <= 0.0) return false;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  return fcl::distance(&a, ta, &b, tb, distance_request, distance_result) < clearance;
}

// Every link against every obstacle behind the link's own box only (and a mesh's bounding box).
bool hitsWorldLinkByLink(const collision::RobotModel& model, const double* q, const collision::World& world) {
  std::vector<Eigen::Isometry3d> poses(model.links().size());
  model.linkPoses(q, poses.data());
  for (std::size_t l = 0; l < poses.size(); ++l) {
    const collision::Link& link = model.links()[l];
    Eigen::Vector3d lo, hi;
    Eigen::Isometry3d bound_pose = poses[l];
    if (link.shape.type == collision::Shape::Type::Mesh) {
      bound_pose = poses[l] * Eigen::Translation3d(link.bound_centre);
      link.bound.worldBounds(bound_pose, lo, hi);
    } else {
      link.shape.worldBounds(poses[l], lo, hi);
    }
    for (const collision::Obstacle& o : world.obstacles()) {
      if (!boxesMeet(lo, hi, o.aabb_lo, o.aabb_hi)) continue;
      if (link.bound_geometry && !fclHit(*link.bound_geometry, bound_pose, *o.geometry, o.pose, 0.0)) continue;
      if (fclHit(*link.geometry, poses[l], *o.geometry, o.pose, link.clearance)) return true;
    }
  }
  return false;
}

TEST(BroadPhase, ThePerRobotFilterGivesThePerLinkVerdict) {
  const engine::Problem p = scenarios::loadFile(scenarios::resolve("forest-decomposition"));
  const engine::FibrationNode& kuka = p.tree.node(1);  // Kuka1: one manipulator, the world only
  std::vector<collision::RobotPlacement> placements{{kuka.robots[0].model, 0}};
  const collision::ValidityChecker checker(kuka.space, p.world, placements, false);
  spaces::Rng rng(fibtree::testing::testSeed(11));
  collision::CollisionContext ctx;
  std::vector<double> q(static_cast<std::size_t>(kuka.space.storageSize()));
  int valid = 0;
  const int states = 1500;
  for (int i = 0; i < states; ++i) {
    kuka.space.sampleUniform(rng, q.data());
    // Every other state with the arm near upright: close calls between the column and a pillar.
    if (i % 2 == 1)
      for (std::size_t a = 2; a < q.size(); ++a) q[a] *= 0.1;
    const bool expected = !hitsWorldLinkByLink(*kuka.robots[0].model, q.data(), *p.world);
    ASSERT_EQ(checker.isValid(q.data(), ctx), expected) << "state " << i;
    valid += expected;
  }
  std::printf("valid %d of %d\n", valid, states);
  EXPECT_GT(valid, states / 10);
  EXPECT_LT(valid, states - states / 10);
}

}  // namespace
