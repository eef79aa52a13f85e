#include "urdf_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

namespace fibtree::scenarios {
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

// The value of attribute `name` in an XML start tag ("" when absent).
std::string attribute(const std::string& tag, const std::string& name) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  for (std::size_t at = tag.find(name); at != std::string::npos; at = tag.find(name, at + 1)) {
    if (at == 0 || !space(tag[at - 1])) continue;
    std::size_t i = at + name.size();
    while (i < tag.size() && space(tag[i])) ++i;
    if (i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && space(tag[i])) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const std::size_t close = tag.find(tag[i], i + 1);
    if (close == std::string::npos) return {};
    return tag.substr(i + 1, close - i - 1);
  }
  return {};
}

// urdfdom rejects an unknown joint type with a message on the console only; name it here.
void checkJointTypes(const std::string& text, const std::string& path) {
  static const std::set<std::string> known = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
  for (std::size_t at = text.find("<joint"); at != std::string::npos; at = text.find("<joint", at + 1)) {
    const std::size_t after = at + 6;
    if (after < text.size() && !std::isspace(static_cast<unsigned char>(text[after]))) continue;  // <joint_...>
    const std::size_t close = text.find('>', after);
    const std::string tag = text.substr(at, close == std::string::npos ? std::string::npos : close - at);
    const std::string type = attribute(tag, "type");
    if (type.empty() || known.count(type)) continue;  // <joint name=".."/> inside <transmission> has none
    const std::string joint = attribute(tag, "name");
    throw UrdfError(path + ": joint '" + (joint.empty() ? "?" : joint) + "': unknown joint type '" + type + "'");
  }
}

// urdfdom says why it rejects a file through console_bridge, on the console, before fibtree's
// one line. One handler, installed once for the process, hands each message to the thread that
// is parsing (a thread-local sink), so the reason ends up in fibtree's line; messages from
// elsewhere still go to the handler that was there before.
class UrdfdomMessages final : public console_bridge::OutputHandler {
 public:
  struct Capture {
    std::vector<std::string> errors;
    Capture* previous;
  };
  static UrdfdomMessages& install() {
    static UrdfdomMessages* handler = [] {
      auto* h = new UrdfdomMessages(console_bridge::getOutputHandler());  // lives as long as console_bridge
      console_bridge::useOutputHandler(h);
      return h;
    }();
    return *handler;
  }
  static thread_local Capture* capture;

  void log(const std::string& text, console_bridge::LogLevel level, const char* file, int line) override {
    if (capture) {
      if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
        std::string one = text;
        for (char& c : one)
          if (c == '\n' || c == '\r') c = ' ';
        while (!one.empty() && one.back() == ' ') one.pop_back();
        capture->errors.push_back(one);
      }
      return;  // warnings and notes about a file fibtree reads stay off the console
    }
    if (previous_) previous_->log(text, level, file, line);
  }

 private:
  explicit UrdfdomMessages(console_bridge::OutputHandler* previous) : previous_(previous) {}
  console_bridge::OutputHandler* previous_;
};
thread_local UrdfdomMessages::Capture* UrdfdomMessages::capture = nullptr;

urdf::ModelInterfaceSharedPtr readUrdf(const std::string& path) {
  const std::string text = detail::readTextFile(path);
  checkJointTypes(text, path);
  UrdfdomMessages::install();
  UrdfdomMessages::Capture capture{{}, UrdfdomMessages::capture};
  UrdfdomMessages::capture = &capture;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (...) {
    UrdfdomMessages::capture = capture.previous;
    throw;
  }
  UrdfdomMessages::capture = capture.previous;
  // urdfdom may log an error and still return a model without the element it could not read
  // (a box with two sizes): that is a broken file too.
  if (!capture.errors.empty() || !model || !model->getRoot()) {
    std::string reason;
    for (const auto& e : capture.errors) reason += (reason.empty() ? "" : "; ") + e;
    throw UrdfError(path + ": not a valid URDF" + (reason.empty() ? std::string() : " (urdfdom: " + reason + ")"));
  }
  return model;
}

