#pragma once
// Internal: URDF collision geometry (urdfdom) and meshes (assimp) into collision shapes.
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

#include "fibtree/collision/world.hpp"
#include "fibtree/scenarios/urdf.hpp"

namespace fibtree::scenarios::detail {

using ImportError = UrdfError;

struct PlacedShape {
  std::string link;
  collision::Shape shape;
  Eigen::Isometry3d pose;  ///< in the URDF's root frame, joints at zero
};

/// Scenario, URDF and other text files are read whole, so they must be regular files (not a FIFO
/// or a device that never ends) of at most this size.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;
/// The file's contents; throws ImportError naming the file when it is missing, not a regular
/// file, or larger than kMaxTextFileBytes.
std::string readTextFile(const std::string& path);

/// Every collision element of every link, placed with the joints at their zero positions.
/// Mesh file names resolve against the URDF's folder ("package://" prefixes are dropped).
std::vector<PlacedShape> importUrdfCollision(const std::string& urdf_path);

}  // namespace fibtree::scenarios::detail
