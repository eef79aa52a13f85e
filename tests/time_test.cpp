// Time as a coordinate (issue 11 item 3): the speed limit and waiting, moving obstacles seen
// only by timed robots, time goals, the time fiber's section search, checkPath's time rules, the
// loader's time fields and their bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "cli_run.hpp"
#include "node_planner.hpp"
#include "time_section.hpp"
#include "time_routes.hpp"
#include "test_seed.hpp"

#include <algorithm>
#include <set>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace fibtree;

namespace {

// A sphere robot on R^3 (+ time when timed).
spaces::Space sphereSpace(bool timed, double v_max = 1.0, double t_max = 20.0) {
  const double lo[] = {-5, -5, -1}, hi[] = {5, 5, 1};
  spaces::Space s = spaces::Space::realVector(lo, hi);
  if (timed) s.addTime(t_max, v_max, 0);
  return s;
}

std::shared_ptr<const collision::RobotModel> sphere(double r) {
  return std::make_shared<const collision::RobotModel>(collision::makeSphereRobot(r));
}

// A sphere of radius 0.5 crossing x = 2 along y: from y = -3 at t = 0 to y = 3 at t = 4.
std::shared_ptr<collision::World> crossingWorld() {
  auto world = std::make_shared<collision::World>();
  collision::MovingObstacle m;
  m.name = "Crosser";
  m.model = sphere(0.5);
  m.start = {2, -3, 0};
  m.goal = {2, 3, 0};
  m.time_start = 0;
  m.time_goal = 4;
  world->addMoving(m);
  return world;
}

}  // namespace

TEST(TimeSpace, ReachabilityTruthTable) {
  const spaces::Space s = sphereSpace(true, 2.0);
  auto reach = [&](std::vector<double> a, std::vector<double> b) { return s.reachableInTime(a.data(), b.data()); };
  EXPECT_TRUE(reach({0, 0, 0, 1}, {0, 0, 0, 1}));    // standing still at one time
  EXPECT_FALSE(reach({0, 0, 0, 1}, {0.1, 0, 0, 1})); // moving without time passing
  EXPECT_FALSE(reach({0, 0, 0, 2}, {0, 0, 0, 1}));   // back in time, even standing still
  EXPECT_TRUE(reach({0, 0, 0, 1}, {0, 0, 0, 3}));    // waiting
  EXPECT_TRUE(reach({0, 0, 0, 0}, {2, 0, 0, 1}));    // exactly at the limit
  EXPECT_TRUE(reach({0, 0, 0, 0}, {3, 4, 0, 2.5}));  // Euclidean: 5 in 2.5 s
  EXPECT_FALSE(reach({0, 0, 0, 0}, {3, 4, 0, 2.49}));
  EXPECT_FALSE(reach({0, 0, 0, 0}, {2.001, 0, 0, 1}));
  EXPECT_EQ(s.timeAxis(0), 3);
  EXPECT_DOUBLE_EQ(s.maxVelocity(0), 2.0);
  EXPECT_DOUBLE_EQ(s.configDistance(std::vector<double>{0, 0, 0, 0}.data(), std::vector<double>{3, 4, 0, 9}.data(), 0), 5.0);
  EXPECT_TRUE(s.isTimed());
  EXPECT_FALSE(sphereSpace(false).isTimed());
  EXPECT_THROW(spaces::Space().addTime(20, 0.0), spaces::SpaceError);
  EXPECT_THROW(spaces::Space().addTime(20, -1.0), spaces::SpaceError);
  EXPECT_THROW(spaces::Space().addTime(0.0, 1.0), spaces::SpaceError);
}

TEST(TimeSpace, AngleDisplacementIsWrapped) {
  spaces::Space s;
  s.addSO2().addTime(10, 1.0, 0);
  const double a[] = {3.1, 0.0}, b[] = {-3.1, 0.1};  // 0.083 rad apart the short way
  EXPECT_TRUE(s.reachableInTime(a, b));
}

TEST(MovingObstacle, PoseIsClampedAndLinear) {
  collision::MovingObstacle m;
  m.model = sphere(0.1);
  m.start = {0, 0, 0};
  m.goal = {20, -10, 2};
  m.time_start = 0;
  m.time_goal = 20;
  double q[3];
  const std::vector<std::pair<double, std::vector<double>>> expected = {
      {-1, {0, 0, 0}}, {0, {0, 0, 0}}, {10, {10, -5, 1}}, {20, {20, -10, 2}}, {25, {20, -10, 2}}};
  for (const auto& [t, want] : expected) {
    m.stateAt(t, q);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(q[i], want[static_cast<std::size_t>(i)]) << "t = " << t;
  }
  collision::World w;
  m.time_goal = 0;
  EXPECT_THROW(w.addMoving(m), std::invalid_argument);
  m.time_goal = -1;
  EXPECT_THROW(w.addMoving(m), std::invalid_argument);
}

