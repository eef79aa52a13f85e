// Reeds-Shepp cars: the space against OMPL's own ReedsSheppStateSpace, the curve's geometry, the
// Space contract, the nearest-neighbour lower bounds, the car model, motion checks along the
// curve, and the reeds-shepp scenarios.
#include <gtest/gtest.h>

#include <filesystem>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "fibtree/spaces/space.hpp"
#include "test_seed.hpp"

using namespace fibtree;
using spaces::Metric;
using spaces::Rng;
using spaces::Space;
namespace ob = ompl::base;

namespace {

constexpr double kPi = std::numbers::pi;
const double kLo[] = {-5, -5}, kHi[] = {5, 5};

Space car(double rho = 1.0) {
  Space s;
  s.addReedsShepp(kLo, kHi, rho);
  return s;
}

double angleGap(double a, double b) { return std::abs(spaces::wrapAngle(a - b)); }

// OMPL's own state for (x, y, yaw); heap-allocated, which is fine in a test.
class OmplState {
 public:
  OmplState(const ob::ReedsSheppStateSpace& space, const double* q) : space_(space), state_(space.allocState()) {
    auto* s = state_->as<ob::SE2StateSpace::StateType>();
    s->setXY(q[0], q[1]);
    s->setYaw(q[2]);
  }
  ~OmplState() { space_.freeState(state_); }
  OmplState(const OmplState&) = delete;
  OmplState& operator=(const OmplState&) = delete;
  ob::State* get() const { return state_; }
  const ob::SE2StateSpace::StateType& se2() const { return *state_->as<ob::SE2StateSpace::StateType>(); }