// Geometry checks: sizes > 0 and finite, everything within kMaxGeometryCoordinate.
void checkSize(double value, const std::string& where, const std::string& what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw UrdfError(where + what + " must be > 0 and finite (got " + std::to_string(value) + ")");
  if (value > 2.0 * kMaxGeometryCoordinate)
    throw UrdfError(where + what + " exceeds " + std::to_string(2.0 * kMaxGeometryCoordinate) + " m");
}

void checkOrigin(const urdf::Pose& p, const std::string& where);

// A joint's origin, checked like the geometry's (a joint 1e300 away puts its links there).
Eigen::Isometry3d jointOrigin(const urdf::Joint& j, const std::string& where) {
  checkOrigin(j.parent_to_joint_origin_transform, where + "joint '" + j.name + "': ");
  return toIsometry(j.parent_to_joint_origin_transform);
}

void checkOrigin(const urdf::Pose& p, const std::string& where) {
  const double xyz[3] = {p.position.x, p.position.y, p.position.z};
  const double q[4] = {p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z};
  for (double v : xyz)
    if (!std::isfinite(v) || std::abs(v) > kMaxGeometryCoordinate)
      throw UrdfError(where + "origin xyz must be finite and within " + std::to_string(kMaxGeometryCoordinate) + " m");
  for (double v : q)
    if (!std::isfinite(v)) throw UrdfError(where + "origin rpy must be finite");
}

// Meshes named by one URDF, each loaded once.
class MeshCache {
 public:
  explicit MeshCache(fs::path folder) : folder_(std::move(folder)) {}
  const collision::Shape& get(const urdf::Mesh& m) {
    std::string file = m.filename;
    if (file.rfind("package://", 0) == 0) {
      const auto slash = file.find('/', 10);
      file = slash == std::string::npos ? std::string() : file.substr(slash + 1);
    }
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : folder_ / file;
    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
    const std::string key = path.string() + "|" + std::to_string(scale.x()) + "," + std::to_string(scale.y()) + "," +
                            std::to_string(scale.z());
    auto it = shapes_.find(key);
    if (it == shapes_.end()) it = shapes_.emplace(key, loadMesh(path.string(), scale)).first;
    return it->second;
  }

 private:
  fs::path folder_;
  std::map<std::string, collision::Shape> shapes_;
};

struct LinkShape {
  collision::Shape shape;
  Eigen::Isometry3d origin;  ///< in the link frame
};

std::vector<LinkShape> collisionShapes(const urdf::Link& link, MeshCache& meshes, const std::string& file) {
  std::vector<urdf::CollisionSharedPtr> elements = link.collision_array;
  if (elements.empty() && link.collision) elements.push_back(link.collision);
  std::vector<LinkShape> out;
  const std::string where = file + ": link '" + link.name + "': collision ";
  for (const auto& c : elements) {
    if (!c || !c->geometry) continue;
    checkOrigin(c->origin, where);
    const Eigen::Isometry3d at = toIsometry(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        checkSize(b.dim.x, where, "box size x");
        checkSize(b.dim.y, where, "box size y");
        checkSize(b.dim.z, where, "box size z");
        out.push_back({collision::Shape::box({b.dim.x, b.dim.y, b.dim.z}), at});
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        checkSize(cy.radius, where, "cylinder radius");
        checkSize(cy.length, where, "cylinder length");
        out.push_back({collision::Shape::cylinder(cy.radius, cy.length), at});
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sp = static_cast<const urdf::Sphere&>(*c->geometry);
        checkSize(sp.radius, where, "sphere radius");
        out.push_back({collision::Shape::sphere(sp.radius), at});
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*c->geometry);
        for (double k : {m.scale.x, m.scale.y, m.scale.z})
          if (!std::isfinite(k) || k == 0.0) throw UrdfError(where + "mesh scale must be finite and nonzero");
        out.push_back({meshes.get(m), at});
        break;
      }
    }
  }
  return out;
}

bool hasCollision(const urdf::Link& link) { return link.collision || !link.collision_array.empty(); }

bool isAxis(const urdf::Vector3& a, double x, double y, double z) {
  return std::abs(a.x - x) < 1e-9 && std::abs(a.y - y) < 1e-9 && std::abs(a.z - z) < 1e-9;
}