TEST(MovingObstacle, HitsATimedRobotAtTimeTAndNotAtTPlusDt) {
  const auto world = crossingWorld();
  const collision::ValidityChecker timed(sphereSpace(true), world, {{sphere(0.2), 0}});
  collision::CollisionContext ctx;
  // The crosser is at (2, 0) at t = 2: radius 0.5 + 0.2.
  const double at_t[] = {2, 0, 0, 2.0};
  const double later[] = {2, 0, 0, 2.5};   // the crosser is at y = 0.75 > 0.7
  const double earlier[] = {2, 0, 0, 1.5};  // y = -0.75
  EXPECT_FALSE(timed.isValid(at_t, ctx));
  EXPECT_NE(timed.explainInvalid(at_t).find("moving obstacle Crosser"), std::string::npos);
  EXPECT_TRUE(timed.isValid(later, ctx));
  EXPECT_TRUE(timed.isValid(earlier, ctx));
  // An untimed robot sees the static world only (spec A.7.3).
  const collision::ValidityChecker untimed(sphereSpace(false), world, {{sphere(0.2), 0}});
  EXPECT_TRUE(untimed.isValid(at_t, ctx));
}

TEST(MovingObstacle, GrownForTheCheckStep) {
  // Grown by half the crosser's motion over 0.2 s (speed 1.5: 0.15), it reaches 0.7 + 0.15.
  const auto world = crossingWorld();
  const collision::ValidityChecker grown(sphereSpace(true), world, {{sphere(0.2), 0}}, true, 0.2);
  collision::CollisionContext ctx;
  const double near[] = {2, 0, 0, 2.5};  // crosser at y = 0.75: 0.75 < 0.85
  const double far[] = {2, 0, 0, 2.65};  // y = 0.975
  EXPECT_FALSE(grown.isValid(near, ctx));
  EXPECT_TRUE(grown.isValid(far, ctx));
  EXPECT_GT(collision::timeStepBound(sphereSpace(true), 0.001), 0.0);
  EXPECT_EQ(collision::timeStepBound(sphereSpace(false), 0.001), 0.0);
}

TEST(TimedMotion, SpeedLimitAndWaiting) {
  auto checker = std::make_shared<const collision::ValidityChecker>(sphereSpace(true), std::make_shared<collision::World>(),
                                                                    std::vector<collision::RobotPlacement>{{sphere(0.2), 0}});
  const collision::MotionValidator motion(checker);
  collision::CollisionContext ctx;
  const double a[] = {0, 0, 0, 1};
  const double too_fast[] = {3, 0, 0, 2};
  const double slow[] = {3, 0, 0, 5};
  const double wait[] = {0, 0, 0, 7};
  const double back[] = {0, 0, 0, 0.5};
  EXPECT_FALSE(motion.checkMotion(a, too_fast, ctx));
  EXPECT_EQ(motion.validFraction(a, too_fast, ctx), 0.0);
  EXPECT_TRUE(motion.checkMotion(a, slow, ctx));
  EXPECT_TRUE(motion.checkMotion(a, wait, ctx));
  EXPECT_FALSE(motion.checkMotion(a, back, ctx));
}

namespace {

// A timed sphere from (0, 0) to (4, 0) whose straight run at full speed meets the crosser at
// x = 2 at t = 2: it must wait (or go slower). Tree: timed root over its untimed configuration.
engine::Problem crossingProblem() {
  engine::Problem p;
  p.name = "crossing-in-time";
  p.space = sphereSpace(true);
  p.world = crossingWorld();
  p.robots.push_back({"Timed", sphere(0.2), sphereSpace(true), 0, 0, {}, {}});
  p.start = {0, 0, 0, 0};
  p.goal = {4, 0, 0, 20};
  p.goal_threshold = 0.05;
  p.goal_time_axis = 3;
  p.goal_time_min = 4.0;
  p.goal_time_max = 20.0;
  engine::FibrationTree tree;
  tree.addNode("Timed", {{"Timed", p.robots[0].model, sphereSpace(true), {0, 1, 2, 3}}});
  tree.connect(0, tree.addNode("Path", {{"Path", p.robots[0].model, sphereSpace(false), {0, 1, 2}}}));
  tree.finish(p.space.metric());
  p.tree = tree;
  return p;
}

}  // namespace

TEST(TimeGoal, WindowAndConfigurationThreshold) {
  const engine::Problem p = crossingProblem();
  EXPECT_NO_THROW(p.validate());
  const double inside[] = {4.03, 0, 0, 10};
  const double too_early[] = {4, 0, 0, 3.9};
  const double too_far[] = {4.1, 0, 0, 10};
  EXPECT_TRUE(p.inGoal(inside));
  EXPECT_FALSE(p.inGoal(too_early));
  EXPECT_NEAR(p.goalTimeExcess(too_early), 0.1, 1e-12);
  EXPECT_FALSE(p.inGoal(too_far));
}