 private:
  const ob::ReedsSheppStateSpace& space_;
  ob::State* state_;
};

TEST(ReedsShepp, DistanceIsOmplsCurveLength) {
  for (double rho : {1.0, 0.5, 2.0}) {
    const Space space = car(rho);
    const ob::ReedsSheppStateSpace ompl(rho);
    Rng rng(fibtree::testing::testSeed());
    double a[3], b[3];
    for (int trial = 0; trial < 3000; ++trial) {
      space.sampleUniform(rng, a);
      space.sampleUniform(rng, b);
      const OmplState oa(ompl, a), ob_(ompl, b);
      const double want = ompl.distance(oa.get(), ob_.get());
      ASSERT_NEAR(space.distance(a, b), want, 1e-12 * (1 + want)) << "rho " << rho << " trial " << trial;
    }
  }
}

TEST(ReedsShepp, InterpolationAgreesWithOmpl) {
  const Space space = car();
  const ob::ReedsSheppStateSpace ompl(1.0);
  Rng rng(fibtree::testing::testSeed());
  double a[3], b[3], m[3];
  const double zero[] = {0, 0, 0};
  OmplState om(ompl, zero);
  for (int trial = 0; trial < 500; ++trial) {
    space.sampleUniform(rng, a);
    space.sampleUniform(rng, b);
    const OmplState oa(ompl, a), ob_(ompl, b);
    for (double t : {0.05, 0.25, 0.5, 0.75, 0.95, rng.uniform01()}) {
      space.interpolate(a, b, t, m);
      ompl.interpolate(oa.get(), ob_.get(), t, om.get());
      ASSERT_NEAR(m[0], om.se2().getX(), 1e-9) << "trial " << trial << " t " << t;
      ASSERT_NEAR(m[1], om.se2().getY(), 1e-9) << "trial " << trial << " t " << t;
      ASSERT_NEAR(angleGap(m[2], om.se2().getYaw()), 0.0, 1e-9) << "trial " << trial << " t " << t;
    }
  }
}

TEST(ReedsShepp, InterpolationDrivesAlongTheCurve) {
  const Space space = car();
  Rng rng(fibtree::testing::testSeed());
  double a[3], b[3], m[3], prev[3];
  constexpr int kSteps = 1000;
  for (int trial = 0; trial < 300; ++trial) {
    space.sampleUniform(rng, a);
    space.sampleUniform(rng, b);
    const double d = space.distance(a, b);
    space.interpolate(a, b, 0.0, m);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(m[i], a[i]);
    space.interpolate(a, b, 1.0, m);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(m[i], b[i]);
    // Every point at t is reached by the first t of the curve, and the rest is (1 - t) of it.
    for (double t : {0.1, 0.3, 0.5, 0.7, 0.9, rng.uniform01()}) {
      space.interpolate(a, b, t, m);
      EXPECT_LE(std::abs(m[2]), kPi);  // (x, y) may leave the box: the curve can swing out of it
      EXPECT_LE(space.distance(a, m), t * d + 1e-9) << "trial " << trial << " t " << t;
      EXPECT_LE(space.distance(m, b), (1 - t) * d + 1e-9) << "trial " << trial << " t " << t;
    }
    // Continuity: no step moves the car's reference point more than the arc driven, nor turns it
    // more than arc / radius; the chords add up to the curve length, less what cusps fold back.
    const double step = d / kSteps;
    double driven = 0.0;
    std::copy(a, a + 3, prev);
    for (int i = 1; i <= kSteps; ++i) {
      space.interpolate(a, b, static_cast<double>(i) / kSteps, m);
      const double moved = std::hypot(m[0] - prev[0], m[1] - prev[1]);
      ASSERT_LE(moved, step + 1e-9) << "trial " << trial << " step " << i;
      ASSERT_LE(angleGap(m[2], prev[2]), step + 1e-9) << "trial " << trial << " step " << i;
      driven += moved;
      std::copy(m, m + 3, prev);
    }
    EXPECT_LE(driven, d + 1e-9);
    EXPECT_GE(driven, d - 6 * step);
  }
}

TEST(ReedsShepp, BodyPointsMoveAtMostOnePlusTheirRadiusTimesTheDisplacement) {
  // The contract the checker's safety margins rely on, for any turning radius.
  for (double rho : {1.0, 0.4, 2.5}) {
    const Space space = car(rho);
    Rng rng(fibtree::testing::testSeed());
    double a[3], b[3], m[3], prev[3], disp;
    constexpr int kSteps = 400;
    for (int trial = 0; trial < 100; ++trial) {
      space.sampleUniform(rng, a);
      space.sampleUniform(rng, b);
      space.groupDisplacement(a, b, &disp);
      const double step = disp / kSteps;
      std::copy(a, a + 3, prev);
      for (int i = 1; i <= kSteps; ++i) {
        space.interpolate(a, b, static_cast<double>(i) / kSteps, m);
        for (const auto& [px, py] : {std::pair{0.55, 0.0}, std::pair{-0.25, 0.24}, std::pair{0.0, -1.0}}) {
          const double r = std::hypot(px, py);
          const double x0 = prev[0] + std::cos(prev[2]) * px - std::sin(prev[2]) * py;
          const double y0 = prev[1] + std::sin(prev[2]) * px + std::cos(prev[2]) * py;
          const double x1 = m[0] + std::cos(m[2]) * px - std::sin(m[2]) * py;
          const double y1 = m[1] + std::sin(m[2]) * px + std::cos(m[2]) * py;
          ASSERT_LE(std::hypot(x1 - x0, y1 - y0), (1 + r) * step + 1e-9) << "rho " << rho << " trial " << trial;
        }
        std::copy(m, m + 3, prev);
      }
    }
  }
}

TEST(ReedsShepp, ACarCannotSlideSideways) {
  const Space space = car();
  const double origin[] = {0, 0, 0};
  const double sideways[] = {0, 1, 0}, ahead[] = {1, 0, 0}, behind[] = {-1, 0, 0};
  EXPECT_GT(space.distance(origin, sideways), 2.0);  // a parallel-parking manoeuvre, not 1
  EXPECT_NEAR(space.distance(origin, ahead), 1.0, 1e-12);
  EXPECT_NEAR(space.distance(origin, behind), 1.0, 1e-12);  // reversing is as cheap as driving
  // A pure arc: angle x radius.
  for (double rho : {1.0, 2.0}) {
    const Space s = car(rho);
    const double arc[] = {rho * std::sin(1.0), rho * (1 - std::cos(1.0)), 1.0};
    EXPECT_NEAR(s.distance(origin, arc), rho, 1e-9);
  }
  // Turning round on the spot takes a half turn's worth of driving.
  const double turned[] = {0, 0, kPi - 1e-9};
  EXPECT_GE(space.distance(origin, turned), kPi - 1e-6);
}

TEST(ReedsShepp, CurveIsNoShorterThanTheChordSoXYAreLowerBoundAxes) {
  Space space;
  space.addReal(kLo, kHi, 0).addReedsShepp(kLo, kHi, 0.5, 1).addSO2(1);
  EXPECT_EQ(space.euclideanAxes(), (std::vector<int>{0, 1, 2, 3}));  // the car's yaw bounds nothing
  EXPECT_EQ(space.storageSize(), 6);
  EXPECT_EQ(space.dof(), 6);
  EXPECT_EQ(space.lowerBound(4), -kPi);
  EXPECT_EQ(space.upperBound(4), kPi);
  EXPECT_EQ(space.describe(), "R^2 x RS(2)[r=0.5] x SO(2)");
  EXPECT_EQ(car().describe(), "RS(2)");
  for (double rho : {1.0, 0.3, 3.0}) {
    const Space s = car(rho);
    Rng rng(fibtree::testing::testSeed());
    double a[3], b[3];
    for (int trial = 0; trial < 3000; ++trial) {
      s.sampleUniform(rng, a);
      rng.uniform01() < 0.5 ? s.sampleUniformNear(rng, a, 0.3, b) : s.sampleUniform(rng, b);
      ASSERT_GE(s.distance(a, b), std::hypot(a[0] - b[0], a[1] - b[1]) - 1e-12);
    }
  }
}

TEST(ReedsShepp, NearestIndexAgreesWithBruteForce) {
  for (Metric metric : {Metric::LInfinity, Metric::L2}) {
    Space space;
    space.addReedsShepp(kLo, kHi, 1.0, 0).addReedsShepp(kLo, kHi, 1.0, 1).setMetric(metric);
    Rng rng(fibtree::testing::testSeed());
    engine::TreeStore store(space.storageSize(), 1200);
    engine::NearestIndex index(space, store);
    std::vector<double> q(space.storageSize());
    for (int i = 0; i < 1000; ++i) {
      if (i > 0 && rng.uniform01() < 0.5)
        space.sampleUniformNear(rng, store.state(static_cast<engine::VertexId>(rng.below(store.size()))), 0.3, q.data());
      else
        space.sampleUniform(rng, q.data());
      store.add(q.data(), i ? 0 : engine::kNoVertex);
      index.update();
    }
    ASSERT_GT(index.sealedCount(), 0u);
    for (int k = 0; k < 150; ++k) {
      space.sampleUniform(rng, q.data());
      double best = std::numeric_limits<double>::infinity();
      engine::VertexId want = engine::kNoVertex;
      for (std::size_t i = 0; i < store.size(); ++i) {
        const double d = space.distance(q.data(), store.state(static_cast<engine::VertexId>(i)));
        if (d < best) {
          best = d;
          want = static_cast<engine::VertexId>(i);
        }
      }
      double got_d = 0;
      EXPECT_EQ(index.nearest(q.data(), &got_d), want);
      EXPECT_EQ(got_d, best);
    }
  }
}

struct NamedSpace {
  std::string name;
  Space space;
  double rho = 1.0;  ///< every car's turning radius
};

void PrintTo(const NamedSpace& s, std::ostream* out) { *out << s.name << " (" << s.space.describe() << ")"; }

std::vector<NamedSpace> carSpaces() {
  std::vector<NamedSpace> out;
  for (Metric m : {Metric::LInfinity, Metric::L2}) {
    const std::string suffix = m == Metric::LInfinity ? "/Linf" : "/L2";
    out.push_back({"car" + suffix, car().setMetric(m)});
    out.push_back({"car r0.5" + suffix, car(0.5).setMetric(m), 0.5});
    Space cars;
    for (int r = 0; r < 4; ++r) cars.addReedsShepp(kLo, kHi, 1.0, r);
    out.push_back({"4 cars" + suffix, cars.setMetric(m)});
    Space mixed;
    mixed.addReal(kLo, kHi, 0).addReedsShepp(kLo, kHi, 1.0, 1).addSO2(2);
    out.push_back({"R2xRSxSO2" + suffix, mixed.setMetric(m)});
  }
  return out;
}

class ReedsSheppConformance : public ::testing::TestWithParam<NamedSpace> {};

TEST_P(ReedsSheppConformance, SatisfiesTheSpaceContract) {
  const Space& space = GetParam().space;
  const Space copy = space;  // copies share the curves and measure the same
  Rng rng(fibtree::testing::testSeed());
  const int n = space.storageSize();
  std::vector<double> a(n), b(n), c(n), m(n), disp(space.groupCount());
  for (int trial = 0; trial < 1000; ++trial) {
    space.sampleUniform(rng, a.data());
    space.sampleUniform(rng, b.data());
    space.sampleUniform(rng, c.data());
    ASSERT_TRUE(space.satisfiesBounds(a.data()));
    EXPECT_EQ(space.distance(a.data(), a.data()), 0.0);
    const double ab = space.distance(a.data(), b.data());
    EXPECT_EQ(copy.distance(a.data(), b.data()), ab);
    EXPECT_NEAR(ab, space.distance(b.data(), a.data()), 1e-9);
    EXPECT_LE(ab, space.distance(a.data(), c.data()) + space.distance(c.data(), b.data()) + 1e-9);
    EXPECT_LE(ab, space.maxExtent() + 1e-9);
    // (Exact for the car; R^n's a + 1 * (b - a) may round.)
    space.interpolate(a.data(), b.data(), 0.0, m.data());
    EXPECT_NEAR(space.distance(m.data(), a.data()), 0.0, 1e-12);
    space.interpolate(a.data(), b.data(), 1.0, m.data());
    EXPECT_NEAR(space.distance(m.data(), b.data()), 0.0, 1e-12);
    const double t = rng.uniform01();
    space.interpolate(a.data(), b.data(), t, m.data());
    EXPECT_LE(space.distance(a.data(), m.data()), t * ab + 1e-9);
    // In place (out aliasing a) gives the same point.
    std::vector<double> in_place = a;
    space.interpolate(in_place.data(), b.data(), t, in_place.data());
    EXPECT_EQ(in_place, m);
    space.sampleUniformNear(rng, a.data(), 0.3, m.data());
    EXPECT_TRUE(space.satisfiesBounds(m.data()));
    // Per-group displacement: a car counts its curve length (over a turning radius below 1),
    // whatever the metric.
    space.groupDisplacement(a.data(), b.data(), disp.data());
    for (std::size_t k = 0; k < space.components().size(); ++k) {
      const auto& comp = space.components()[k];
      if (comp.kind != spaces::ComponentKind::ReedsShepp) continue;
      Space alone;
      alone.addReedsShepp(kLo, kHi, GetParam().rho);
      EXPECT_NEAR(disp[comp.group],
                  alone.distance(a.data() + comp.offset, b.data() + comp.offset) / std::min(1.0, GetParam().rho), 1e-12);
    }
  }
  // enforceBounds repairs any finite state; configurations round-trip.
  for (int trial = 0; trial < 200; ++trial) {
    for (double& v : a) v = rng.uniform(-20, 20);
    space.enforceBounds(a.data());
    EXPECT_TRUE(space.satisfiesBounds(a.data()));
    space.sampleUniform(rng, a.data());
    const std::vector<double> config = space.toConfig(a.data());
    ASSERT_EQ(static_cast<int>(config.size()), space.dof());
    space.fromConfig(config, b.data());
    EXPECT_EQ(space.distance(a.data(), b.data()), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(CarSpaces, ReedsSheppConformance, ::testing::ValuesIn(carSpaces()), [](const auto& info) {
  std::string s = info.param.name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
});

TEST(ReedsShepp, ProductMetricsTakeTheCurveLengthAsTheCarsTerm) {
  Space linf;
  linf.addReedsShepp(kLo, kHi, 1.0, 0).addReal(kLo, kHi, 1);
  Space l2 = linf;
  l2.setMetric(Metric::L2);
  const Space one = car();
  const double a[] = {0, 0, 0, 0, 0}, b[] = {0, 1, 0, 0.5, -2};
  const double curve = one.distance(a, b);
  EXPECT_GT(curve, 2.0);
  EXPECT_DOUBLE_EQ(linf.distance(a, b), curve);
  EXPECT_DOUBLE_EQ(l2.distance(a, b), std::sqrt(curve * curve + 0.25 + 4));
  // Extents: the car's box diagonal plus a half turn; the disk's diagonal.
  EXPECT_DOUBLE_EQ(linf.groupExtents()[0], std::sqrt(200.0) + kPi);
  EXPECT_DOUBLE_EQ(linf.maxExtent(), std::sqrt(200.0) + kPi);
  EXPECT_DOUBLE_EQ(l2.maxExtent(), std::sqrt(std::pow(std::sqrt(200.0) + kPi, 2) + 200.0));
  EXPECT_THROW(Space().addReedsShepp(kLo, kHi, 0.0), spaces::SpaceError);
  const double lo1[] = {0};
  EXPECT_THROW(Space().addReedsShepp(lo1, kHi, 1.0), spaces::SpaceError);
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

TEST(MobileCar, HasTheOriginalsPrimitivesAndFrames) {
  const auto model = collision::makeMobileCar();
  EXPECT_EQ(model.typeName(), "MobileCar");
  EXPECT_EQ(model.base(), collision::BaseJoint::Car);
  EXPECT_EQ(model.translationDims(), 2);
  ASSERT_EQ(model.links().size(), 6u);
  const Space space = model.makeSpace(kLo, kHi, 0);
  EXPECT_EQ(space.describe(), "RS(2)");
  const double q[] = {1, 2, kPi / 2};
  EXPECT_TRUE(model.basePosition(q).isApprox(Eigen::Vector3d(1, 2, -0.2)));
  // World heights (from FRONTEND-NOTES 2.4): chassis and spoiler [-0.15, 0.05], wheels [-0.25, -0.05].
  const Eigen::Isometry3d base = model.basePose(q);
  for (const auto& link : model.links()) {
    Eigen::Vector3d lo, hi;
    link.shape.worldBounds(base * link.offset, lo, hi);
    const bool wheel = link.name.rfind("wheel", 0) == 0;
    EXPECT_NEAR(lo.z(), wheel ? -0.25 : -0.15, 1e-9) << link.name;
    EXPECT_NEAR(hi.z(), wheel ? -0.05 : 0.05, 1e-9) << link.name;
    if (wheel) {  // axle along the car's y, which the yaw of pi/2 turns onto world -x
      EXPECT_NEAR(hi.x() - lo.x(), 0.08, 1e-9) << link.name;
      EXPECT_NEAR(hi.y() - lo.y(), 0.2, 1e-9) << link.name;
    }
  }
  // The spoiler leads: at yaw pi/2 it sits 0.4 ahead in world +y.
  const auto& spoiler = model.links()[1];
  EXPECT_TRUE((base * spoiler.offset).translation().head<2>().isApprox(Eigen::Vector2d(1, 2.4)));
}

TEST(MobileCar, MotionChecksFollowTheCurveNotTheChord) {
  // A car turning round to come back alongside its start (a U-turn to heading pi, 2.5 to the
  // left): the curve swings out to about |x| = 1 (forwards or, as its mirror image, in reverse),
  // the chord keeps to x = 0.
  const auto model = std::make_shared<collision::RobotModel>(collision::makeMobileCar());
  const Space space = model->makeSpace(kLo, kHi, 0);
  const double a[] = {0, 0, 0}, b[] = {0, 2.5, kPi - 1e-6};
  double far[3] = {0, 0, 0}, m[3];
  for (int i = 0; i <= 1000; ++i) {
    space.interpolate(a, b, i / 1000.0, m);
    if (std::abs(m[0]) > std::abs(far[0])) std::copy(m, m + 3, far);
  }
  ASSERT_GT(std::abs(far[0]), 0.9) << "the curve should swing out";
  auto empty = std::make_shared<collision::World>();
  auto world = std::make_shared<collision::World>();
  world->add("post", collision::Shape::box({0.2, 0.2, 1.0}), at(far[0], far[1], 0.0));
  const std::vector<collision::RobotPlacement> robots{{model, 0}};
  const auto checker = std::make_shared<collision::ValidityChecker>(space, world, robots);
  const auto free_checker = std::make_shared<collision::ValidityChecker>(space, empty, robots);
  collision::CollisionContext ctx;
  ASSERT_TRUE(checker->isValid(a, ctx));
  ASSERT_TRUE(checker->isValid(b, ctx));
  // The chord (straight in x, y, yaw, as an SE(2) space would interpolate) misses the post.
  const Space se2 = Space::se2(kLo, kHi);
  for (int i = 0; i <= 1000; ++i) {
    se2.interpolate(a, b, i / 1000.0, m);
    ASSERT_TRUE(checker->isValid(m, ctx)) << "chord state " << i << ": " << checker->explainInvalid(m);
  }
  const collision::MotionValidator motion(checker, 0.001), free_motion(free_checker, 0.001);
  EXPECT_TRUE(free_motion.checkMotion(a, b, ctx));
  EXPECT_FALSE(motion.checkMotion(a, b, ctx));
  EXPECT_LT(motion.validFraction(a, b, ctx), 1.0);
  // Cut at the curve's length, not the chord's.
  EXPECT_EQ(motion.segmentCount(a, b, ctx),
            static_cast<int>(std::ceil(space.distance(a, b) / (0.001 * space.groupExtents()[0]))));
}

TEST(ReedsSheppScenarios, LoadWithValidStartsAndGoals) {
  const std::string ours = std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/";
  const std::string ref = std::string(FIBTREE_REFERENCE_DIR) + "/scenarios/01_multirobots_easy/";
  const std::vector<std::pair<std::string, std::size_t>> files = {
      {ours + "reeds-shepp.yaml", 1},
      {ours + "reeds-shepp-decomposition.yaml", 5},
      {ours + "reeds-shepp-prioritization.yaml", 4},
      {ref + "04_ReedsSheppSimple_None.yaml", 1},
      {ref + "04_ReedsSheppSimple_Decomposition.yaml", 5},
      {ref + "04_ReedsSheppSimple_Prioritization.yaml", 4},
  };
  const bool have_reference = std::filesystem::is_directory(FIBTREE_REFERENCE_DIR);
  if (!have_reference)
    std::printf("[ skipped  ] reference data absent (%s): only our own car scenarios are checked\n", FIBTREE_REFERENCE_DIR);
  for (const auto& [file, nodes] : files) {
    SCOPED_TRACE(file);
    if (!have_reference && file.rfind(ref, 0) == 0) continue;
    const engine::Problem p = scenarios::loadFile(file);
    EXPECT_EQ(p.space.dof(), 12);
    EXPECT_EQ(p.space.describe(), "RS(2) x RS(2) x RS(2) x RS(2)");
    EXPECT_EQ(p.robots.size(), 4u);
    EXPECT_EQ(p.goal_threshold, 0.5);
    EXPECT_EQ(p.tree.nodes().size(), nodes);
    const auto checker = p.makeChecker();
    EXPECT_EQ(checker->explainInvalid(p.start.data()), "");
    EXPECT_EQ(checker->explainInvalid(p.goal.data()), "");
  }
  // The blocks are low: a car's wheels hit them, so the first car may not park on the west block.
  const engine::Problem p = scenarios::loadFile(ours + "reeds-shepp.yaml");
  std::vector<double> q = p.start;
  q[0] = -3;
  q[1] = 1;
  q[2] = 0.3;
  EXPECT_NE(p.makeChecker()->explainInvalid(q.data()).find("BlockWest"), std::string::npos);
}

}  // namespace
