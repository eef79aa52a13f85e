// `fibtree bench` and the SVG writers, driven through the CLI library on the fastest built-in
// scenario: the files appear, have the documented shape, and bad input is refused.
#include <gtest/gtest.h>

#include <regex>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bench.hpp"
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
            "scenario,planner,threads,run,seed,solved,status,time_s,iterations,vertices,collision_checks,path_length,"
            "iterations_per_s,raw_path_length,simplify_time_s");
  int rows = 0;
  while (std::getline(in, line))
    if (!line.empty()) {
      ++rows;
      EXPECT_EQ(line.rfind("disks-in-crossing,", 0), 0u) << line;
      EXPECT_EQ(count(line, ","), 14u) << line;
    }
  EXPECT_EQ(rows, 6);

  const std::string text = readFile(log);
  EXPECT_EQ(text.rfind("OMPL version", 0), 0u);
  EXPECT_NE(text.find("\n2 planners\n"), std::string::npos);
  EXPECT_NE(text.find("\n3 runs per planner\n"), std::string::npos);
  EXPECT_EQ(count(text, "\n3 runs\n"), 2u);  // one block per planner
  EXPECT_NE(text.find("\ngeometric_fibration-rrt\n"), std::string::npos);
  EXPECT_NE(text.find("\ngeometric_rrt\n"), std::string::npos);
  EXPECT_NE(text.find("\n1 enum type\nstatus|"), std::string::npos);

  EXPECT_TRUE(looksLikeSvg(readFile(svg)));
  EXPECT_EQ(count(readFile(svg), "<path "), 2u);  // one step curve per planner
}

TEST_F(BenchTest, ViewWritesAPagePerPlannerForItsBestRun) {
  cli::BenchOptions o = smallBench(dir_);
  o.view = true;
  ASSERT_EQ(cli::runBench(o), 0);
  // The best run: solved with the shortest path; its length is in runs.csv as well.
  const std::string csv = readFile(dir_ / "runs.csv");
  for (const std::string planner : {"fibration-rrt", "rrt"}) {
    const fs::path page = dir_ / ("disks-in-crossing-" + planner + "-view.html");
    ASSERT_TRUE(fs::exists(page)) << page;
    const std::string html = readFile(page);
    EXPECT_NE(html.find("\"planner\":\"" + planner + "\""), std::string::npos);
    EXPECT_NE(html.find("\"scenario\":\"DisksInCrossing\""), std::string::npos);
    double shortest = 1e300;
    std::istringstream rows(csv);
    std::string row;
    while (std::getline(rows, row)) {
      std::vector<std::string> cells;
      std::stringstream cs(row);
      for (std::string cell; std::getline(cs, cell, ',');) cells.push_back(cell);
      if (cells.size() > 11 && cells[1] == planner && cells[5] == "1") shortest = std::min(shortest, std::stod(cells[11]));
    }
    ASSERT_LT(shortest, 1e300) << "no solved run of " << planner;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(html, m, std::regex("\"path_length\":([0-9.eE+-]+)")));
    EXPECT_NEAR(std::stod(m[1].str()), shortest, 1e-6 * shortest) << planner;
  }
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