TEST(TimeSection, WaitsForTheCrosserAndPassesTheCheck) {
  const engine::Problem p = crossingProblem();
  engine::PlannerSettings settings;
  settings.seed = fibtree::testing::testSeed(3);
  settings.threads = 1;
  settings.time_limit_s = 20;
  const engine::Result r = engine::solve(p, settings);
  ASSERT_EQ(r.status, engine::Status::Exact) << r.message;
  const engine::PathCheck check = engine::checkPath(p, r.path);
  EXPECT_TRUE(check.valid) << check.reason;
  // Never faster than the limit, never back in time (checked independently of checkPath).
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    const auto& a = r.path[k - 1];
    const auto& b = r.path[k];
    EXPECT_GE(b[3], a[3]);
    EXPECT_LE(std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]), (b[3] - a[3]) * (1 + 1e-9) + 1e-12);
  }
  // The same path run at full speed from the start meets the crosser or breaks the limit.
  std::vector<std::vector<double>> rushed = r.path;
  double t = 0.0;
  for (std::size_t k = 1; k < rushed.size(); ++k) {
    t += std::hypot(rushed[k][0] - rushed[k - 1][0], rushed[k][1] - rushed[k - 1][1], rushed[k][2] - rushed[k - 1][2]) * 0.5;
    rushed[k][3] = t;
  }
  EXPECT_FALSE(engine::checkPath(p, rushed).valid);
}

TEST(PathCheck, TimeRulesAndMovingObstacles) {
  const engine::Problem p = crossingProblem();
  // Straight through at full speed: meets the crosser at x = 2, t = 2.
  const std::vector<std::vector<double>> straight = {{0, 0, 0, 0}, {4, 0, 0, 4}};
  auto c = engine::checkPath(p, straight);
  EXPECT_FALSE(c.valid);
  EXPECT_NE(c.reason.find("moving obstacle"), std::string::npos) << c.reason;
  // Waiting at x = 1 until the crosser has passed, then on.
  const std::vector<std::vector<double>> waits = {{0, 0, 0, 0}, {1, 0, 0, 1}, {1, 0, 0, 3.5}, {4, 0, 0, 6.5}};
  c = engine::checkPath(p, waits);
  EXPECT_TRUE(c.valid) << c.reason;
  const std::vector<std::vector<double>> fast = {{0, 0, 0, 0}, {1, 0, 0, 1}, {1, 0, 0, 3.5}, {4, 0, 0, 5.0}};
  c = engine::checkPath(p, fast);
  EXPECT_FALSE(c.valid);
  EXPECT_NE(c.reason.find("faster than its max_velocity"), std::string::npos) << c.reason;
  const std::vector<std::vector<double>> back = {{0, 0, 0, 0}, {1, 0, 0, 3.5}, {1, 0, 0, 3.0}, {4, 0, 0, 6.5}};
  c = engine::checkPath(p, back);
  EXPECT_FALSE(c.valid);
  EXPECT_NE(c.reason.find("back in time"), std::string::npos) << c.reason;
  const std::vector<std::vector<double>> early = {{0, 0, 0, 0}, {1, 0, 0, 1}, {1, 0, 0, 1}};
  c = engine::checkPath(p, early);
  EXPECT_FALSE(c.valid);
}

// ---- the loader ---------------------------------------------------------------------------------

