// Every input the scenario fuzzer (fuzz/) or a review found to break the loader's contract, saved in
// tests/data/fuzz-regressions/: each must now load into a valid Problem or throw ScenarioError.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario_input.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> regressionInputs() {
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(fs::path(FIBTREE_SOURCE_DIR) / "tests/data/fuzz-regressions"))
    if (f.is_regular_file()) files.push_back(f.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, EachInputLoadsOrIsRejectedWithAScenarioError) {
  const auto files = regressionInputs();
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    try {
      const auto outcome = fibtree::fuzz::loadScenarioInput(text.str());
      std::printf("[ input    ] %s: %s\n", file.filename().c_str(),
                  outcome == fibtree::fuzz::LoadOutcome::Loaded ? "loaded" : "rejected");
    } catch (const std::exception& e) {
      ADD_FAILURE() << file.filename() << ": " << typeid(e).name() << ": " << e.what();
    } catch (...) {
      ADD_FAILURE() << file.filename() << ": a non-standard exception";
    }
  }
}

// The catalogue (the fuzzer's seed corpus) goes through the same entry point and loads.
TEST(FuzzRegressions, TheSeedCorpusLoads) {
  for (const auto& f : fs::directory_iterator(fs::path(FIBTREE_SOURCE_DIR) / "scenarios/data")) {
    if (f.path().extension() != ".yaml") continue;
    std::ifstream in(f.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string data = (fs::path(FIBTREE_SOURCE_DIR) / "scenarios/data").string();
    EXPECT_EQ(fibtree::fuzz::loadScenarioInput(text.str(), data), fibtree::fuzz::LoadOutcome::Loaded) << f.path();
  }
}

}  // namespace
