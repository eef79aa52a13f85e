#pragma once
// The scenario loader's contract under arbitrary text, shared by the libFuzzer target and the
// regression test: YAML text in, either a Problem that passes validate() or a ScenarioError out.
// Anything else escaping (another exception type, a crash, a sanitizer report) is a bug.
//
// Threading: a pure function of its input; no file writes. Data files named by the text resolve
// against a folder that does not exist, so only absolute paths are ever opened (and the loader
// reads regular files of bounded size only).
#include <string>

#include "fibtree/scenarios/loader.hpp"

namespace fibtree::fuzz {

enum class LoadOutcome { Loaded, Rejected };

/// `data_dir`: where named files resolve; the fuzzer keeps the default (nothing there), the seed
/// corpus test passes the catalogue so that its URDF robots and obstacles load.
inline LoadOutcome loadScenarioInput(const std::string& text, const std::string& data_dir = "/nonexistent/fibtree-fuzz-data") {
  scenarios::LoadOptions options;
  options.data_dir = data_dir;
  try {
    const engine::Problem problem = scenarios::loadText(text, "fuzz-input", options);
    problem.validate();  // a loaded problem must satisfy the engine's contracts (throws otherwise)
    return LoadOutcome::Loaded;
  } catch (const scenarios::ScenarioError&) {
    return LoadOutcome::Rejected;
  }
}

}  // namespace fibtree::fuzz