namespace {

const fs::path kReference = FIBTREE_REFERENCE_DIR;
const fs::path kPathVelocity = kReference / "scenarios/03_taskspace/04_PathVelocityDecomposition.yaml";

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The built-in scenario with one piece of text replaced, loaded from the catalogue folder.
std::string builtIn() { return readFile(fs::path(FIBTREE_SOURCE_DIR) / "scenarios/data/path-velocity-decomposition.yaml"); }

void expectField(const std::string& text, const std::string& field, const std::string& mention) {
  const std::string source = (fs::path(FIBTREE_SOURCE_DIR) / "scenarios/data/bad-time.yaml").string();
  try {
    scenarios::loadText(text, source);
    ADD_FAILURE() << "loaded without error; expected " << field;
  } catch (const scenarios::ScenarioError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad-time.yaml"), std::string::npos) << e.what();
  }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expectPathVelocityShape(const engine::Problem& p) {
  EXPECT_EQ(p.space.dof(), 11);
  ASSERT_EQ(p.tree.size(), 3);
  EXPECT_EQ(p.tree.kindBelow(0), engine::FibrationKind::Sequential);
  EXPECT_EQ(p.tree.kindBelow(1), engine::FibrationKind::Partial);
  EXPECT_EQ(p.tree.fiberAxes(0), std::vector<int>{10});
  EXPECT_EQ(p.world->moving().size(), 3u);  // the duplicate key Obstacle5 counts twice
  EXPECT_DOUBLE_EQ(p.goal_threshold, 0.5);
  EXPECT_EQ(p.goal_time_axis, 10);
  EXPECT_DOUBLE_EQ(p.start[10], 0.0);  // lifted and checked at t = 0
  EXPECT_DOUBLE_EQ(p.goal_time_max, 20.0);
  EXPECT_GT(p.goal_time_min, 0.0);
  EXPECT_TRUE(p.makeChecker()->explainInvalid(p.start.data()).empty());
  EXPECT_NO_THROW(p.validate());
}

}  // namespace

TEST(TimeLoader, AuthorsPathVelocityFileLoadsUnchanged) {
  if (!fs::exists(kPathVelocity)) GTEST_SKIP() << "authors' files not found at " << kReference;
  scenarios::LoadOptions options;
  options.data_dir = kReference.string();
  expectPathVelocityShape(scenarios::loadFile(kPathVelocity.string(), options));
}

TEST(TimeLoader, BuiltInPathVelocityLoads) {
  expectPathVelocityShape(scenarios::loadFile(scenarios::resolve("path-velocity-decomposition")));
}

TEST(TimeLoader, MaxVelocityMustBePositive) {
  expectField(replaced(builtIn(), "max_velocity: 1.0", "max_velocity: 0"), "robots.Robot1.max_velocity", "must be > 0");
  expectField(replaced(builtIn(), "max_velocity: 1.0", "max_velocity: -2"), "robots.Robot1.max_velocity", "must be > 0");
}

TEST(TimeLoader, MovingObstacleIntervalMustBePositive) {
  expectField(replaced(builtIn(), "time_goal: 20.0", "time_goal: 0.0"), "obstacles.Obstacle4.time_goal", "zero");
  expectField(replaced(builtIn(), "time_goal: 20.0", "time_goal: -3.0"), "obstacles.Obstacle4.time_goal", "negative");
}

TEST(TimeLoader, GoalWindowEndingBeforeTheEarliestArrival) {
  expectField(replaced(builtIn(), "type: time", "type: time\n    time_window: [0.0, 0.1]"), "problem.goal.time_window",
              "before the earliest arrival");
}

// The CLI: exit 2 and one line naming the file and the field, for each bad time input.
TEST(TimeLoader, CliExitsWithTwoNamingFileAndField) {
  const fs::path dir = fs::temp_directory_path() / ("fibtree-time-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replaced(builtIn(), "max_velocity: 1.0", "max_velocity: 0"), "robots.Robot1.max_velocity"},
      {replaced(builtIn(), "time_goal: 20.0", "time_goal: 0.0"), "obstacles.Obstacle4.time_goal"},
      {replaced(builtIn(), "type: time", "type: time\n    time_window: [0.0, 0.1]"), "problem.goal.time_window"},
  };
  int k = 0;
  for (const auto& [text, field] : cases) {
    const fs::path file = dir / ("bad-" + std::to_string(k++) + ".yaml");
    std::ofstream(file) << text;
    // Relative URDF names resolve against the catalogue's folder.
    const auto run = fibtree::testing::runCli("solve " + file.string() + " --data-dir " + FIBTREE_SOURCE_DIR +
                                              "/scenarios/data --quiet --time-limit 1");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(file.string()), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(field), std::string::npos) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  }
  fs::remove_all(dir);
}

TEST(ResultAxes, OneNamePerConfigurationNumber) {
  const engine::Problem p = scenarios::loadFile(scenarios::resolve("path-velocity-decomposition"));
  // The mobile arm's base is planar (x, y); its arm-base yaw is the first joint of its chain.
  const std::vector<std::string> want = {"Robot1.x",  "Robot1.y",  "Robot1.q1", "Robot1.q2", "Robot1.q3", "Robot1.q4",
                                         "Robot1.q5", "Robot1.q6", "Robot1.q7", "Robot1.q8", "Robot1.t"};
  EXPECT_EQ(p.axisNames(), want);
  // Every built-in: as many names as configuration numbers, all distinct.
  for (const auto& entry : scenarios::catalogue()) {
    const engine::Problem q = scenarios::loadFile(entry.path);
    const auto names = q.axisNames();
    EXPECT_EQ(static_cast<int>(names.size()), q.space.dof()) << entry.name;
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << entry.name;
  }
}

TEST(ResultAxes, TheResultFileNamesItsColumns) {
  const fs::path out = fs::temp_directory_path() / ("fibtree-axes-" + std::to_string(::getpid()) + ".json");
  const auto run = fibtree::testing::runCli("solve disks-in-crossing --seed 1 --threads 1 --time-limit 20 --quiet --output " +
                                            out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string text = readFile(out);
  fs::remove(out);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["axes"].get<std::vector<std::string>>(), (std::vector<std::string>{"West.x", "West.y", "North.x", "North.y"}));
  ASSERT_FALSE(j["path"].empty());
  EXPECT_EQ(j["path"][0].size(), j["axes"].size());
}

