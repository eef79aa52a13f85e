// libFuzzer target for the scenario loader (see scenario_input.hpp for the contract).
// Build and run: make fuzz FUZZ_SECONDS=60 (build-fuzz/, clang++-14, ASan + UBSan).
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenario_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Scenario files are a few kB; longer inputs only slow the search down.
  if (size > 64 * 1024) return -1;
  fibtree::fuzz::loadScenarioInput(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
