// `fibtree bench` and the SVG writers, driven through the CLI library on the fastest built-in
// scenario: the files appear, have the documented shape, and bad input is refused.
#include <gtest/gtest.h>

#include <regex>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>
#include <string>

#include "bench.hpp"
#include "campaign.hpp"
#include "run_table.hpp"
#include "stats.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "svg.hpp"
#include "test_seed.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fibtree;

/// A fresh folder per test, removed afterwards.
class BenchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("fibtree-bench-test-" + std::to_string(getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + what.size())) ++n;
  return n;
}

bool looksLikeSvg(const std::string& text) {
  return (text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0) && text.find("</svg>") != std::string::npos;
}

cli::BenchOptions smallBench(const fs::path& out) {
  cli::BenchOptions o;
  o.scenarios = {"disks-in-crossing"};
  o.planners = {"fibration-rrt", "rrt"};
  o.runs = 3;
  o.time_limit_s = 5.0;
  o.seed = fibtree::testing::testSeed(1);
  o.out_dir = out.string();
  o.progress = false;
  return o;
}

TEST_F(BenchTest, WritesLogCsvAndSuccessGraph) {
  const fs::path out = dir_ / "results";  // not there yet: runBench creates it
  ASSERT_EQ(cli::runBench(smallBench(out)), 0);

  const fs::path csv = out / "runs.csv", log = out / "disks-in-crossing.log",
                 svg = out / "disks-in-crossing-success.svg";
  ASSERT_TRUE(fs::exists(csv));
  ASSERT_TRUE(fs::exists(log));
  ASSERT_TRUE(fs::exists(svg));

  std::ifstream in(csv);
  std::string header, line;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header,
            "job,jobs,group,scenario,planner,threads,run,seed,time_limit_s,solved,outcome,status,time_s,iterations,"
            "vertices,collision_checks,path_states,path_length,goal_distance,range,goal_bias,path_correct,"
            "raw_path_length,simplify_time_s,message");
  const auto rows = cli::readRuns(csv.string());
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].job, i);
    EXPECT_EQ(rows[i].jobs, 6u);
    EXPECT_EQ(rows[i].scenario, "disks-in-crossing");
    EXPECT_EQ(rows[i].solved(), rows[i].status == "exact" && rows[i].path_correct) << rows[i].message;
    // Shortcutting only ever shortens; the raw length is the planner's own path.
    if (rows[i].solved()) {
      EXPECT_LE(rows[i].path_length, rows[i].raw_path_length);
    }
  }
  EXPECT_TRUE(fs::exists(out / "summary.txt"));

  const std::string text = readFile(log);
  EXPECT_EQ(text.rfind("OMPL version", 0), 0u);
  EXPECT_NE(text.find("\n2 planners\n"), std::string::npos);
  EXPECT_NE(text.find("\n3 runs per planner\n"), std::string::npos);
  EXPECT_EQ(count(text, "\n3 runs\n"), 2u);  // one block per planner
  EXPECT_NE(text.find("\ngeometric_fibration-rrt\n"), std::string::npos);
  EXPECT_NE(text.find("\ngeometric_rrt\n"), std::string::npos);
  EXPECT_NE(text.find("\n1 enum type\nstatus|"), std::string::npos);

  EXPECT_TRUE(looksLikeSvg(readFile(svg)));
  EXPECT_EQ(count(readFile(svg), "<path "), 4u);  // one step curve and one interval band per planner
}