// The timed nearest neighbour (spec A.7.6): the index filtered by reachability forwards in time
// returns what a brute-force scan over the reachable vertices returns, bit for bit, on the
// node's own metric and on a key stored after each state (the TCP-keyed nodes), as the tree
// grows through several sealed kd-tree levels.
TEST(TimedNearest, MatchesBruteForceOverTheReachableVertices) {
  const spaces::Space space = sphereSpace(true, 0.8, 20.0);
  const double klo[] = {-5, -5}, khi[] = {5, 5};
  spaces::Space key_space = spaces::Space::realVector(klo, khi);
  key_space.setMetric(spaces::Metric::LInfinity);
  const int n = space.storageSize(), key = 2;
  spaces::Rng rng(fibtree::testing::testSeed(1107));
  engine::TreeStore store(n + key, 5000);
  engine::NearestIndex by_state(space, store, 0);  // the state itself, a key after it
  engine::NearestIndex by_key(key_space, store, n);
  struct Reach {
    const spaces::Space* space;
    const engine::TreeStore* store;
    const double* q;
  };
  auto accept = [](const void* context, engine::VertexId id) {
    const auto* r = static_cast<const Reach*>(context);
    return r->space->reachableInTime(r->store->state(id), r->q);
  };
  std::vector<double> row(static_cast<std::size_t>(n + key)), q(static_cast<std::size_t>(n));
  int none = 0, some = 0;
  for (int i = 0; i < 3000; ++i) {
    space.sampleUniform(rng, row.data());
    row[3] *= 0.5;  // vertices early in time, queries all over it: both outcomes occur
    row[4] = row[0] + row[2];  // a key that is not a coordinate of the state
    row[5] = row[1] - row[2];
    store.add(row.data(), i ? 0 : engine::kNoVertex);
    by_state.update();
    by_key.update();
    if ((i + 1) % 250 != 0) continue;
    for (int k = 0; k < 60; ++k) {
      space.sampleUniform(rng, q.data());
      const double q_key[] = {q[0] + q[2], q[1] - q[2]};
      const Reach reach{&space, &store, q.data()};
      const engine::VertexFilter filter{accept, &reach};
      for (const bool keyed : {false, true}) {
        engine::VertexId want = engine::kNoVertex;
        double want_d = std::numeric_limits<double>::infinity();
        for (std::size_t v = 0; v < store.size(); ++v) {
          const double* s = store.state(static_cast<engine::VertexId>(v));
          if (!space.reachableInTime(s, q.data())) continue;
          const double d = keyed ? key_space.distance(q_key, s + n) : space.distance(q.data(), s);
          if (d < want_d) {
            want_d = d;
            want = static_cast<engine::VertexId>(v);
          }
        }
        double got_d = 0.0;
        const engine::VertexId got =
            keyed ? by_key.nearest(q_key, filter, &got_d) : by_state.nearest(q.data(), filter, &got_d);
        ASSERT_EQ(got, want) << "after " << i + 1 << " vertices, keyed " << keyed;
        ASSERT_EQ(got_d, want_d);
        (want == engine::kNoVertex ? none : some) += 1;
      }
    }
  }
  EXPECT_GT(by_state.sealedCount(), 0u);
  EXPECT_GT(none, 0);  // samples no vertex reaches (in the past, or too far too soon)
  EXPECT_GT(some, none / 4);
}

namespace {

// A wall across x = 2 with two gaps, north (y in (1, 2)) and south (y in (-2, -1)); a sphere of
// radius 0.45 parked in the north gap for the whole [0, 20] s (it creeps 0.01 along x).
std::shared_ptr<collision::World> twoGapWorld() {
  auto world = std::make_shared<collision::World>();
  auto wall = [&](const char* name, double y_lo, double y_hi) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(2.0, 0.5 * (y_lo + y_hi), 0.0);
    world->add(name, collision::Shape::box(Eigen::Vector3d(0.4, y_hi - y_lo, 2.0)), pose);
  };
  wall("middle", -1.0, 1.0);
  wall("north", 2.0, 5.0);
  wall("south", -5.0, -2.0);
  collision::MovingObstacle parked;
  parked.name = "Parked";
  parked.model = sphere(0.45);
  parked.start = {2.0, 1.5, 0};
  parked.goal = {2.01, 1.5, 0};
  parked.time_start = 0;
  parked.time_goal = 20;
  world->addMoving(parked);
  return world;
}

engine::Problem twoGapProblem() {
  engine::Problem p = crossingProblem();
  p.name = "two-gaps-in-time";
  p.world = twoGapWorld();
  return p;
}

// twoGapProblem() with the motion validators of its timed root and untimed child, and a child
// planner whose tree holds both routes to the goal: the north one first (the published path),
// then the south one. Trees built by hand, so the first path is the blocked one.
struct TwoGapRoutes {
  engine::Problem p = twoGapProblem();
  std::shared_ptr<collision::MotionValidator> root_motion, child_motion;
  std::unique_ptr<engine::NodePlanner> child;
  collision::CollisionContext ctx;

  engine::NodeSetup rootSetup() const {
    engine::NodeSetup s;
    s.motion = root_motion;
    s.start = p.start;
    s.goal = std::make_shared<engine::ProblemGoal>(p);
    return s;
  }
};

void buildTwoGapRoutes(TwoGapRoutes& r) {
  const std::vector<std::shared_ptr<const collision::RobotModel>> models{sphere(0.2)};
  auto checker = [&](bool timed) {
    return std::make_shared<const collision::ValidityChecker>(sphereSpace(timed), r.p.world,
                                                              std::vector<collision::RobotPlacement>{{models[0], 0}});
  };
  r.root_motion = std::make_shared<collision::MotionValidator>(checker(true), 0.01);
  r.child_motion = std::make_shared<collision::MotionValidator>(checker(false), 0.01);
  engine::NodeSetup child_setup;
  child_setup.motion = r.child_motion;
  child_setup.start = {0, 0, 0};
  child_setup.goal = std::make_shared<engine::BallGoal>(r.child_motion->checker().space(), std::vector<double>{4, 0, 0}, 0.05);
  child_setup.stop_when_solved = false;
  r.child = std::make_unique<engine::NodePlanner>(child_setup);
  bool reached = false;
  r.child->addChain(0, {{1.2, 1.5, 0}, {2.8, 1.5, 0}, {4, 0, 0}}, r.ctx, &reached);
  ASSERT_TRUE(reached);
  r.child->addChain(0, {{1.2, -1.5, 0}, {2.8, -1.5, 0}, {4, 0, 0}}, r.ctx, &reached);
  ASSERT_TRUE(reached);
  ASSERT_EQ(r.child->publishedPaths(), 1u);
  ASSERT_GT(r.child->solution()->states[1][1], 1.0);  // the first path is the north one
}

}  // namespace

