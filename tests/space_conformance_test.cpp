// The Space contract, checked on every kind of space: one shared suite.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fibtree/spaces/space.hpp"
#include "test_seed.hpp"

using fibtree::spaces::Metric;
using fibtree::spaces::Rng;
using fibtree::spaces::Space;

namespace {

struct NamedSpace {
  std::string name;
  Space space;
};

std::vector<NamedSpace> allSpaces() {
  const double lo2[] = {-3, -1}, hi2[] = {5, 2};
  const double lo3[] = {-1, -2, 0}, hi3[] = {1, 2, 3};
  const double lo1[] = {0}, hi1[] = {1};
  std::vector<NamedSpace> spaces;
  for (Metric m : {Metric::LInfinity, Metric::L2}) {
    const std::string suffix = m == Metric::LInfinity ? "/Linf" : "/L2";
    spaces.push_back({"R2" + suffix, Space::realVector(lo2, hi2).setMetric(m)});
    spaces.push_back({"SO2" + suffix, Space().addSO2().setMetric(m)});
    spaces.push_back({"SE2" + suffix, Space::se2(lo2, hi2).setMetric(m)});
    spaces.push_back({"SE3" + suffix, Space::se3(lo3, hi3).setMetric(m)});
    Space product;
    product.addReal(lo2, hi2, 0).addSO2(0).addReal(lo3, hi3, 1).addSO3(1).addReal(lo1, hi1, 2).setMetric(m);
    spaces.push_back({"SE2xSE3xR1" + suffix, product});
    Space disks;
    for (int r = 0; r < 8; ++r) disks.addReal(lo2, hi2, r);
    spaces.push_back({"8 disks" + suffix, disks.setMetric(m)});
  }
  return spaces;
}

void PrintTo(const NamedSpace& s, std::ostream* out) { *out << s.name << " (" << s.space.describe() << ")"; }

class SpaceConformance : public ::testing::TestWithParam<NamedSpace> {};

TEST_P(SpaceConformance, SatisfiesTheMetricAndInterpolationContract) {
  const Space& space = GetParam().space;
  Rng rng(fibtree::testing::testSeed());
  const int n = space.storageSize();
  std::vector<double> a(n), b(n), c(n), m(n);
  for (int trial = 0; trial < 2000; ++trial) {
    space.sampleUniform(rng, a.data());
    space.sampleUniform(rng, b.data());
    space.sampleUniform(rng, c.data());
    ASSERT_TRUE(space.satisfiesBounds(a.data()));
    EXPECT_EQ(space.distance(a.data(), a.data()), 0.0);
    const double ab = space.distance(a.data(), b.data());
    EXPECT_NEAR(ab, space.distance(b.data(), a.data()), 1e-12);
    EXPECT_LE(ab, space.distance(a.data(), c.data()) + space.distance(c.data(), b.data()) + 1e-9);
    EXPECT_LE(ab, space.maxExtent() + 1e-9);
    space.interpolate(a.data(), b.data(), 0.0, m.data());
    EXPECT_NEAR(space.distance(m.data(), a.data()), 0.0, 1e-9);
    space.interpolate(a.data(), b.data(), 1.0, m.data());
    EXPECT_NEAR(space.distance(m.data(), b.data()), 0.0, 1e-9);
    // Geodesic: the point at t splits the distance t : 1 - t.
    const double t = rng.uniform01();
    space.interpolate(a.data(), b.data(), t, m.data());
    EXPECT_TRUE(space.satisfiesBounds(m.data()));
    EXPECT_NEAR(space.distance(a.data(), m.data()), t * ab, 1e-7);
    EXPECT_NEAR(space.distance(m.data(), b.data()), (1 - t) * ab, 1e-7);
    // Near samples stay within the box radius and in bounds.
    space.sampleUniformNear(rng, a.data(), 0.1, m.data());
    EXPECT_TRUE(space.satisfiesBounds(m.data()));
    if (space.metric() == Metric::LInfinity) {
      EXPECT_LE(space.distance(a.data(), m.data()), 0.1 + 1e-9);
    }
  }
}

TEST_P(SpaceConformance, EnforceBoundsRepairsAnyFiniteState) {
  const Space& space = GetParam().space;
  Rng rng(fibtree::testing::testSeed());
  std::vector<double> q(space.storageSize());
  for (int trial = 0; trial < 200; ++trial) {
    for (double& v : q) v = rng.uniform(-20, 20);
    space.enforceBounds(q.data());
    EXPECT_TRUE(space.satisfiesBounds(q.data()));
  }
}

TEST_P(SpaceConformance, ConfigurationsRoundTrip) {
  const Space& space = GetParam().space;
  Rng rng(fibtree::testing::testSeed());
  std::vector<double> q(space.storageSize()), back(space.storageSize());
  for (int trial = 0; trial < 200; ++trial) {
    space.sampleUniform(rng, q.data());
    const std::vector<double> config = space.toConfig(q.data());
    ASSERT_EQ(static_cast<int>(config.size()), space.dof());
    space.fromConfig(config, back.data());
    EXPECT_NEAR(space.distance(q.data(), back.data()), 0.0, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(EverySpace, SpaceConformance, ::testing::ValuesIn(allSpaces()),
                         [](const auto& info) {
                           std::string s = info.param.name;
                           for (char& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

TEST(Space, LInfinityIsTheLargestDisplacementOfAnyDof) {
  const double lo[] = {-10, -10}, hi[] = {10, 10};
  Space space;
  space.addReal(lo, hi, 0).addSO2(0).addReal(lo, hi, 1);
  const double a[] = {0, 0, 0.0, 1, 1};
  const double b[] = {0.5, -0.2, 3.0, 1, 2.5};
  EXPECT_DOUBLE_EQ(space.distance(a, b), 3.0);  // the rotation by its angle
  const double c[] = {0.5, -0.2, -3.0, 1, 1.2};
  EXPECT_NEAR(space.distance(a, c), 3.0, 1e-12);  // shortest way around
  EXPECT_EQ(space.dof(), 5);
  EXPECT_EQ(space.groupCount(), 2);
}

TEST(Space, SO3DistanceIsTheRotationAngle) {
  const double lo[] = {0, 0, 0}, hi[] = {1, 1, 1};
  const Space space = Space::se3(lo, hi);
  const auto a = space.fromConfig(std::vector<double>{0, 0, 0, 0, 0, 0});
  const auto b = space.fromConfig(std::vector<double>{0, 0, 0, 0.7, 0, 0});
  EXPECT_NEAR(space.distance(a.data(), b.data()), 0.7, 1e-12);
  EXPECT_EQ(space.storageSize(), 7);
  EXPECT_EQ(space.dof(), 6);
}

TEST(Space, RejectsBadBounds) {
  const double lo[] = {1}, hi[] = {0};
  EXPECT_THROW(Space::realVector(lo, hi), fibtree::spaces::SpaceError);
  const double nan[] = {std::nan("")};
  EXPECT_THROW(Space::realVector(nan, hi), fibtree::spaces::SpaceError);
  const Space s = Space::realVector(hi, hi);
  EXPECT_THROW(s.fromConfig(std::vector<double>{1, 2}), fibtree::spaces::SpaceError);
}

}  // namespace