TEST_F(BenchTest, ViewWritesAPagePerPlannerForItsBestRun) {
  cli::BenchOptions o = smallBench(dir_);
  o.view = true;
  ASSERT_EQ(cli::runBench(o), 0);
  // The best run: solved with the shortest path; its length is in runs.csv as well.
  const auto rows = cli::readRuns((dir_ / "runs.csv").string());
  for (const std::string planner : {"fibration-rrt", "rrt"}) {
    const fs::path page = dir_ / ("disks-in-crossing-" + planner + "-view.html");
    ASSERT_TRUE(fs::exists(page)) << page;
    const std::string html = readFile(page);
    EXPECT_NE(html.find("\"planner\":\"" + planner + "\""), std::string::npos);
    EXPECT_NE(html.find("\"scenario\":\"DisksInCrossing\""), std::string::npos);
    double shortest = 1e300;
    for (const auto& r : rows)
      if (r.planner == planner && r.solved()) shortest = std::min(shortest, r.path_length);
    ASSERT_LT(shortest, 1e300) << "no solved run of " << planner;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(html, m, std::regex("\"path_length\":([0-9.eE+-]+)")));
    EXPECT_NEAR(std::stod(m[1].str()), shortest, 1e-6 * shortest) << planner;
  }
  EXPECT_FALSE(fs::exists(dir_ / ".run-0.json")) << "the runs' result files are removed";
}

TEST_F(BenchTest, NamesPlannersByThreadCountWhenSeveralAreBenchmarked) {
  cli::BenchOptions o = smallBench(dir_);
  o.planners = {"rrt"};
  o.threads = {1, 2};
  o.runs = 1;
  ASSERT_EQ(cli::runBench(o), 0);
  const std::string text = readFile(dir_ / "disks-in-crossing.log");
  EXPECT_NE(text.find("\ngeometric_rrt-1t\n"), std::string::npos);
  EXPECT_NE(text.find("\ngeometric_rrt-2t\n"), std::string::npos);
}

TEST_F(BenchTest, RefusesBadInput) {
  cli::BenchOptions o = smallBench(dir_);
  o.planners = {"no-such-planner"};
  EXPECT_EQ(cli::runBench(o), 2);
  o.planners = {"fibration-rrt:scenario:fast"};  // only "paper" may follow the tree
  EXPECT_EQ(cli::runBench(o), 2);
  o = smallBench(dir_);
  o.runs = 0;
  EXPECT_EQ(cli::runBench(o), 2);
  o = smallBench(dir_);
  o.scenarios = {"no-such-scenario"};
  EXPECT_THROW(cli::runBench(o), scenarios::ScenarioError);
  EXPECT_FALSE(fs::exists(dir_ / "runs.csv"));  // nothing run, nothing written
}

TEST_F(BenchTest, SceneSvgDrawsOnePathPerRobot) {
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve("disks-in-crossing"));
  engine::PlannerSettings settings;
  settings.seed = fibtree::testing::testSeed(7);
  settings.time_limit_s = 30.0;
  const engine::Result result = engine::solve(problem, settings);
  ASSERT_TRUE(result.solved()) << engine::toString(result.status) << " " << result.message;

  const fs::path path = dir_ / "scene.svg";
  cli::writeSceneSvg(problem, result, path.string());
  const std::string text = readFile(path);
  EXPECT_TRUE(looksLikeSvg(text));
  EXPECT_EQ(count(text, "<polyline"), problem.robots.size());
  for (const auto& r : problem.robots) EXPECT_NE(text.find(">" + r.name + "<"), std::string::npos) << r.name;
  EXPECT_NE(text.find(problem.name), std::string::npos);

  engine::Result unsolved = result;
  unsolved.status = engine::Status::Timeout;
  unsolved.path.clear();
  cli::writeSceneSvg(problem, unsolved, path.string());
  EXPECT_EQ(count(readFile(path), "<polyline"), 0u);
}