// The child's first path goes through the north gap, which the parked sphere blocks at every
// time: no timing of it works, and the time section must take the other branch of the child's
// tree (the south gap). Trees built by hand, so the first path is the blocked one.
TEST(TimeSection, AbandonsARouteBlockedForTheWholeIntervalForAnotherBranch) {
  TwoGapRoutes routes;
  ASSERT_NO_FATAL_FAILURE(buildTwoGapRoutes(routes));
  const engine::Problem& p = routes.p;
  engine::NodePlanner& child = *routes.child;
  collision::CollisionContext& ctx = routes.ctx;
  {  // the published path alone: every timing meets the parked sphere
    engine::NodePlanner root(routes.rootSetup());
    EXPECT_FALSE((engine::detail::TimeSectionSearch{{p.tree, 0, root, child, ctx, nullptr}, child.solution()}.run()));
  }
  engine::NodePlanner root(routes.rootSetup());
  engine::detail::ChildBranches branches(p.tree, 0, root.setup(), child, fibtree::testing::testSeed(11));
  branches.fresh_trees = false;  // the hand-built tree's branches only
  bool solved = false;
  for (int k = 0; k < 16 && !solved; ++k) {
    const auto branch = branches.next(ctx, nullptr);
    ASSERT_TRUE(branch);
    solved = engine::detail::TimeSectionSearch{{p.tree, 0, root, child, ctx, nullptr}, branch.get()}.run();
  }
  EXPECT_EQ(branches.goalVertices(), 2u);
  ASSERT_TRUE(solved);
  const std::vector<std::vector<double>> path = root.path();
  const engine::PathCheck check = engine::checkPath(p, path);
  EXPECT_TRUE(check.valid) << check.reason;
  bool south = false;
  for (const auto& q : path) south = south || q[1] < -1.0;
  EXPECT_TRUE(south);
}

// Routes are compared at equal arc-length fractions: the same line cut differently is the same
// route, a parallel line is as far as its offset, and the most novel candidate is the far one.
TEST(TimeRoutes, NoveltyIsTheMeanDistanceToTheNearestRouteTried) {
  const engine::Problem p = twoGapProblem();  // node 1 is a leaf: routes are its own states
  engine::detail::RouteMemory memory(p.tree, 1);
  const std::vector<std::vector<double>> line{{0, 0, 0}, {4, 0, 0}};
  const std::vector<std::vector<double>> cut{{0, 0, 0}, {1, 0, 0}, {1.5, 0, 0}, {4, 0, 0}};
  const std::vector<std::vector<double>> north{{0, 1, 0}, {4, 1, 0}}, far{{0, -3, 0}, {4, -3, 0}};
  EXPECT_TRUE(std::isinf(memory.novelty(memory.route(line))));
  memory.tried(memory.route(line));
  EXPECT_NEAR(memory.novelty(memory.route(cut)), 0.0, 1e-12);
  EXPECT_NEAR(memory.novelty(memory.route(north)), 1.0, 1e-12);
  EXPECT_EQ(engine::detail::mostNovel(memory, {cut, north, far, line}), 2u);
  memory.tried(memory.route(far));
  EXPECT_NEAR(memory.novelty(memory.route(north)), 1.0, 1e-12);  // the nearest tried counts
  EXPECT_EQ(memory.triedCount(), 2u);
}

