#pragma once
// `fibtree view`: one self-contained HTML page that plays a result in 3-D (three.js inlined).
// The geometry is fibtree's own: obstacles and robot links triangulated from the collision
// shapes the checker tests, posed by the robots' forward kinematics along the path.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fibtree/engine/problem.hpp"

namespace fibtree::cli {

struct ViewOptions {
  int frames = 240;             ///< poses evenly spaced by path length (the space's metric)
  bool search_trees = false;    ///< draw the result's search trees (needs them in the result)
  std::size_t max_bytes = std::size_t{20} << 20;  ///< page size the search trees are thinned to fit
  std::string result_file;      ///< for messages and the page's caption
};

/// What a page shows besides the problem: the result file as `fibtree solve` writes it.
/// Throws InputError ("FILE: FIELD: message") when the result does not fit the problem (another
/// scenario, other robots, configurations of the wrong size) or lacks what the options need.
/// Triangles of one shape in its own frame, as a page draws them: closed and wound outwards for
/// primitives (cylinders 32 sides, spheres and capsule caps 12 x 24), a mesh's own triangles.
struct TriangleMesh {
  std::vector<float> positions;        ///< x, y, z per vertex
  std::vector<std::uint32_t> indices;  ///< three per triangle
};
TriangleMesh triangulate(const collision::Shape& shape);

/// What was written, for the CLI's summary line and tests.
struct ViewSummary {
  std::size_t bytes = 0;
  int frames = 0;
  int links = 0;
  int meshes = 0;           ///< distinct link and obstacle meshes stored
  std::size_t tree_vertices_shown = 0, tree_vertices_total = 0;
  bool capped = false;
};

/// Writes `out_file` through a temporary file in the same folder, so a page is never half-written.
ViewSummary writeViewPage(const engine::Problem& problem, const nlohmann::json& result, const ViewOptions& options,
                          const std::string& out_file);

}  // namespace fibtree::cli
