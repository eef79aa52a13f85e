#pragma once
// Top-down SVG pictures of planar scenes: obstacle footprints, robots at start and goal, paths.
#include <string>

#include "fibtree/engine/planner.hpp"

namespace fibtree::cli {

/// Writes the scene of `problem` seen from above with `result`'s path (if any) to `path`.
/// Throws std::runtime_error when the file cannot be written.
void writeSceneSvg(const engine::Problem& problem, const engine::Result& result, const std::string& path);

}  // namespace fibtree::cli