// With route novelty, once a section has followed one route, the next branch path takes the
// other (both goal vertices are candidates): north tried gives south, and south tried gives north.
TEST(TimeSection, RouteNoveltyTakesTheBranchUnlikeTheRoutesTried) {
  const engine::Problem p = twoGapProblem();
  const std::vector<std::shared_ptr<const collision::RobotModel>> models{sphere(0.2)};
  auto child_motion = std::make_shared<collision::MotionValidator>(
      std::make_shared<const collision::ValidityChecker>(sphereSpace(false), p.world,
                                                         std::vector<collision::RobotPlacement>{{models[0], 0}}),
      0.01);
  engine::NodeSetup child_setup;
  child_setup.motion = child_motion;
  child_setup.start = {0, 0, 0};
  child_setup.goal = std::make_shared<engine::BallGoal>(child_motion->checker().space(), std::vector<double>{4, 0, 0}, 0.05);
  child_setup.stop_when_solved = false;
  engine::NodePlanner child(child_setup);
  collision::CollisionContext ctx;
  bool reached = false;
  child.addChain(0, {{1.2, 1.5, 0}, {2.8, 1.5, 0}, {4, 0, 0}}, ctx, &reached);
  ASSERT_TRUE(reached);
  child.addChain(0, {{1.2, -1.5, 0}, {2.8, -1.5, 0}, {4, 0, 0}}, ctx, &reached);
  ASSERT_TRUE(reached);
  engine::NodeSetup root_setup;
  root_setup.start = p.start;
  root_setup.goal = std::make_shared<engine::ProblemGoal>(p);
  const engine::PlannerSettings settings;
  const std::uint64_t seed = fibtree::testing::testSeed(17);
  auto side = [](const engine::PathSnapshot& path) {
    double y = 0.0;
    for (const auto& q : path.states) y = std::abs(q[1]) > std::abs(y) ? q[1] : y;
    return y;
  };
  for (const double tried_side : {1.0, -1.0}) {
    engine::detail::ChildBranches branches(p.tree, 0, root_setup, child, seed);
    branches.fresh_trees = false;
    branches.preferNovelRoutes(settings, nullptr);
    engine::PathSnapshot tried;
    tried.states = {{0, 0, 0}, {1.2, 1.5 * tried_side, 0}, {2.8, 1.5 * tried_side, 0}, {4, 0, 0}};
    branches.noteTried(tried);
    for (int k = 0; k < 4; ++k) {
      const auto branch = branches.next(ctx, nullptr);
      ASSERT_TRUE(branch);
      EXPECT_LT(side(*branch) * tried_side, -1.0) << "call " << k << ", tried side " << tried_side;
    }
  }
}

// Route walls (settings.time_route_walls): a section over the north route stalls before the
// parked sphere with most of the interval to spare; that point becomes a wall, which bars routes
// through the north gap (published, tree or fresh paths) but never the start or the goal, and the
// branches then take the south route at every call.
TEST(TimeSection, AStallWithTimeToSpareWallsOffItsRoute) {
  TwoGapRoutes routes;
  ASSERT_NO_FATAL_FAILURE(buildTwoGapRoutes(routes));
  const engine::Problem& p = routes.p;
  engine::NodePlanner& child = *routes.child;
  collision::CollisionContext& ctx = routes.ctx;
  engine::NodePlanner root(routes.rootSetup());

  // The north path (the published one) stalls in front of the gap (x < 2 - 0.45 - 0.2), at
  // about 2 s of the 20, so with some 17 s to spare.
  engine::detail::TimeSectionSearch::Stall stall;
  ASSERT_FALSE((engine::detail::TimeSectionSearch{{p.tree, 0, root, child, ctx, nullptr}, child.solution(), {}, &stall}.run()));
  ASSERT_EQ(stall.child_state.size(), 3u);
  EXPECT_LT(stall.child_state[0], 1.35);
  EXPECT_GT(stall.child_state[1], 1.0);
  EXPECT_GT(stall.spare, 10.0);

  const engine::PathSnapshot north = *child.solution();
  const std::vector<std::vector<double>> south{{0, 0, 0}, {1.2, -1.5, 0}, {2.8, -1.5, 0}, {4, 0, 0}};
  engine::detail::ChildBranches branches(p.tree, 0, root.setup(), child, fibtree::testing::testSeed(23));
  branches.fresh_trees = false;
  EXPECT_FALSE(branches.noteStall(stall)) << "off by default";
  branches.route_walls = true;
  engine::detail::TimeSectionSearch::Stall at_start{{0.1, 0, 0}, 15.0}, at_goal{{3.9, 0.1, 0}, 15.0},
      too_little{stall.child_state, branches.wall_spare - 0.5};
  EXPECT_FALSE(branches.noteStall(at_start));
  EXPECT_FALSE(branches.noteStall(at_goal));
  EXPECT_FALSE(branches.noteStall(too_little)) << "a path that only took too long is no wall";
  EXPECT_EQ(branches.walls(), 0u);
  EXPECT_FALSE(branches.blocked(north.states));
  ASSERT_TRUE(branches.noteStall(stall));
  EXPECT_EQ(branches.walls(), 1u);
  EXPECT_TRUE(branches.blocked(north.states));
  EXPECT_FALSE(branches.blocked(south));
  for (int k = 0; k < 8; ++k) {
    const auto branch = branches.next(ctx, nullptr);
    ASSERT_TRUE(branch);
    EXPECT_FALSE(branches.blocked(branch->states)) << "call " << k;
    double y = 0.0;
    for (const auto& q : branch->states) y = std::min(y, q[1]);
    EXPECT_LT(y, -1.0) << "call " << k << ": the south route";
  }
  // And the south route is timed (the section solves the node).
  const auto branch = branches.next(ctx, nullptr);
  ASSERT_TRUE(branch);
  ASSERT_TRUE((engine::detail::TimeSectionSearch{{p.tree, 0, root, child, ctx, nullptr}, branch.get()}.run()));
  const engine::PathCheck check = engine::checkPath(p, root.path());
  EXPECT_TRUE(check.valid) << check.reason;
}

