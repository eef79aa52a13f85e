// DisksInMaze: our box maze must cover the original triangle mesh wherever the mesh meets the disks'
// slab, so that any path valid against our boxes is valid against the original. Needs the reference
// data (objects/maze.stl); skipped when it is absent. Also: the four disk scenarios load and their
// start and goal states are valid.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fibtree/scenarios/loader.hpp"

namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

// The disks are cylinders of height 0.3 centred at z = 0.
constexpr double kSlabLo = -0.15;
constexpr double kSlabHi = 0.15;

std::string scenarioPath(const std::string& stem) {
  return std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/" + stem + ".yaml";
}

// A small STL reader. Binary STL: 80-byte header, uint32 count, then 50 bytes per triangle (normal,
// three vertices, attribute word). A file whose size does not fit that layout is read as ASCII STL
// ("vertex x y z" lines, three per facet); the reference maze.stl is in fact ASCII.
std::vector<Triangle> readStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Triangle> triangles;
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, sizeof(count));
  if (bytes.size() >= 84 && bytes.size() == 84 + 50ull * count) {
    for (std::uint32_t t = 0; t < count; ++t) {
      const char* facet = bytes.data() + 84 + 50ull * t + 12;  // skip the normal
      Triangle tri;
      for (int v = 0; v < 3; ++v) {
        float xyz[3];
        std::memcpy(xyz, facet + 12 * v, sizeof(xyz));
        tri[v] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      }
      triangles.push_back(tri);
    }
    return triangles;
  }
  std::istringstream text(bytes);
  std::string word;
  std::vector<Eigen::Vector3d> vertices;
  while (text >> word) {
    if (word != "vertex") continue;
    Eigen::Vector3d v;
    text >> v.x() >> v.y() >> v.z();
    vertices.push_back(v);
  }
  for (std::size_t i = 0; i + 2 < vertices.size(); i += 3) triangles.push_back({vertices[i], vertices[i + 1], vertices[i + 2]});
  return triangles;
}

// World pose of the maze mesh: the URDF (objects/maze_horizontal.urdf) scales it by 4 and places it
// with rpy (1.57, 0, 0) (fixed-axis roll-pitch-yaw, R = Rz * Ry * Rx) and xyz (0, 0, -1.5); the
// scenario then translates the URDF root to (0.55, 0.1, 0.85).
Eigen::Vector3d toWorld(const Eigen::Vector3d& v) {
  const double roll = 1.57, pitch = 0.0, yaw = 0.0;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return Eigen::Vector3d(0.55, 0.1, 0.85) + Eigen::Vector3d(0.0, 0.0, -1.5) + r * (4.0 * v);
}

// Points on the triangle in the slab: a barycentric grid with n steps per edge, plus the corners of
// the triangle clipped to the slab and points along the clipped outline (where a cover is tightest).
void slabSamples(const Triangle& t, int n, std::vector<Eigen::Vector3d>& out) {
  const auto inSlab = [](const Eigen::Vector3d& p) { return p.z() >= kSlabLo && p.z() <= kSlabHi; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double a = double(i) / n, b = double(j) / n;
      const Eigen::Vector3d p = (1.0 - a - b) * t[0] + a * t[1] + b * t[2];
      if (inSlab(p)) out.push_back(p);
    }
  // Clip the triangle against z >= lo and z <= hi (Sutherland-Hodgman, one plane at a time).
  std::vector<Eigen::Vector3d> poly(t.begin(), t.end());
  for (const auto& [level, keep_above] : {std::pair{kSlabLo, true}, std::pair{kSlabHi, false}}) {
    std::vector<Eigen::Vector3d> next;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector3d& a = poly[k];
      const Eigen::Vector3d& b = poly[(k + 1) % poly.size()];
      const bool a_in = keep_above ? a.z() >= level : a.z() <= level;
      const bool b_in = keep_above ? b.z() >= level : b.z() <= level;
      if (a_in) next.push_back(a);
      if (a_in != b_in) {
        Eigen::Vector3d cut = a + (level - a.z()) / (b.z() - a.z()) * (b - a);
        cut.z() = level;  // exactly on the slab face
        next.push_back(cut);
      }
    }
    poly = std::move(next);
  }
  for (std::size_t k = 0; k < poly.size(); ++k)
    for (int s = 0; s < n; ++s) out.push_back(poly[k] + (double(s) / n) * (poly[(k + 1) % poly.size()] - poly[k]));
}

