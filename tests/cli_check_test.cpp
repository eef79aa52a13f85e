// `fibtree check` re-validates hand-made and planner paths from scratch: exit 0 valid, 1 invalid
// (naming the first failing segment and configuration), 2 bad input. And `fibtree solve
// --time-limit` is a budget for the whole call, loading and result files included.
#include <gtest/gtest.h>

#include <sched.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "fixtures.hpp"

namespace {

namespace fs = std::filesystem;
using fibtree::testing::CliRun;
using fibtree::testing::runCli;

const std::string kScenario = fibtree::testing::kTwoDiskProbe;

class Check : public ::testing::Test {
 protected:
  fs::path dir() const {
    const fs::path d = fs::temp_directory_path() / ("fibtree-check-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }
  std::string file(const std::string& suffix, const std::string& text) const {
    const fs::path f = dir() / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + suffix);
    std::ofstream(f) << text;
    return f.string();
  }
  std::string scenario() const { return file(".yaml", kScenario); }
  std::string result(const std::string& path_json) const { return file(".json", R"({"path": )" + path_json + "}"); }

  // The numbers after "configuration:" in the output.
  static std::vector<double> reportedConfiguration(const std::string& output) {
    std::vector<double> values;
    const auto at = output.find("configuration:");
    if (at == std::string::npos) return values;
    std::istringstream line(output.substr(at + 14, output.find('\n', at) - at - 14));
    for (double v; line >> v;) values.push_back(v);
    return values;
  }
};

TEST_F(Check, RejectsAPathThatClipsTheObstacle) {
  // Segment 1 drives A straight through the box: its first bad pose touches the box's west face.
  const CliRun run = runCli("check " + scenario() + " " +
                            result("[[-3,-3,3,3], [-3,0,3,3], [3,0,3,3], [3,-3,3,3], [3,-3,-3,3]]"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("invalid: segment 1"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("Wall"), std::string::npos) << run.output;
  const auto q = reportedConfiguration(run.output);
  ASSERT_EQ(q.size(), 4u) << run.output;
  EXPECT_NEAR(q[0], -1.0, 0.01);  // disk centre one radius west of the face at x = -0.5
  EXPECT_NEAR(q[1], 0.0, 1e-9);
}

TEST_F(Check, RejectsAPathThatLeavesTheBounds) {
  // Segment 0 takes A's y from -3 to -6 (bounds [-5, 5]); the waypoint after it is out as well.
  const CliRun run = runCli("check " + scenario() + " " + result("[[-3,-3,3,3], [-3,-6,3,3], [3,-3,-3,3]]"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("invalid: segment 0"), std::string::npos) << run.output;
  const auto q = reportedConfiguration(run.output);
  ASSERT_EQ(q.size(), 4u) << run.output;
  EXPECT_LT(q[1], -5.0);
  EXPECT_GT(q[1], -5.01);  // the first state past the bound, at the check resolution
}

TEST_F(Check, RejectsAPathThatMissesTheGoal) {
  const CliRun run = runCli("check " + scenario() + " " + result("[[-3,-3,3,3], [3,-3,-3,2]]"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("from the goal"), std::string::npos) << run.output;
  const auto q = reportedConfiguration(run.output);
  EXPECT_EQ(q, (std::vector<double>{3, -3, -3, 2})) << run.output;
}

TEST_F(Check, RejectsAPathThatDoesNotStartAtTheStart) {
  const CliRun run = runCli("check " + scenario() + " " + result("[[-3,-2,3,3], [3,-3,-3,3]]"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("does not start at the start"), std::string::npos) << run.output;
}

TEST_F(Check, AConfigurationOfTheWrongDimensionIsBadInput) {
  const CliRun run = runCli("check " + scenario() + " " + result("[[-3,-3,3,3], [0,0,3], [3,-3,-3,3]]"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("path[1]"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("has 3 values"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("4 DoF"), std::string::npos) << run.output;
}

TEST_F(Check, ANonNumericConfigurationIsBadInput) {
  const CliRun run = runCli("check " + scenario() + " " + result(R"([[-3,-3,3,3], [0,"x",3,3]])"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("path[1]"), std::string::npos) << run.output;
}

TEST_F(Check, AcceptsAHandMadeDetour) {
  // A goes round the box's south side while B waits, then B crosses the top: valid.
  const CliRun run = runCli("check " + scenario() + " " + result("[[-3,-3,3,3], [3,-3,3,3], [3,-3,-3,3]]"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("valid: 3 states"), std::string::npos) << run.output;
}

TEST_F(Check, AcceptsPlannerPaths) {
  const std::string yaml = scenario();
  for (const char* how : {"--seed 1", "--seed 2 --threads 2 --tree decomposition", "--seed 3 --planner rrt",
                          "--seed 4 --planner ompl-rrt"}) {
    SCOPED_TRACE(how);
    const std::string out = (dir() / "planner.json").string();
    const CliRun solved = runCli("solve " + yaml + " " + how + " --time-limit 30 --quiet --output " + out);
    ASSERT_EQ(solved.exit_code, 0) << solved.output;
    const CliRun run = runCli("check " + yaml + " " + out);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("valid:"), std::string::npos) << run.output;
  }
}

TEST_F(Check, SolveUsesEveryAvailableCoreUnlessToldOtherwise) {
  cpu_set_t mask;
  ASSERT_EQ(sched_getaffinity(0, sizeof(mask), &mask), 0);
  const std::string yaml = scenario(), out = (dir() / "threads.json").string();
  for (const auto& [how, threads] : {std::pair<std::string, int>{"", CPU_COUNT(&mask)}, {"--threads 1", 1}}) {
    const CliRun solved = runCli("solve " + yaml + " " + how + " --seed 1 --time-limit 30 --quiet --output " + out);
    ASSERT_EQ(solved.exit_code, 0) << solved.output;
    std::ifstream in(out);
    EXPECT_EQ(nlohmann::json::parse(in).at("threads").get<int>(), threads) << how;
  }
}

TEST_F(Check, RejectsTheApproximatePathOfATimeout) {
  // A timeout's path is honest about what it is: `check` says it does not reach the goal.
  const std::string yaml = file(".yaml", fibtree::testing::kWalledInPair);
  const std::string out = (dir() / "timeout.json").string();
  // 2 s: the budget counts from exec, which a busy machine can stretch to a few hundred ms.
  const CliRun solved = runCli("solve " + yaml + " --time-limit 2 --seed 1 --quiet --output " + out);
  ASSERT_EQ(solved.exit_code, 1) << solved.output;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_FALSE(j["solved"].get<bool>());
  ASSERT_EQ(j["status"], "approximate") << j.dump();
  const CliRun run = runCli("check " + yaml + " " + out);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("from the goal"), std::string::npos) << run.output;
}

// ---- the time limit covers the whole call ------------------------------------------------------

TEST(CliTimeLimit, CoversLoadingSolvingAndTheResultFiles) {
  const fs::path d = fs::temp_directory_path() / ("fibtree-budget-" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string yaml = (d / "walled.yaml").string();
  std::ofstream(yaml) << fibtree::testing::kWalledInPair;
  constexpr double kLimit = 0.5;
  for (const char* how : {"--threads 1", "--threads 2 --tree decomposition", "--planner rrt"}) {
    SCOPED_TRACE(how);
    const CliRun run = runCli("solve " + yaml + " " + how + " --time-limit 0.5 --quiet --output " +
                              (d / "r.json").string() + " --svg " + (d / "r.svg").string());
    EXPECT_EQ(run.exit_code, 1) << run.output;
    // The process as a whole, exec and exit included; generous for sanitizers and busy machines.
    EXPECT_LT(run.wall_s, kLimit + 1.0) << run.output;
    std::printf("[ budget   ] %s: whole call %.3f s for --time-limit %.1f\n", how, run.wall_s, kLimit);
    std::ifstream in(d / "r.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_LE(j["time_s"].get<double>(), kLimit);
    EXPECT_TRUE(fs::file_size(d / "r.svg") > 0);
  }
}

}  // namespace