// A wall is a point: a route's clearance is its least distance to one, along its segments.
TEST(TimeRoutes, ClearanceIsTheLeastDistanceFromTheSegmentsToAWall) {
  const engine::Problem p = twoGapProblem();  // node 1 is a leaf: images are its own states
  engine::detail::RouteMemory memory(p.tree, 1);
  const std::vector<std::vector<double>> line{{0, 0, 0}, {4, 0, 0}};
  EXPECT_TRUE(std::isinf(memory.clearance(line)));
  memory.keepClear({0, 0, 0});
  EXPECT_FALSE(memory.wall({0.2, 0, 0}, 0.25));
  EXPECT_TRUE(memory.wall({0.3, 0, 0}, 0.25));
  ASSERT_TRUE(memory.wall({2, 1, 0}, 0.25));
  EXPECT_EQ(memory.wallCount(), 2u);
  EXPECT_NEAR(memory.clearance(line), 0.0, 1e-12);
  const std::vector<std::vector<double>> high{{0, 2, 0}, {4, 2, 0}}, corner{{0, 3, 0}, {2, 3, 0}, {2, 5, 0}};
  EXPECT_NEAR(memory.clearance(high), 1.0, 1e-12);
  EXPECT_NEAR(memory.clearance(corner), 2.0, 1e-12);
}

// The two seeds the time section search left unsolved at 30 s (3 and 6: every section followed
// the lane a moving arm fills, or a raw arm path longer than the 20 s there are) solve at one
// thread within a vertex budget, and their paths pass the independent check.
TEST(PathVelocityDecomposition, TheSeedsThatStuckSolveWithinAVertexBudget) {
  const engine::Problem p = scenarios::loadFile(scenarios::resolve("path-velocity-decomposition"));
  for (const std::uint64_t seed : {3, 6}) {
    std::printf("[ seed     ] %llu\n", static_cast<unsigned long long>(seed));
    engine::PlannerSettings settings;
    settings.seed = seed;
    settings.threads = 1;
    settings.time_limit_s = 600;
    settings.max_vertices = 150000;
    const engine::Result r = engine::solve(p, settings);
    ASSERT_EQ(r.status, engine::Status::Exact) << "seed " << seed << ": " << r.message;
    const engine::PathCheck check = engine::checkPath(p, r.path);
    EXPECT_TRUE(check.valid) << "seed " << seed << ": " << check.reason;
    std::printf("seed %llu: %.2f s, %llu vertices\n", static_cast<unsigned long long>(seed), r.time_s,
                static_cast<unsigned long long>(r.vertices));
  }
}

// Route walls and the child's margins (settings.time_route_walls, time_child_margins): seeds 3-5,
// which took main 92,000-205,000 vertices at one thread (seed 3 unsolved in 60 s), solve within
// 80,000 (11,099, 38,457 and 31,038 at commit time), their paths pass the independent check, and
// without both seed 3 runs out of that budget.
TEST(PathVelocityDecomposition, RouteWallsAndChildMarginsSolveTheSlowSeedsWithinAVertexBudget) {
  const engine::Problem p = scenarios::loadFile(scenarios::resolve("path-velocity-decomposition"));
  auto settingsFor = [](std::uint64_t seed) {
    engine::PlannerSettings settings;
    settings.seed = seed;
    settings.threads = 1;
    settings.time_limit_s = 600;
    settings.max_vertices = 80000;
    settings.unsolved_share = 1.0;  // the time fixes alone, at the paper's selection weights
    return settings;
  };
  for (const std::uint64_t seed : {3, 4, 5}) {
    std::printf("[ seed     ] %llu\n", static_cast<unsigned long long>(seed));
    const engine::Result r = engine::solve(p, settingsFor(seed));
    ASSERT_EQ(r.status, engine::Status::Exact) << "seed " << seed << ": " << r.message;
    const engine::PathCheck check = engine::checkPath(p, r.path);
    EXPECT_TRUE(check.valid) << "seed " << seed << ": " << check.reason;
    std::printf("seed %llu: %.2f s, %llu vertices\n", static_cast<unsigned long long>(seed), r.time_s,
                static_cast<unsigned long long>(r.vertices));
  }
  engine::PlannerSettings off = settingsFor(3);
  off.time_route_walls = false;
  off.time_child_margins = false;
  EXPECT_EQ(engine::solve(p, off).status, engine::Status::VertexLimit) << "seed 3 without walls and margins";
}

// The built-in PathVelocity scenario at one thread, a fixed seed, a vertex budget (not the
// clock): it solves and its path passes the independent check (time, speed, moving arms, TCP band).
TEST(PathVelocityDecomposition, SolvesAndChecks) {
  const engine::Problem p = scenarios::loadFile(scenarios::resolve("path-velocity-decomposition"));
  engine::PlannerSettings settings;
  settings.seed = fibtree::testing::testSeed(1);
  settings.threads = 1;
  settings.time_limit_s = 600;
  settings.max_vertices = 400000;
  const engine::Result r = engine::solve(p, settings);
  ASSERT_EQ(r.status, engine::Status::Exact) << r.message;
  const engine::PathCheck check = engine::checkPath(p, r.path);
  EXPECT_TRUE(check.valid) << check.reason;
}