// Numbers of the picture's tick labels (every text element that is a plain number).
std::vector<double> tickLabels(const std::string& svg) {
  std::vector<double> out;
  static const std::regex number(">(-?[0-9]+(\\.[0-9]+)?)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), number); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod((*it)[1].str()));
  return out;
}

// Fixed arms holding their TCPs on a wall: drawn by forward kinematics, seen face on from their
// side, their end effectors' paths traced, and the picture spans what they reach, not their
// joint bounds (which the first two state coordinates of a fixed arm are).
TEST_F(BenchTest, SceneSvgShowsFixedArmsOnAWallFaceOnWithTheirEndEffectorPaths) {
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve("fixed-on-wall"));
  engine::Result result;
  result.status = engine::Status::Exact;
  result.path = {problem.start, problem.goal};
  const fs::path path = dir_ / "wall.svg";
  cli::writeSceneSvg(problem, result, path.string());
  std::string text = readFile(path);
  ASSERT_TRUE(looksLikeSvg(text));
  EXPECT_NE(text.find("seen from -x"), std::string::npos);  // the bases stand at x = 0, the wall at x = 0.5
  EXPECT_NE(text.find(">z (m)<"), std::string::npos);
  EXPECT_EQ(count(text, "<polyline"), problem.robots.size());  // one end-effector path each, no base path
  EXPECT_NE(text.find("path (end effector)"), std::string::npos);
  EXPECT_EQ(text.find("path (base)"), std::string::npos);
  const std::vector<double> ticks = tickLabels(text);
  ASSERT_FALSE(ticks.empty());
  for (double t : ticks) EXPECT_LE(std::abs(t), 2.0) << "a tick at " << t << " m: the arms reach about 1.3 m";

  cli::writeSceneSvg(problem, result, path.string(), nullptr, "", cli::ViewFrom::PlusZ);
  text = readFile(path);
  EXPECT_NE(text.find("seen from +z"), std::string::npos);
  EXPECT_NE(text.find(">y (m)<"), std::string::npos);
  EXPECT_THROW(cli::parseViewFrom("up"), std::invalid_argument);
  EXPECT_EQ(cli::parseViewFrom("-y"), cli::ViewFrom::MinusY);
  EXPECT_EQ(cli::parseViewFrom("x"), cli::ViewFrom::PlusX);
}

// Moving obstacles are drawn where they are at each frame's time, and the caption says the time.
TEST_F(BenchTest, RenderFramesDrawMovingObstaclesAtTheFramesTime) {
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve("path-velocity-decomposition"));
  ASSERT_TRUE(problem.world && !problem.world->moving().empty());
  const int time_axis = problem.space.timeAxis(0);
  ASSERT_GE(time_axis, 0);
  engine::Result result;
  result.status = engine::Status::Exact;
  std::vector<double> later = problem.start;
  later[static_cast<std::size_t>(time_axis)] = problem.space.upperBound(time_axis);  // waiting to the end
  result.path = {problem.start, later};
  const auto files = cli::writeRenderFrames(problem, result, (dir_ / "frames").string(), 2);
  ASSERT_EQ(files.size(), 2u);
  auto movingGroup = [](const std::string& svg) {
    const auto begin = svg.find("<g id=\"moving\">");
    return begin == std::string::npos ? std::string() : svg.substr(begin, svg.find("</g>", begin) - begin);
  };
  const std::string first = readFile(files[0]), last = readFile(files[1]);
  EXPECT_NE(first.find(", t = 0.00 s"), std::string::npos);
  EXPECT_EQ(last.find(", t = 0.00 s"), std::string::npos);
  ASSERT_FALSE(movingGroup(first).empty());
  EXPECT_NE(movingGroup(first), movingGroup(last)) << "the obstacles moved between t = 0 and the end";
}

