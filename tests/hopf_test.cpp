// The Hopf fibration S^3 -> S^2 (issue 11 item 6, spec A.9): projection and lift round trips on
// seeded samples, the closed-form fiber coordinate against a bracketing search, and the worked
// example: an orientation path planned base first (on S^2) and lifted with its fiber.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fibtree/spaces/hopf.hpp"
#include "fibtree/spaces/space.hpp"
#include "test_seed.hpp"

using namespace fibtree::spaces;
constexpr double kPi = std::numbers::pi;

namespace {

std::array<double, 4> randomQuaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  std::array<double, 4> q{g(rng), g(rng), g(rng), g(rng)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& v : q) v /= n;
  return q;
}

double maxDifference(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  double m = 0.0;
  for (int i = 0; i < 4; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// Rotation angle between two quaternions (sign-blind).
double rotationAngle(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, dot));
}

}  // namespace

TEST(Hopf, ProjectOfLiftIsTheBasePoint) {
  std::mt19937_64 rng(fibtree::testing::testSeed(11));
  std::uniform_real_distribution<double> theta(-kPi, kPi), phi(0.0, kPi), lambda(-kPi, kPi);
  double worst = 0.0;
  int tested = 0;
  for (int i = 0; i < 20000; ++i) {
    const SpherePoint b{theta(rng), phi(rng)};
    if (hopfChartMargin(b) < 1e-3) continue;  // the singular point (-1, 0, 0)
    const auto q = hopfLift(b, lambda(rng));
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
    const SpherePoint p = hopfProject(q);
    worst = std::max(worst, sphereDistance(b, p));  // theta is moot at the poles
    ++tested;
  }
  EXPECT_GT(tested, 19000);
  EXPECT_LT(worst, 1e-9);
  std::printf("project(lift) worst great-circle error %.3g over %d samples\n", worst, tested);
}

TEST(Hopf, LiftOfProjectAndFiberIsTheQuaternionItself) {
  std::mt19937_64 rng(fibtree::testing::testSeed(12));
  double worst = 0.0;
  int tested = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto q = randomQuaternion(rng);
    const SpherePoint b = hopfProject(q);
    if (hopfChartMargin(b) < 1e-3) continue;
    const double l = hopfFiber(q);
    EXPECT_GE(l, -kPi);
    EXPECT_LT(l, kPi);
    worst = std::max(worst, maxDifference(hopfLift(b, l), q));  // exactly q, not -q
    ++tested;
  }
  EXPECT_GT(tested, 19000);
  EXPECT_LT(worst, 1e-12);
  std::printf("lift(project, fiber) worst error %.3g over %d samples\n", worst, tested);
}

TEST(Hopf, ClosedFormFiberMatchesABracketingSearch) {
  // The authors find lambda by shrinking a grid until the lift meets q; the closed form agrees.
  std::mt19937_64 rng(fibtree::testing::testSeed(13));
  for (int i = 0; i < 200; ++i) {
    const auto q = randomQuaternion(rng);
    const SpherePoint b = hopfProject(q);
    if (hopfChartMargin(b) < 1e-2) continue;
    double lo = -kPi, hi = kPi, best = 0.0;
    for (int round = 0; round < 60; ++round) {
      double best_err = 1e9;
      const double step = (hi - lo) / 6.0;
      for (int k = 0; k <= 6; ++k) {
        const double l = lo + k * step;
        const double err = maxDifference(hopfLift(b, l), q);
        if (err < best_err) {
          best_err = err;
          best = l;
        }
      }
      lo = best - step;
      hi = best + step;
    }
    EXPECT_LT(std::abs(wrapAngle(best - hopfFiber(q))), 1e-9);
  }
}

TEST(Hopf, WorkedExampleOrientationPlannedBaseFirst) {
  // A rigid body's orientation from (theta, phi, lambda) = (-0.8 pi, pi/2, -1) to (0.9 pi, pi/2, 2):
  // the base path goes the long way round the equator (the short one crosses the singular point
  // at theta = +-pi), the fiber moves linearly with it; every lifted step is a small rotation
  // and the path ends at the goal orientation.
  const SpherePoint start{-0.8 * kPi, 0.5 * kPi}, goal{0.9 * kPi, 0.5 * kPi};
  const double l0 = -1.0, l1 = 2.0;
  const int steps = 2000;
  std::array<double, 4> previous = hopfLift(start, l0);
  double largest_step = 0.0, smallest_margin = 2.0;
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    const SpherePoint b{start.theta + s * (goal.theta - start.theta), 0.5 * kPi};
    smallest_margin = std::min(smallest_margin, hopfChartMargin(b));
    const auto q = hopfLift(b, l0 + s * (l1 - l0));
    largest_step = std::max(largest_step, maxDifference(q, previous));  // no sign flips either
    previous = q;
  }
  EXPECT_GT(smallest_margin, 0.04);
  EXPECT_LT(largest_step, 0.01);
  EXPECT_LT(maxDifference(previous, hopfLift(goal, l1)), 1e-12);
  EXPECT_LT(rotationAngle(previous, hopfLift(goal, l1)), 1e-6);
  const SpherePoint end = hopfProject(previous);
  EXPECT_LT(sphereDistance(end, goal), 1e-9);
  EXPECT_NEAR(hopfFiber(previous), l1, 1e-9);
}
