#pragma once
// Top-down SVG pictures of planar scenes: obstacle footprints, robots at start and goal, paths.
#include <string>
#include <vector>

#include "fibtree/engine/planner.hpp"

namespace fibtree::cli {

/// Writes the scene of `problem` seen from above with `result`'s path (if any) to `path`.
/// Throws std::runtime_error when the file cannot be written.
/// With `robots_at`, the robots are also drawn, solid, at that root state, and `caption` is added
/// to the subtitle (the frames of `fibtree render`).
void writeSceneSvg(const engine::Problem& problem, const engine::Result& result, const std::string& path,
                   const std::vector<double>* robots_at = nullptr, const std::string& caption = "");

/// Writes `frames` pictures DIR/frame_000.svg ... of the robots along `result`'s path, evenly
/// spaced in path length (the space's metric), so a reader can watch the robots pass each
/// other. Returns the files written. Throws std::runtime_error when a file cannot be written.
std::vector<std::string> writeRenderFrames(const engine::Problem& problem, const engine::Result& result,
                                           const std::string& dir, int frames);

}  // namespace fibtree::cli
