#pragma once
// SVG pictures of scenes seen from one side (above by default): obstacle outlines, robots posed by
// forward kinematics at start and goal, paths of their bases and end effectors.
#include <string>
#include <string_view>
#include <vector>

#include "fibtree/engine/planner.hpp"

namespace fibtree::cli {

/// The side a scene picture is seen from (an orthographic view along that axis, z up in side
/// views). Auto: from above when some robot's base moves; for fixed-base arms, along the axis on
/// which their end effectors move least (a wall task is seen face on), from the arms' side.
enum class ViewFrom { Auto, PlusZ, MinusZ, PlusX, MinusX, PlusY, MinusY };

/// "auto", "+z", "-z", "+x", "-x", "+y", "-y" (a missing sign means +); throws
/// std::invalid_argument naming `--from` otherwise.
ViewFrom parseViewFrom(std::string_view text);

/// Writes the scene of `problem` seen from `from` with `result`'s path (if any) to `path`.
/// Throws std::runtime_error when the file cannot be written.
/// With `robots_at`, the robots are also drawn, solid, at that root state, and `caption` is added
/// to the subtitle (the frames of `fibtree render`); moving obstacles are then drawn at that
/// state's time, otherwise at the start and end of their motion.
void writeSceneSvg(const engine::Problem& problem, const engine::Result& result, const std::string& path,
                   const std::vector<double>* robots_at = nullptr, const std::string& caption = "",
                   ViewFrom from = ViewFrom::Auto);

/// Writes `frames` pictures DIR/frame_000.svg ... of the robots along `result`'s path, evenly
/// spaced in path length (the space's metric), so a reader can watch the robots pass each
/// other; moving obstacles are drawn where they are at each frame's time. Returns the files
/// written. Throws std::runtime_error when a file cannot be written.
std::vector<std::string> writeRenderFrames(const engine::Problem& problem, const engine::Result& result,
                                           const std::string& dir, int frames, ViewFrom from = ViewFrom::Auto);

}  // namespace fibtree::cli