TEST_F(BenchTest, SceneSvgNamesTheFileItCannotWrite) {
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve("disks-in-crossing"));
  const std::string path = (dir_ / "missing" / "scene.svg").string();
  try {
    cli::writeSceneSvg(problem, engine::Result{}, path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace

// ---- honest counting, campaigns, shards ---------------------------------------------------------

TEST(BenchStats, WilsonIntervalMatchesPublishedValues) {
  // Newcombe (1998), Statistics in Medicine 17:857, Table I, method 3 (score interval).
  const std::pair<int, int> cases[] = {{81, 263}, {15, 148}, {0, 20}, {1, 29}};
  const double expected[][2] = {{0.2553, 0.3662}, {0.0624, 0.1605}, {0.0, 0.1611}, {0.0061, 0.1718}};
  for (std::size_t i = 0; i < 4; ++i) {
    const cli::RateInterval ci = cli::wilsonInterval(cases[i].first, cases[i].second);
    EXPECT_NEAR(ci.low, expected[i][0], 5e-5) << cases[i].first << "/" << cases[i].second;
    EXPECT_NEAR(ci.high, expected[i][1], 5e-5) << cases[i].first << "/" << cases[i].second;
  }
  // The paper's 10 runs: 8/10 is [0.49, 0.94]; 10/10 still leaves room below 1.
  EXPECT_NEAR(cli::wilsonInterval(8, 10).low, 0.4902, 5e-5);
  EXPECT_NEAR(cli::wilsonInterval(8, 10).high, 0.9433, 5e-5);
  EXPECT_NEAR(cli::wilsonInterval(10, 10).low, 0.7225, 5e-5);
  EXPECT_DOUBLE_EQ(cli::wilsonInterval(10, 10).high, 1.0);
}

TEST(BenchStats, RunRowsSurviveTheirCsvRoundTrip) {
  cli::RunRow r;
  r.job = 7;
  r.jobs = 9;
  r.group = "A, \"quoted\" group";
  r.planner = "ompl-qrrt (OMPL 1.5.2 QRRT, 2020)";
  r.outcome = "solved";
  r.status = "exact";
  r.time_s = 0.1 + 0.2;
  r.path_length = 1.0 / 3.0;
  r.raw_path_length = 2.0 / 3.0;
  r.simplify_time_s = 0.125;
  r.message = "line one\nline two";
  std::ostringstream s;
  cli::writeRun(s, r);
  std::string line = s.str();
  line.pop_back();
  const cli::RunRow back = cli::parseRun(line);
  EXPECT_EQ(back.group, r.group);
  EXPECT_EQ(back.message, r.message);
  EXPECT_EQ(back.time_s, r.time_s);
  EXPECT_EQ(back.path_length, r.path_length);
  EXPECT_EQ(back.raw_path_length, r.raw_path_length);
  EXPECT_EQ(back.simplify_time_s, r.simplify_time_s);
  EXPECT_TRUE(back.solved());
  EXPECT_THROW(cli::parseRun("1,2,3"), std::invalid_argument);

  // Through a file: the quoted newline does not split the record.
  const fs::path file = fs::temp_directory_path() / ("fibtree-runs-" + std::to_string(getpid()) + ".csv");
  {
    std::ofstream out(file);
    cli::writeRunHeader(out);
    cli::writeRun(out, r);
    cli::writeRun(out, r);
  }
  const auto rows = cli::readRuns(file.string());
  fs::remove(file);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].message, r.message);
}

// The tail columns: p90 and max over all runs (a failure is +inf, shown "-"), path lengths over
// the solved runs only.
TEST(BenchStats, SummaryTableShowsTheTailAndBothPathLengths) {
  std::vector<cli::RunRow> rows;
  for (int k = 0; k < 10; ++k) {
    cli::RunRow r;
    r.job = static_cast<std::size_t>(k);
    r.jobs = 20;
    r.group = "G";
    r.planner = "all-solved";
    r.run = k;
    r.time_limit_s = 60.0;
    r.outcome = "solved";
    r.status = "exact";
    r.time_s = k + 1.0;                // 1 .. 10: p90 9.1, max 10
    r.raw_path_length = 10.0 + k;      // median 14.5
    r.path_length = 5.0 + k;           // median 9.5
    rows.push_back(r);
    r.job += 10;
    r.planner = "one-timeout";
    if (k == 9) r.outcome = "timeout", r.status = "timeout", r.time_s = 60.0, r.raw_path_length = r.path_length = 1e9;
    rows.push_back(r);
  }
  const std::string table = cli::summaryTable(rows);
  std::istringstream lines(table);
  std::string line, header, all, one;
  while (std::getline(lines, line)) {
    if (line.find("p90 s") != std::string::npos) header = line;
    if (line.find("all-solved") != std::string::npos) all = line;
    if (line.find("one-timeout") != std::string::npos) one = line;
  }
  auto cells = [](const std::string& l) {
    std::istringstream in(l);
    std::vector<std::string> v;
    for (std::string w; in >> w;) v.push_back(w);
    return v;
  };
  ASSERT_FALSE(header.empty()) << table;
  for (const char* column : {"max s", "raw len", "length"}) EXPECT_NE(header.find(column), std::string::npos) << table;
  // planner, solved, "[low,", "high]", median, q1, q3, p90, max, raw len, length, failures
  const auto a = cells(all), b = cells(one);
  ASSERT_EQ(a.size(), 12u) << all;
  EXPECT_EQ(a[1], "10/10");
  EXPECT_EQ(a[4], "5.5");
  EXPECT_EQ(a[7], "9.1");
  EXPECT_EQ(a[8], "10");
  EXPECT_EQ(a[9], "14.5");
  EXPECT_EQ(a[10], "9.5");
  ASSERT_EQ(b.size(), 13u) << one;  // failures: "timeout 1"
  EXPECT_EQ(b[1], "9/10");
  EXPECT_EQ(b[8], "-");   // the timeout is the maximum
  EXPECT_EQ(b[9], "14");  // the timeout's lengths are not counted: 10 .. 18
  EXPECT_EQ(b[10], "9");
}