bool pureTranslation(const Eigen::Isometry3d& t) { return t.linear().isIdentity(1e-9); }

bool turns(const urdf::Joint& j) { return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS; }

// SE3Robot's base: the original's chain of empty links world -x-> -y-> -z-> -yaw-> -pitch-> -roll->
// body, whose rotation is Rz(yaw) Ry(pitch) Rx(roll) (the SE(3) state's quaternion), or no movable
// joint before the first body (a rigid body placed by the state). Anything in between is refused:
// the state could not drive it as the original's configuration does.
std::vector<urdf::JointConstSharedPtr> rigidBaseJoints(const urdf::ModelInterface& urdf,
                                                       urdf::LinkConstSharedPtr& frame_link, const std::string& where) {
  struct Step {
    bool slide;
    double x, y, z;
    const char* role;
  };
  static constexpr Step kChain[6] = {{true, 1, 0, 0, "a prismatic joint along x"},
                                     {true, 0, 1, 0, "a prismatic joint along y"},
                                     {true, 0, 0, 1, "a prismatic joint along z"},
                                     {false, 0, 0, 1, "a revolute joint about z (yaw)"},
                                     {false, 0, 1, 0, "a revolute joint about y (pitch)"},
                                     {false, 1, 0, 0, "a revolute joint about x (roll)"}};
  std::vector<urdf::JointConstSharedPtr> joints;
  urdf::LinkConstSharedPtr link = urdf.getRoot();
  while (joints.size() < 6) {
    const Step& step = kChain[joints.size()];
    const bool chain_goes_on = !hasCollision(*link) && link->child_joints.size() == 1;
    const urdf::JointConstSharedPtr j = chain_goes_on ? link->child_joints.front() : nullptr;
    const bool fits = j && (step.slide ? j->type == urdf::Joint::PRISMATIC : turns(*j)) &&
                      isAxis(j->axis, step.x, step.y, step.z);
    if (!fits) {
      if (joints.empty()) break;  // no chain at all: a rigid body on the SE(3) base
      throw UrdfError(where + "SE3Robot: " + (j ? "joint '" + j->name + "'" : "the chain after joint '" + joints.back()->name + "'") +
                      " should be " + step.role + " (SE3Robot takes the chain x, y, z, yaw, pitch, roll, or no movable joint before its body)");
    }
    // Pitch and roll turn after yaw: an offset there would move the body off the state's position.
    if (joints.size() >= 4 && toIsometry(j->parent_to_joint_origin_transform).translation().norm() > 1e-12)
      throw UrdfError(where + "joint '" + j->name + "': SE3Robot's pitch and roll joints may not have an offset");
    joints.push_back(j);
    link = urdf.getLink(j->child_link_name);
    if (!link) throw UrdfError(where + "joint '" + j->name + "': child link missing");
  }
  frame_link = joints.empty() ? urdf.getRoot() : link;
  return joints;
}

}  // namespace

collision::Shape loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw UrdfError(path + ": mesh file not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw UrdfError(path + ": cannot read the mesh (" + std::string(importer.GetErrorString()) + ")");
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  collectMesh(scene, scene->mRootNode, aiMatrix4x4(), scale, vertices, triangles);
  if (triangles.empty()) throw UrdfError(path + ": the mesh has no triangles");
  for (const auto& v : vertices) {
    if (!v.allFinite()) throw UrdfError(path + ": the mesh has a non-finite vertex");
    if (v.cwiseAbs().maxCoeff() > kMaxGeometryCoordinate)
      throw UrdfError(path + ": a vertex lies " + std::to_string(v.cwiseAbs().maxCoeff()) + " m out (after the scale), beyond the " +
                      std::to_string(kMaxGeometryCoordinate) + " m that fibtree accepts");
  }
  return collision::Shape::mesh(std::move(vertices), std::move(triangles));
}

