#pragma once
// Seeds for randomized tests: fixed by default, FIBTREE_TEST_SEED overrides; always printed.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace fibtree::testing {

inline std::uint64_t testSeed(std::uint64_t fallback = 12345) {
  const char* env = std::getenv("FIBTREE_TEST_SEED");
  const std::uint64_t seed = env ? std::strtoull(env, nullptr, 10) : fallback;
  ::testing::Test::RecordProperty("seed", std::to_string(seed));
  std::printf("[ seed     ] %llu (set FIBTREE_TEST_SEED to replay)\n", static_cast<unsigned long long>(seed));
  return seed;
}

}  // namespace fibtree::testing