// "planner:tree:paper" runs the paper's search: no shortcutting, so both lengths agree.
TEST_F(BenchTest, PaperSpellingRunsWithoutShortcutting) {
  cli::BenchOptions o = smallBench(dir_);
  o.planners = {"fibration-rrt:scenario:paper", "fibration-rrt"};
  o.runs = 2;
  ASSERT_EQ(cli::runBench(o), 0);
  const auto rows = cli::readRuns((dir_ / "runs.csv").string());
  ASSERT_EQ(rows.size(), 4u);
  bool shortened = false;
  for (const auto& r : rows) {
    ASSERT_TRUE(r.solved()) << r.planner << ": " << r.message;
    if (r.planner == "fibration-rrt:scenario:paper") {
      EXPECT_EQ(r.raw_path_length, r.path_length);
      EXPECT_EQ(r.simplify_time_s, 0.0);
    } else {
      EXPECT_LE(r.path_length, r.raw_path_length);
      shortened = shortened || r.path_length < r.raw_path_length;
    }
  }
  EXPECT_TRUE(shortened) << "shortcutting shortened no path of the default mode";
}

TEST_F(BenchTest, ACrashingRunIsAFailureAndTheCampaignGoesOn) {
  cli::BenchOptions o = smallBench(dir_);
  o.planners = {"ompl-rrt"};
  o.runs = 3;
  o.before_run = [](const cli::BenchRun& run) {
    if (run.run == 1) std::abort();  // in the run's child process
  };
  ASSERT_EQ(cli::runBench(o), 0);
  const auto rows = cli::readRuns((dir_ / "runs.csv").string());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].solved()) << rows[0].message;
  EXPECT_FALSE(rows[1].solved());
  EXPECT_EQ(rows[1].outcome, "crash");
  EXPECT_NE(rows[1].message.find("signal"), std::string::npos) << rows[1].message;
  EXPECT_TRUE(rows[2].solved()) << "the run after the crash still ran: " << rows[2].message;
  EXPECT_NE(readFile(dir_ / "summary.txt").find("crash 1"), std::string::npos);
}

TEST_F(BenchTest, AnExceptionInARunIsAFailure) {
  cli::BenchOptions o = smallBench(dir_);
  o.planners = {"rrt"};
  o.runs = 2;
  o.before_run = [](const cli::BenchRun& run) {
    if (run.run == 0) throw std::runtime_error("injected");
  };
  ASSERT_EQ(cli::runBench(o), 0);
  const auto rows = cli::readRuns((dir_ / "runs.csv").string());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].outcome, "exception");
  EXPECT_EQ(rows[0].message, "injected");
  EXPECT_TRUE(rows[1].solved());
}

const fs::path kTinyCampaign = fs::path(FIBTREE_SOURCE_DIR) / "tests/data/campaigns/tiny.yaml";