UrdfRobot loadUrdfRobot(const std::string& path, const UrdfRobotOptions& options) {
  const urdf::ModelInterfaceSharedPtr urdf = readUrdf(path);
  const std::string where = path + ": ";
  if (options.dof < 0) throw UrdfError(where + "a robot cannot have a negative number of coordinates");
  MeshCache meshes(fs::path(path).parent_path());

  // The base: leading prismatic x, y (z) joints and a yaw, along an unbranched chain of empty links.
  using collision::BaseJoint;
  urdf::LinkConstSharedPtr frame_link = urdf->getRoot();
  std::vector<urdf::JointConstSharedPtr> base_joints;
  if (options.rigid_body) base_joints = rigidBaseJoints(*urdf, frame_link, where);
  while (!options.rigid_body && static_cast<int>(base_joints.size()) < options.dof && !hasCollision(*frame_link) &&
         frame_link->child_joints.size() == 1) {
    const urdf::JointConstSharedPtr j = frame_link->child_joints.front();
    const std::size_t n = base_joints.size();
    const bool turns = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS;
    const bool yaw_ok = turns && isAxis(j->axis, 0, 0, 1) &&
                        (j->type == urdf::Joint::CONTINUOUS || options.angle_coordinates.count(static_cast<int>(n)));
    const bool z_pris = j->type == urdf::Joint::PRISMATIC && isAxis(j->axis, 0, 0, 1);
    bool take = false;
    if (n == 0) take = j->type == urdf::Joint::PRISMATIC && isAxis(j->axis, 1, 0, 0);
    if (n == 1) take = j->type == urdf::Joint::PRISMATIC && isAxis(j->axis, 0, 1, 0);
    if (n == 2) take = z_pris || yaw_ok;
    if (n == 3) take = yaw_ok && base_joints[2]->type == urdf::Joint::PRISMATIC;
    if (!take) break;
    base_joints.push_back(j);
    frame_link = urdf->getLink(j->child_link_name);
    if (!frame_link) throw UrdfError(where + "joint '" + j->name + "': child link missing");
  }
  if (base_joints.size() == 1 && !options.rigid_body) {  // one slide alone is no base: keep it in the chain
    base_joints.clear();
    frame_link = urdf->getRoot();
  }
  BaseJoint base = options.rigid_body ? BaseJoint::Rigid3 : BaseJoint::Fixed;
  if (!options.rigid_body) switch (base_joints.size()) {
    case 2: base = BaseJoint::Planar; break;
    case 3: base = base_joints[2]->type == urdf::Joint::PRISMATIC ? BaseJoint::Spatial : BaseJoint::PlanarYaw; break;
    case 4: base = BaseJoint::SpatialYaw; break;
    default: break;
  }
  UrdfRobot out;
  Eigen::Vector3d base_offset = Eigen::Vector3d::Zero();
  // A fixed robot whose root link is a body (no "world" link and first joint): the root joint
  // the translation replaces is the implicit one that places that body, so it becomes the
  // model's base offset (the original's fixed KUKA arms, placed by `translation`).
  const bool implicit_root = base_joints.empty() && urdf->getRoot()->name != "world" && options.root_translation;
  if (implicit_root) base_offset = *options.root_translation;
  const int translations = base == BaseJoint::Fixed ? 0 : (base == BaseJoint::Planar || base == BaseJoint::PlanarYaw ? 2 : 3);
  for (std::size_t k = 0; k < base_joints.size(); ++k) {
    const auto& j = base_joints[k];
    const Eigen::Isometry3d origin = k == 0 && options.root_translation
                                         ? Eigen::Isometry3d(Eigen::Translation3d(*options.root_translation))
                                         : jointOrigin(*j, where);
    if (!pureTranslation(origin))
      throw UrdfError(where + "joint '" + j->name + "': a base joint's origin may not rotate (unsupported)");
    base_offset += origin.translation();
    if (static_cast<int>(k) < translations) {
      if (!j->limits || !(j->limits->lower < j->limits->upper))
        throw UrdfError(where + "joint '" + j->name + "': a prismatic joint needs limits with lower < upper");
      out.lower.push_back(j->limits->lower);
      out.upper.push_back(j->limits->upper);
    }
  }
  auto model = std::make_shared<collision::RobotModel>(options.type_name, base, base_offset);

  // The chain below the robot frame, depth first: the order in which DART numbers the DoFs.
  // An SE(3) base takes all of SE3Robot's coordinates: nothing below it is driven.
  int dof_index = options.rigid_body ? options.dof : static_cast<int>(base_joints.size());
  bool any_geometry = false;
  auto attach = [&](const urdf::Link& link, int frame) {
    for (auto& s : collisionShapes(link, meshes, path)) {
      model->addLink(link.name, std::move(s.shape), s.origin, frame);
      any_geometry = true;
    }
  };
  auto visit = [&](auto&& self, const urdf::LinkConstSharedPtr& link, int frame) -> void {
    attach(*link, frame);
    for (const auto& j : link->child_joints) {
      const urdf::LinkConstSharedPtr child = urdf->getLink(j->child_link_name);
      if (!child) throw UrdfError(where + "joint '" + j->name + "': child link missing");
      collision::Joint joint;
      joint.name = j->name;
      joint.child_link = j->child_link_name;
      joint.parent_frame = frame;
      const bool first_of_robot =
          base_joints.empty() && !implicit_root && link == urdf->getRoot() && j == link->child_joints.front();
      joint.origin = first_of_robot && options.root_translation
                         ? Eigen::Isometry3d(Eigen::Translation3d(*options.root_translation))
                         : jointOrigin(*j, where);
      joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      switch (j->type) {
        case urdf::Joint::FIXED: joint.type = collision::Joint::Type::Fixed; break;
        case urdf::Joint::REVOLUTE: joint.type = collision::Joint::Type::Revolute; break;
        case urdf::Joint::CONTINUOUS: joint.type = collision::Joint::Type::Continuous; break;
        case urdf::Joint::PRISMATIC: joint.type = collision::Joint::Type::Prismatic; break;
        default: throw UrdfError(where + "joint '" + j->name + "': floating and planar joints are not supported");
      }
      if (joint.type != collision::Joint::Type::Fixed && options.rigid_body)
        throw UrdfError(where + "joint '" + j->name + "': SE3Robot moves one rigid body; this joint is movable");
      if (joint.type != collision::Joint::Type::Fixed) {
        const int coordinate = dof_index++;
        joint.driven = coordinate < options.dof;
        joint.angle = joint.type == collision::Joint::Type::Continuous || options.angle_coordinates.count(coordinate) > 0;
        if (joint.driven && !joint.angle) {
          if (const auto it = options.bounds.find(coordinate); it != options.bounds.end()) {
            joint.lower = it->second.first;
            joint.upper = it->second.second;
          } else if (j->limits && j->limits->lower < j->limits->upper) {
            joint.lower = j->limits->lower;
            joint.upper = j->limits->upper;
          } else {
            throw UrdfError(where + "joint '" + j->name + "': needs limits with lower < upper");
          }
        }
      }
      int child_frame = 0;
      try {
        child_frame = model->addJoint(std::move(joint));
      } catch (const std::invalid_argument& e) {
        throw UrdfError(where + e.what());
      }
      self(self, child, child_frame);
    }
  };
  visit(visit, frame_link, 0);
  if (dof_index < options.dof)
    throw UrdfError(where + "has " + std::to_string(dof_index) + " movable joints, " + options.type_name + " needs " +
                    std::to_string(options.dof));
  if (!any_geometry) throw UrdfError(where + "no link has collision geometry");
  out.model = std::move(model);
  return out;
}

namespace detail {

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
  const urdf::ModelInterfaceSharedPtr model = readUrdf(urdf_path);
  MeshCache meshes(fs::path(urdf_path).parent_path());
  std::vector<PlacedShape> shapes;
  // Walk the links from the root, composing joint origins (all joints at zero).
  auto visit = [&](auto&& self, const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& pose) -> void {
    for (auto& s : collisionShapes(*link, meshes, urdf_path)) shapes.push_back({link->name, std::move(s.shape), pose * s.origin});
    for (const auto& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
      if (child) self(self, child, pose * jointOrigin(*joint, urdf_path + ": "));
    }
  };
  visit(visit, model->getRoot(), Eigen::Isometry3d::Identity());
  return shapes;
}

}  // namespace detail
}  // namespace fibtree::scenarios
