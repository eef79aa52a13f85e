#include "urdf_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <urdf_parser/urdf_parser.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>

namespace fibtree::scenarios::detail {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

void collectMesh(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
                 std::vector<Eigen::Vector3d>& vertices, std::vector<Eigen::Vector3i>& triangles) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no volume
      triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                             base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collectMesh(scene, node->mChildren[c], transform, scale, vertices, triangles);
}

}  // namespace

collision::Shape loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw ImportError(path + ": mesh file not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw ImportError(path + ": cannot read the mesh (" + std::string(importer.GetErrorString()) + ")");
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  collectMesh(scene, scene->mRootNode, aiMatrix4x4(), scale, vertices, triangles);
  if (triangles.empty()) throw ImportError(path + ": the mesh has no triangles");
  return collision::Shape::mesh(std::move(vertices), std::move(triangles));
}

std::string readTextFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ImportError(path + ": file not found");
  if (!fs::is_regular_file(path, ec)) throw ImportError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImportError(path + ": cannot open the file");
  // Count while reading: the size on disk may lie (/proc) or change.
  std::string text;
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    text.append(block, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxTextFileBytes)
      throw ImportError(path + ": larger than " + std::to_string(kMaxTextFileBytes >> 20) + " MB");
  }
  return text;
}

std::vector<PlacedShape> importUrdfCollision(const std::string& urdf_path) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(readTextFile(urdf_path));
  if (!model) throw ImportError(urdf_path + ": not a valid URDF");
  const fs::path folder = fs::path(urdf_path).parent_path();
  std::vector<PlacedShape> shapes;
  // Walk the links from the root, composing joint origins (all joints at zero).
  auto visit = [&](auto&& self, const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& pose) -> void {
    std::vector<urdf::CollisionSharedPtr> elements = link->collision_array;
    if (elements.empty() && link->collision) elements.push_back(link->collision);
    for (const auto& c : elements) {
      if (!c || !c->geometry) continue;
      const Eigen::Isometry3d at = pose * toIsometry(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          shapes.push_back({link->name, collision::Shape::box({b.dim.x, b.dim.y, b.dim.z}), at});
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          shapes.push_back({link->name, collision::Shape::cylinder(cy.radius, cy.length), at});
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sp = static_cast<const urdf::Sphere&>(*c->geometry);
          shapes.push_back({link->name, collision::Shape::sphere(sp.radius), at});
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(*c->geometry);
          std::string file = m.filename;
          if (file.rfind("package://", 0) == 0) file = file.substr(file.find('/', 10) + 1);
          const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : folder / file;
          shapes.push_back({link->name, loadMesh(path.string(), {m.scale.x, m.scale.y, m.scale.z}), at});
          break;
        }
      }
    }
    for (const auto& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
      if (child) self(self, child, pose * toIsometry(joint->parent_to_joint_origin_transform));
    }
  };
  visit(visit, model->getRoot(), Eigen::Isometry3d::Identity());
  return shapes;
}

}  // namespace fibtree::scenarios::detail