TEST(BenchCampaign, ReadsTheProjectsTinyCampaign) {
  const cli::Campaign c = cli::readCampaign(kTinyCampaign.string());
  EXPECT_EQ(c.name, "Tiny");
  ASSERT_EQ(c.entries.size(), 2u);
  EXPECT_EQ(c.entries[0].key, "Scenario1");
  EXPECT_EQ(c.entries[0].runs, 3);
  EXPECT_DOUBLE_EQ(c.entries[0].time_limit_s, 20.0);
  ASSERT_EQ(c.entries[0].planners.size(), 3u);
  EXPECT_EQ(c.entries[0].planners[0].fibtree, "ompl-rrt");
  EXPECT_EQ(c.entries[0].planners[1].fibtree, "ompl-est");
  EXPECT_EQ(c.entries[0].planners[2].fibtree, "fibration-rrt");
  EXPECT_EQ(c.entries[1].planners[0].fibtree, "drrt:0.3");
  EXPECT_TRUE(fs::exists(c.entries[0].scenario_file));
}

// The task-space campaign of docs/BENCHMARKS.md: the paper's set 03 (limits, runs, planners) on
// the built-in scenarios, found from the campaign's folder without --data-dir.
TEST(BenchCampaign, ReadsTheTaskSpaceCampaignOnTheBuiltInScenarios) {
  const cli::Campaign c = cli::readCampaign((fs::path(FIBTREE_SOURCE_DIR) / "perf/campaigns/taskspace.yaml").string());
  ASSERT_EQ(c.entries.size(), 4u);
  const char* stems[] = {"vertical-maze", "fixed-on-wall", "mobile-manipulators", "path-velocity-decomposition"};
  const double limits[] = {720, 7200, 1800, 1800};
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(stems[i]);
    EXPECT_EQ(fs::path(c.entries[i].scenario_file).stem().string(), stems[i]);
    EXPECT_TRUE(fs::exists(c.entries[i].scenario_file));
    EXPECT_EQ(c.entries[i].runs, 10);
    EXPECT_DOUBLE_EQ(c.entries[i].time_limit_s, limits[i]);
    ASSERT_EQ(c.entries[i].planners.size(), 2u);
    EXPECT_EQ(c.entries[i].planners[0].fibtree, "fibration-rrt");
    EXPECT_EQ(c.entries[i].planners[1].fibtree, "task-rrt");
  }
}

TEST(BenchCampaign, MapsEveryPlannerNameOfTheAuthors) {
  EXPECT_EQ(cli::fibtreePlannerFor("LBTRRT"), "ompl-lbtrrt");
  EXPECT_EQ(cli::fibtreePlannerFor("FMT"), "ompl-fmt");
  EXPECT_EQ(cli::fibtreePlannerFor("QRRT"), "ompl-qrrt");
  EXPECT_EQ(cli::fibtreePlannerFor("FibrationRrt-Decomposition"), "fibration-rrt");
  EXPECT_EQ(cli::fibtreePlannerFor("FibrationRrt-Prioritization"), "fibration-rrt");
  EXPECT_EQ(cli::fibtreePlannerFor("DiscreteRRT-50"), "drrt:50");
  EXPECT_EQ(cli::fibtreePlannerFor("DiscreteRRT"), "drrt:1");
  EXPECT_THROW(cli::fibtreePlannerFor("DiscreteRRT-x"), std::invalid_argument);
  EXPECT_THROW(cli::fibtreePlannerFor("PRM"), std::invalid_argument);
  EXPECT_EQ(cli::fibtreePlannerFor("RRTtask"), "task-rrt");
}

