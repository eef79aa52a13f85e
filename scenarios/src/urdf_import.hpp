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

/// Every collision element of every link, placed with the joints at their zero positions.
/// Mesh file names resolve against the URDF's folder ("package://" prefixes are dropped).
std::vector<PlacedShape> importUrdfCollision(const std::string& urdf_path);

}  // namespace fibtree::scenarios::detail
