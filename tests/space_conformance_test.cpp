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

// Every kind of space, plus spaces of cars (small and large turning radii, mixed with others).
std::vector<NamedSpace> allSpacesWithCars() {
  const double lo2[] = {-3, -1}, hi2[] = {5, 2};
  std::vector<NamedSpace> spaces = allSpaces();
  for (Metric m : {Metric::LInfinity, Metric::L2}) {
    Space cars;
    for (int r = 0; r < 4; ++r) cars.addReedsShepp(lo2, hi2, r % 2 ? 0.2 : 1.5, r);
    spaces.push_back({"4 cars", cars.setMetric(m)});
    Space mixed;
    mixed.addReedsShepp(lo2, hi2, 0.5, 0).addReal(lo2, hi2, 1).addSO2(1).setMetric(m);
    spaces.push_back({"car x SE2", mixed});
  }
  return spaces;
}

// A Geodesic solves its cars' curves once; its points and displacements must be the space's own,
// bit for bit (motion checks and the path re-check use it, and a seed must keep its search).
TEST(Space, InterpolationAtOneIsTheEndBitForBit) {
  // a + (b - a) misses b by an ulp for many pairs: from x = 1.44076716334540 to a goal on the bound
  // x = -1.5 it gives -1.5000000000000002, out of bounds (an airship path failed its re-check so).
  const unsigned seed = fibtree::testing::testSeed();
  Rng rng(seed);
  for (const NamedSpace& named : allSpacesWithCars()) {
    const Space& space = named.space;
    const int n = space.storageSize();
    std::vector<double> a(n), b(n), got(n);
    fibtree::spaces::Geodesic geodesic;
    for (int trial = 0; trial < 300; ++trial) {
      space.sampleUniform(rng, a.data());
      space.sampleUniform(rng, b.data());
      space.interpolate(a.data(), b.data(), 1.0, got.data());
      ASSERT_EQ(got, b) << named.name << " seed " << seed;
      geodesic.reset(space, a.data(), b.data());
      geodesic.point(1.0, got.data());
      ASSERT_EQ(got, b) << named.name << " seed " << seed;
    }
  }
  const std::vector<double> lower{-1.5}, upper{1.5};
  const Space line = Space::realVector(lower, upper);
  const double from = 1.4407671633454047, to = -1.5;
  ASSERT_NE(from + (to - from), to);  // the pair this test is about
  double end = 0.0;
  line.interpolate(&from, &to, 1.0, &end);
  EXPECT_EQ(end, to);
  EXPECT_TRUE(line.satisfiesBounds(&end));
}

TEST(Space, GeodesicIsInterpolateBitForBit) {
  const unsigned seed = fibtree::testing::testSeed();
  Rng rng(seed);
  for (const NamedSpace& named : allSpacesWithCars()) {
    const Space& space = named.space;
    const int n = space.storageSize();
    std::vector<double> a(n), b(n), expected(n), got(n);
    std::vector<double> dx(space.groupCount()), dg(space.groupCount());
    fibtree::spaces::Geodesic geodesic;
    for (int trial = 0; trial < 300; ++trial) {
      space.sampleUniform(rng, a.data());
      space.sampleUniformNear(rng, a.data(), rng.uniform(0.01, 3.0), b.data());
      geodesic.reset(space, a.data(), b.data());
      space.groupDisplacement(a.data(), b.data(), dx.data());
      geodesic.groupDisplacement(dg.data());
      ASSERT_EQ(dx, dg) << named.name << " seed " << seed;
      for (double t : {0.0, 1.0, rng.uniform01(), rng.uniform01(), 0.5}) {
        space.interpolate(a.data(), b.data(), t, expected.data());
        geodesic.point(t, got.data());
        ASSERT_EQ(expected, got) << named.name << " t " << t << " seed " << seed;
      }
    }
  }
  EXPECT_THROW(fibtree::spaces::Geodesic().point(0.5, nullptr), fibtree::spaces::SpaceError);
}

// distanceWithin is the nearest-neighbour scans' distance: it must equal distance() bit for bit
// whenever that is within the bound, and exceed the bound otherwise. Cars (whose curves it skips
// by their chord and turn) with a small and a large turning radius, mixed with other components.
TEST(Space, DistanceWithinIsTheDistanceUpToTheBound) {
  const unsigned seed = fibtree::testing::testSeed();
  Rng rng(seed);
  for (const NamedSpace& named : allSpacesWithCars()) {
    const Space& space = named.space;
    std::vector<double> a(space.storageSize()), b(space.storageSize());
    int within = 0, beyond = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      space.sampleUniform(rng, a.data());
      if (trial % 2)
        space.sampleUniformNear(rng, a.data(), rng.uniform(0.01, 2.0), b.data());
      else
        space.sampleUniform(rng, b.data());
      const double exact = space.distance(a.data(), b.data());
      // Bounds below, at and above the distance, and the exact value itself (ties).
      for (double bound : {exact * rng.uniform(0.0, 1.0), exact, exact * rng.uniform(1.0, 2.0), std::nextafter(exact, 0.0)}) {
        const double d = space.distanceWithin(a.data(), b.data(), bound);
        if (exact <= bound) {
          ASSERT_EQ(d, exact) << named.name << " bound " << bound << " seed " << seed;
          ++within;
        } else {
          ASSERT_GT(d, bound) << named.name << " exact " << exact << " seed " << seed;
          ASSERT_LE(d, exact) << named.name << " seed " << seed;
          ++beyond;
        }
      }
    }
    EXPECT_GT(within, 500) << named.name;
    EXPECT_GT(beyond, 500) << named.name;
  }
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