TEST_F(BenchTest, CampaignBadInputNamesTheFileAndField) {
  auto write = [&](const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  };
  const std::string unknown = write("unknown.yaml", "name: X\nscenarios:\n  S1: {name: A, filename: " +
                                                        (fs::path(FIBTREE_SOURCE_DIR) / "scenarios/data/disks-in-crossing.yaml").string() +
                                                        ", run_count: 1, timeout: 1, planners: [RRT, Nope]}\n");
  try {
    cli::readCampaign(unknown);
    ADD_FAILURE() << "unknown planner accepted";
  } catch (const scenarios::ScenarioError& e) {
    EXPECT_EQ(e.file(), unknown);
    EXPECT_EQ(e.field(), "scenarios.S1.planners[1]");
  }
  const std::string missing =
      write("missing.yaml", "name: X\nscenarios:\n  S1: {name: A, filename: nowhere/none.yaml, planners: [RRT]}\n");
  try {
    cli::readCampaign(missing);
    ADD_FAILURE() << "missing scenario accepted";
  } catch (const scenarios::ScenarioError& e) {
    EXPECT_EQ(e.field(), "scenarios.S1.filename");
  }
  cli::BenchOptions o = smallBench(dir_);
  o.scenarios.clear();
  o.campaigns = {kTinyCampaign.string()};
  o.time_scale = 0.0;
  EXPECT_EQ(cli::runBench(o), 2);
  cli::BenchOptions shard;
  std::string error;
  EXPECT_FALSE(cli::parseShard("3/2", shard, error));
  EXPECT_FALSE(cli::parseShard("0/0", shard, error));
  EXPECT_FALSE(cli::parseShard("1/", shard, error));
  EXPECT_FALSE(cli::parseShard("2/4x", shard, error));
  EXPECT_TRUE(cli::parseShard("2/4", shard, error));
  EXPECT_EQ(shard.shard_index, 2);
  EXPECT_EQ(shard.shard_count, 4);
}

TEST_F(BenchTest, ADrrtOnATreeThatIsNotADecompositionIsBadInput) {
  cli::BenchOptions o = smallBench(dir_);
  o.scenarios = {"multi-disks-prioritization"};  // its own tree is a chain: no roadmaps to combine
  o.planners = {"ompl-rrt", "drrt"};
  o.time_limit_s = 1.0;
  EXPECT_EQ(cli::runBench(o), 2);
  EXPECT_FALSE(fs::exists(dir_ / "runs.csv")) << "nothing runs before bad input is found";
}

TEST_F(BenchTest, ShardsPartitionTheRunsAndMergeToTheUnshardedTable) {
  auto options = [&](const fs::path& out) {
    cli::BenchOptions o = smallBench(out);
    o.scenarios.clear();
    o.campaigns = {kTinyCampaign.string()};
    o.time_scale = 0.5;
    return o;
  };
  ASSERT_EQ(cli::runBench(options(dir_ / "whole")), 0);
  const auto whole = cli::readRuns((dir_ / "whole" / "runs.csv").string());
  ASSERT_EQ(whole.size(), 3u * 3u + 2u);  // 3 planners x 3 runs, then dRRT x 2
  // A round is one entry's run k of every planner; rounds are numbered in the order the list has them.
  std::vector<std::size_t> roundOf;
  for (std::size_t j = 0; j < whole.size(); ++j) {
    const bool sameRound = j > 0 && whole[j].run == whole[j - 1].run && whole[j].scenario == whole[j - 1].scenario;
    roundOf.push_back(j == 0 ? 0 : roundOf.back() + (sameRound ? 0 : 1));
  }
  ASSERT_EQ(roundOf.back(), 3u + 2u - 1u);
  std::vector<std::string> shards;
  std::vector<bool> seen(whole.size(), false);
  for (int i = 1; i <= 3; ++i) {
    cli::BenchOptions o = options(dir_ / ("shard" + std::to_string(i)));
    o.shard_index = i;
    o.shard_count = 3;
    ASSERT_EQ(cli::runBench(o), 0);
    shards.push_back(o.out_dir);
    std::set<std::string> planners;
    for (const auto& r : cli::readRuns(o.out_dir + "/runs.csv")) {
      planners.insert(r.planner);
      ASSERT_LT(r.job, whole.size());
      EXPECT_FALSE(seen[r.job]) << "run " << r.job << " in two shards";
      seen[r.job] = true;
      EXPECT_EQ(static_cast<int>(roundOf.at(r.job) % 3), i - 1) << "shards are dealt whole rounds";
      EXPECT_EQ(r.seed, whole[r.job].seed);
      EXPECT_EQ(r.planner, whole[r.job].planner);
      EXPECT_EQ(r.run, whole[r.job].run);
    }
    // Shard 1 holds round 0 (the three planners) and round 3 (dRRT's first run): every planner.
    if (i == 1) {
      EXPECT_EQ(planners.size(), 4u);
    }
  }
  for (std::size_t j = 0; j < seen.size(); ++j) EXPECT_TRUE(seen[j]) << "run " << j << " in no shard";

  cli::GraphOptions g;
  g.inputs = shards;
  g.out_dir = (dir_ / "merged").string();
  ASSERT_EQ(cli::runGraph(g), 0);
  const auto merged = cli::readRuns((dir_ / "merged" / "runs.csv").string());
  ASSERT_EQ(merged.size(), whole.size());
  // These planners solve this scenario in every run well inside the limit, so the counts (and the
  // table's solved and interval columns) cannot depend on timing.
  for (std::size_t j = 0; j < whole.size(); ++j) EXPECT_EQ(merged[j].solved(), whole[j].solved()) << "run " << j;
  // With the times set aside, the merged table is the unsharded one, character for character.
  // dRRT's roadmaps grow for a wall-clock time (0.15 s here), so its path lengths depend on
  // timing as its times do: they are set aside with them. Every other planner here is seeded and
  // attempt-bounded, so its lengths must match to the digit.
  auto untimed = [](std::vector<cli::RunRow> rows) {
    for (auto& r : rows) {
      r.time_s = 0.0;
      if (r.planner.rfind("drrt", 0) == 0 || r.planner.find("-> drrt") != std::string::npos)
        r.path_length = r.raw_path_length = 0.0;
    }
    return rows;
  };
  EXPECT_EQ(cli::summaryTable(untimed(merged)), cli::summaryTable(untimed(whole)));
  EXPECT_TRUE(fs::exists(dir_ / "merged" / "Tiny___Crossing-success.svg"));

  // The same shard twice is refused.
  g.inputs = {shards[0], shards[0]};
  EXPECT_EQ(cli::runGraph(g), 2);
}