TEST(MazeCoverage, BoxesCoverTheReferenceMeshInTheDiskSlab) {
  const std::string stl = std::string(FIBTREE_REFERENCE_DIR) + "/objects/maze.stl";
  if (!std::filesystem::is_regular_file(stl))
    GTEST_SKIP() << "reference data is absent (no " << stl << "); cannot compare the box maze with the mesh";

  const std::vector<Triangle> mesh = readStl(stl);
  ASSERT_EQ(mesh.size(), 418u) << "unexpected triangle count in " << stl;

  const fibtree::engine::Problem problem = fibtree::scenarios::loadFile(scenarioPath("disks-in-maze"));
  std::vector<const fibtree::collision::Obstacle*> boxes;
  for (const auto& o : problem.world->obstacles())
    if (o.shape.type == fibtree::collision::Shape::Type::Box) boxes.push_back(&o);
  ASSERT_FALSE(boxes.empty());
  EXPECT_LE(boxes.size(), 100u) << "the maze should stay a small set of boxes";

  // Sanity of the transform: the mesh's world bounds as documented (x [-12.04, 13.08], z [-0.73, 3.81]).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  std::vector<Eigen::Vector3d> samples;
  for (const Triangle& local : mesh) {
    Triangle t;
    for (int v = 0; v < 3; ++v) {
      t[v] = toWorld(local[v]);
      lo = lo.cwiseMin(t[v]);
      hi = hi.cwiseMax(t[v]);
    }
    slabSamples(t, 30, samples);
  }
  EXPECT_NEAR(lo.x(), -12.04, 0.01);
  EXPECT_NEAR(hi.x(), 13.08, 0.01);
  EXPECT_NEAR(lo.z(), -0.73, 0.01);
  EXPECT_NEAR(hi.z(), 3.81, 0.01);
  ASSERT_GT(samples.size(), 5000u) << "too few mesh points in the slab: is the transform right?";

  std::size_t uncovered = 0;
  std::ostringstream examples;
  for (const Eigen::Vector3d& p : samples) {
    const bool covered = std::any_of(boxes.begin(), boxes.end(), [&](const fibtree::collision::Obstacle* b) {
      return p.x() >= b->aabb_lo.x() && p.x() <= b->aabb_hi.x() && p.y() >= b->aabb_lo.y() &&
             p.y() <= b->aabb_hi.y() && p.z() >= b->aabb_lo.z() && p.z() <= b->aabb_hi.z();
    });
    if (!covered && uncovered++ < 10) examples << " (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  }
  EXPECT_EQ(uncovered, 0u) << "of " << samples.size() << " mesh points in the slab, " << uncovered
                           << " lie in no box, e.g." << examples.str();
}

TEST(DiskScenarios, LoadWithValidStartAndGoal) {
  const std::vector<std::pair<std::string, int>> files = {
      {"disks-in-crossing", 4}, {"disks-on-square", 6}, {"disks-in-tee", 4}, {"disks-in-maze", 4}};
  for (const auto& [stem, dof] : files) {
    SCOPED_TRACE(stem);
    fibtree::engine::Problem problem;
    ASSERT_NO_THROW(problem = fibtree::scenarios::loadFile(scenarioPath(stem)));
    EXPECT_EQ(problem.space.dof(), dof);
    EXPECT_EQ(problem.goal_threshold, 0.0);  // all four have exact goals
    const auto checker = problem.makeChecker();
    EXPECT_EQ(checker->explainInvalid(problem.start.data()), "") << "start";
    EXPECT_EQ(checker->explainInvalid(problem.goal.data()), "") << "goal";
    EXPECT_NE(problem.planner_overrides.count(fibtree::engine::PlannerKind::Rrt), 0u) << "planner_settings.RRT";
    EXPECT_NE(problem.planner_overrides.count(fibtree::engine::PlannerKind::FibrationRrt), 0u) << "planner_settings.FibrationRrt";
  }
}

}  // namespace