TEST_F(BenchTest, RunsReplacesTheCampaignsRunCounts) {
  cli::BenchOptions o = smallBench(dir_ / "out");
  o.scenarios.clear();
  o.campaigns = {kTinyCampaign.string()};
  o.time_scale = 0.25;
  o.campaign_runs = 1;  // the file says 3 and 2
  ASSERT_EQ(cli::runBench(o), 0);
  const auto rows = cli::readRuns((dir_ / "out" / "runs.csv").string());
  ASSERT_EQ(rows.size(), 3u + 1u);  // 3 planners x 1 run, then dRRT x 1
  for (const auto& r : rows) EXPECT_EQ(r.run, 0);
  EXPECT_NE(readFile(dir_ / "out" / "summary.txt").find("1 runs per planner"), std::string::npos);
}

TEST(BenchCampaign, ReadsEveryBenchmarkFileOfTheAuthors) {
  // FIBTREE_REFERENCE_DIR in the environment points at the data where ../shared is not beside the sources.
  const char* env = std::getenv("FIBTREE_REFERENCE_DIR");
  const fs::path root = fs::path(env ? env : FIBTREE_REFERENCE_DIR) / "benchmarks";
  if (!fs::exists(root)) GTEST_SKIP() << "the authors' data is not at " << root << " (../shared absent)";
  int files = 0, entries = 0, task_space = 0;
  for (const auto& f : fs::recursive_directory_iterator(root)) {
    if (f.path().extension() != ".yaml") continue;
    ++files;
    const cli::Campaign c = cli::readCampaign(f.path().string());
    for (const auto& e : c.entries) {
      ++entries;
      EXPECT_TRUE(fs::exists(e.scenario_file)) << f.path() << " " << e.key;
      EXPECT_EQ(e.runs, 10) << f.path();
      EXPECT_GE(e.time_limit_s, 180.0) << f.path();
      for (const auto& planner : e.planners) task_space += planner.fibtree == "task-rrt";
    }
  }
  EXPECT_EQ(files, 32);
  EXPECT_EQ(task_space, 4);  // set 03: FibrationRrt and RRTtask on each of its four scenarios
  EXPECT_EQ(entries, 4 + 8 * 3 + 8 + 8 + 4);  // 00: one entry each; 01, 02: three; decomposition, prioritization: one; 03: one
}
