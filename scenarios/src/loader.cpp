#include "fibtree/scenarios/loader.hpp"

#include <yaml-cpp/yaml.h>

#include "fibtree/collision/kinematics.hpp"
#include "fibtree/engine/partial_map.hpp"
#include "fibtree/scenarios/urdf.hpp"
#include "urdf_import.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>

namespace fibtree::scenarios {

ScenarioError::ScenarioError(std::string file, std::string field, const std::string& message)
    : std::runtime_error(file + ": " + field + ": " + message), file_(std::move(file)), field_(std::move(field)) {}

namespace {

namespace fs = std::filesystem;
using engine::Problem;

// Reads fields of one YAML map and names them in errors as "<path>.<key>".
class Reader {
 public:
  Reader(const std::string& file, YAML::Node node, std::string path)
      : file_(file), node_(std::move(node)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw ScenarioError(file_, field(key), message);
  }
  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key] && !node_[key].IsNull(); }
  YAML::Node node() const { return node_; }
  Reader child(const std::string& key) const { return Reader(file_, node_[key], field(key)); }
  const std::string& file() const { return file_; }

  std::string text(const std::string& key) const {
    if (!has(key)) fail(key, "missing required field");
    if (!node_[key].IsScalar()) fail(key, "expected a string");
    return node_[key].as<std::string>();
  }
  double number(const std::string& key) const {
    if (!has(key)) fail(key, "missing required field");
    return toNumber(node_[key], key);
  }
  double number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }
  bool flag(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    try {
      return node_[key].as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false");
    }
  }
  std::vector<double> numbers(const std::string& key, std::size_t expected = 0) const {
    if (!has(key)) fail(key, "missing required field");
    const YAML::Node list = node_[key];
    if (!list.IsSequence()) fail(key, "expected a list of numbers");
    std::vector<double> values;
    for (std::size_t i = 0; i < list.size(); ++i) values.push_back(toNumber(list[i], key + "[" + std::to_string(i) + "]"));
    if (expected && values.size() != expected)
      fail(key, "expected " + std::to_string(expected) + " numbers, got " + std::to_string(values.size()));
    return values;
  }
  std::vector<std::string> strings(const std::string& key) const {
    if (!has(key)) fail(key, "missing required field");
    const YAML::Node list = node_[key];
    if (!list.IsSequence()) fail(key, "expected a list of names");
    std::vector<std::string> values;
    for (const auto& item : list) {
      if (!item.IsScalar()) fail(key, "expected a list of names");
      values.push_back(item.as<std::string>());
    }
    return values;
  }

 private:
  double toNumber(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, "expected a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(key, "expected a finite number");
      return v;
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + n.as<std::string>() + "'");
    }
  }

  const std::string& file_;
  YAML::Node node_;
  std::string path_;
};

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// The TCP of the original's KUKA arms: the tool point at the end of the stick.
constexpr const char* kTaskFrame = "kuka_arm_7_point";

Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = t;
  return pose;
}

// A file a scenario names: absolute, or under --data-dir, or under the first folder above the
// scenario's own that holds it (the original resolves against data/, two levels up).
fs::path resolveDataFile(const std::string& file, const std::string& data_dir, const std::string& scenario) {
  if (fs::path(file).is_absolute()) return file;
  if (!data_dir.empty()) return fs::path(data_dir) / file;
  std::error_code ec;
  for (fs::path dir = fs::absolute(fs::path(scenario), ec).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / file, ec)) return dir / file;
    if (dir == dir.parent_path()) break;
  }
  return fs::absolute(fs::path(scenario), ec).parent_path() / file;
}

// URDF models loaded by one scenario, shared by every robot of the same class (meshes once).
using UrdfCache = std::map<std::string, UrdfRobot>;

void loadMovingObstacle(const Reader& o, const std::string& key, const std::string& type, collision::World& world,
                        const std::string& data_dir, UrdfCache& cache);

void loadObstacles(const Reader& root, collision::World& world, const std::string& data_dir) {
  UrdfCache cache;
  if (!root.has("obstacles")) return;  // the original requires the key but allows it empty
  const YAML::Node obstacles = root.node()["obstacles"];
  if (!obstacles.IsMap()) root.fail("obstacles", "expected a map of obstacles");
  // Iterate rather than look up: yaml-cpp keeps duplicate keys, and the original builds them all.
  for (auto it = obstacles.begin(); it != obstacles.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const Reader o(root.file(), it->second, "obstacles." + key);
    if (!it->second.IsMap()) o.fail("", "expected a map");
    const std::string type = o.text("type");
    const std::string name = o.has("name") ? o.text("name") : key;
    if (type == "floor") {
      world.addFloor(name, o.number("height", 0.0), o.number("width", 3.0));
    } else if (type == "box") {
      const auto size = o.numbers("size", 3);
      for (double s : size)
        if (!(s > 0)) o.fail("size", "box sizes must be > 0");
      world.add(name, collision::Shape::box(vec3(size)), translation(vec3(o.numbers("position", 3))));
    } else if (type == "cylinder") {
      const auto size = o.numbers("size", 2);
      if (!(size[0] > 0 && size[1] > 0)) o.fail("size", "cylinder radius and height must be > 0");
      world.add(name, collision::Shape::cylinder(size[0], size[1]), translation(vec3(o.numbers("position", 3))));
    } else if (type == "urdf") {
      // A fixed URDF: its root placed at `position` (the original replaces the root transform).
      const std::string file = o.text("filename");
      const fs::path path = resolveDataFile(file, data_dir, root.file());
      const Eigen::Isometry3d at = translation(o.has("position") ? vec3(o.numbers("position", 3)) : Eigen::Vector3d::Zero());
      std::vector<detail::PlacedShape> shapes;
      try {
        shapes = detail::importUrdfCollision(path.string());
      } catch (const detail::ImportError& e) {
        o.fail("filename", e.what());
      }
      if (shapes.empty()) o.fail("filename", path.string() + ": the URDF has no collision geometry");
      for (auto& s : shapes) world.add(name + "/" + s.link, std::move(s.shape), at * s.pose);
    } else if (type == "robot") {
      loadMovingObstacle(o, key, name, world, data_dir, cache);
    } else {
      o.fail("type", "unknown obstacle type '" + type + "' (known: floor, box, cylinder, urdf, robot)");
    }
  }
}

struct AtomicRobot {
  std::string key;
  std::shared_ptr<const collision::RobotModel> model;
  spaces::Space space;  // group 0
  std::vector<double> tcp_lower, tcp_upper;  // a task-space arm's TCP box (tcp_*_limits), if given
};

struct RobotEntry {
  std::string key;
  bool composite = false;
  bool root = false;
  std::vector<std::string> members;
  AtomicRobot atomic;
};

// The original's URDF robot classes: which file, how many coordinates, and the quirks of each
// (FRONTEND-NOTES 2.1 and 2.4): the root joint's origin becomes a pure z offset, the yaw of the
// SE(2)-like robots wraps, the drone's roll and pitch are cut to +-0.57, the zeppelin ignores
// the scenario's limits.
struct UrdfClass {
  const char* name;
  const char* file;
  int dof;
  std::optional<double> root_z;
  std::set<int> angles;
  std::map<int, std::pair<double, double>> bounds;
  bool yaml_limits = true;
  bool rigid_body = false;  ///< SE3Robot: an SE(3) base (UrdfRobotOptions::rigid_body)
};

const std::vector<UrdfClass>& urdfClasses() {
  static const std::vector<UrdfClass> classes = {
      {"ZeppelinRobot", "robots/zeppelin_with_joints.urdf", 4, std::nullopt, {3}, {}, false},
      {"Drone", "robots/dddk_with_joints.urdf", 6, std::nullopt, {5}, {{3, {-0.57, 0.57}}, {4, {-0.57, 0.57}}}, true},
      {"MobileCarForklift", "robots/forklift.urdf", 3, -0.2, {2}, {}, true},
      {"LiftTruckRobot", "robots/lifttruck.urdf", 3, -0.15, {2}, {}, true},
      {"MobileKukaRobot", "robots/kuka_lwr/kuka_endeffector_mobile.urdf", 10, -0.2, {2}, {}, true},
      {"MobileKukaBase", "robots/kuka_lwr/kuka_mobile_base_only.urdf", 2, -0.2, {}, {}, true},
      // Task-space arms: the same chains; their TCP (kuka_arm_7_point) is what ProjectionTaskSpace maps to.
      {"KukaRobotTaskSpace", "robots/kuka_lwr/kuka_endeffector.urdf", 7, std::nullopt, {}, {}, true},
      {"MobileKukaRobotTaskSpace", "robots/kuka_lwr/kuka_endeffector_mobile.urdf", 10, -0.2, {2}, {}, true},
      // Time-based mobile arms: the same chain with a time coordinate appended (isTimedClass).
      {"TimeBasedMobileKukaRobotTaskSpace", "robots/kuka_lwr/kuka_endeffector_mobile.urdf", 10, -0.2, {2}, {}, true, false},
      {"TimeBasedMobileKukaRobotTaskSpaceWithDynamicalConstraints", "robots/kuka_lwr/kuka_endeffector_mobile.urdf", 10,
       -0.2, {2}, {}, true, false},
      // A rigid body from the scenario's urdf_filename (no default file), on SE(3).
      {"SE3Robot", nullptr, 6, std::nullopt, {}, {}, true, true},
  };
  return classes;
}


// The original's time-based classes: their state ends in a time coordinate (spec A.7.1).
bool isTimedClass(const std::string& type) { return type.rfind("TimeBased", 0) == 0; }

// Defaults of the original (kDefaultVMax, kDefaultTMax).
constexpr double kDefaultMaxVelocity = 1.0;
constexpr double kDefaultMaxTime = 20.0;

// `with_time`: a time-based class gets its time coordinate (robots do; moving obstacles, whose
// time is the world's, do not).
AtomicRobot buildAtomicRobot(const Reader& r, const std::string& key, const std::string& type,
                             const std::string& data_dir, UrdfCache& cache, bool with_time = true) {
  std::shared_ptr<const collision::RobotModel> model;
  std::vector<double> default_lower, default_upper;
  bool yaml_limits = true;
  if (type == "DiskRobot") {
    const double radius = r.number("radius", 1.0), height = r.number("height", 0.3);
    if (!(radius > 0)) r.fail("radius", "must be > 0");
    if (!(height > 0)) r.fail("height", "must be > 0");
    model = std::make_shared<collision::RobotModel>(collision::makeDiskRobot(radius, height));
  } else if (type == "SphereRobot") {
    const double radius = r.number("radius", 0.01);
    if (!(radius > 0)) r.fail("radius", "must be > 0");
    model = std::make_shared<collision::RobotModel>(collision::makeSphereRobot(radius));
  } else if (type == "CubeRobot") {
    const auto size = r.has("size") ? r.numbers("size", 3) : std::vector<double>{1, 1, 1};
    for (double s : size)
      if (!(s > 0)) r.fail("size", "cube sizes must be > 0");
    model = std::make_shared<collision::RobotModel>(collision::makeCubeRobot(vec3(size)));
  } else if (type == "MobileCar" || type == "MobileCarDisk") {
    // The original's URDF limits (car.urdf +-5, car_disk.urdf +-1.5) unless the scenario gives some.
    // Its YAML dispatch builds a MobileCar for MobileCarDisk; this is the disk car its class defines.
    const bool disk = type == "MobileCarDisk";
    model = std::make_shared<collision::RobotModel>(disk ? collision::makeMobileCarDisk() : collision::makeMobileCar());
    default_lower.assign(2, disk ? -1.5 : -5.0);
    default_upper.assign(2, disk ? 1.5 : 5.0);
  } else {
    const auto& classes = urdfClasses();
    const auto it = std::find_if(classes.begin(), classes.end(), [&](const UrdfClass& c) { return type == c.name; });
    if (it == classes.end()) {
      std::string known = "DiskRobot, SphereRobot, CubeRobot, MobileCar, MobileCarDisk, MultiRobot";
      for (const auto& c : classes) known += std::string(", ") + c.name;
      r.fail("name", "unknown robot type '" + type + "' (this build knows " + known + ")");
    }
    UrdfRobotOptions options;
    options.type_name = it->name;
    options.dof = it->dof;
    options.angle_coordinates = it->angles;
    options.bounds = it->bounds;
    options.rigid_body = it->rigid_body;
    if (!it->file && !r.has("urdf_filename")) r.fail("urdf_filename", std::string("missing required field (") + it->name + " takes its geometry from a URDF)");
    if (it->root_z) options.root_translation = Eigen::Vector3d(0.0, 0.0, *it->root_z);
    if (r.has("translation")) options.root_translation = vec3(r.numbers("translation", 3));
    const std::string field = r.has("urdf_filename") ? "urdf_filename" : "name";
    const std::string file = r.has("urdf_filename") ? r.text("urdf_filename") : it->file;
    const fs::path path = resolveDataFile(file, data_dir, r.file());
    std::string cache_key = path.string() + "|" + type;
    if (options.root_translation)
      for (int i = 0; i < 3; ++i) cache_key += "|" + std::to_string((*options.root_translation)[i]);
    auto hit = cache.find(cache_key);
    if (hit == cache.end()) {
      try {
        hit = cache.emplace(cache_key, loadUrdfRobot(path.string(), options)).first;
      } catch (const UrdfError& e) {
        r.fail(field, e.what());
      }
    }
    model = hit->second.model;
    default_lower = hit->second.lower;
    default_upper = hit->second.upper;
    yaml_limits = it->yaml_limits;
  }
  const int dims = model->translationDims();
  const bool from_yaml = yaml_limits && dims > 0 && (default_lower.empty() || r.has("lower_limits") || r.has("upper_limits"));
  const auto lower = from_yaml ? r.numbers("lower_limits", dims) : default_lower;
  const auto upper = from_yaml ? r.numbers("upper_limits", dims) : default_upper;
  for (int i = 0; i < dims; ++i) {
    if (!(lower[i] < upper[i])) r.fail("upper_limits", "each upper limit must exceed its lower limit");
    // The extent sets the motion-check step (0.1 %): an overflowing one would check end states only.
    if (!std::isfinite(upper[i] - lower[i])) r.fail("upper_limits", "the limits are too far apart (their difference overflows)");
  }
  AtomicRobot robot{key, model, model->makeSpace(lower, upper, 0), {}, {}};
  if (with_time && isTimedClass(type)) {
    const double max_velocity = r.number("max_velocity", kDefaultMaxVelocity);
    if (!(max_velocity > 0)) r.fail("max_velocity", "must be > 0 (the speed limit of the robot's configuration, per second)");
    const double max_time = r.number("max_time", kDefaultMaxTime);
    if (!(max_time > 0)) r.fail("max_time", "must be > 0");
    robot.space.addTime(max_time, max_velocity, 0);
  }
  if (r.has("tcp_lower_limits") || r.has("tcp_upper_limits")) {
    robot.tcp_lower = r.numbers("tcp_lower_limits", 3);
    robot.tcp_upper = r.numbers("tcp_upper_limits", 3);
    for (int i = 0; i < 3; ++i)
      if (!(robot.tcp_lower[i] < robot.tcp_upper[i])) r.fail("tcp_upper_limits", "each upper limit must exceed its lower limit");
  }
  return robot;
}

// `type: robot`: a robot of class `type` moving from `start` at time_start to `goal` at
// time_goal (the original's two-state path; configurations as the class's robots take them).
void loadMovingObstacle(const Reader& o, const std::string& key, const std::string& type, collision::World& world,
                        const std::string& data_dir, UrdfCache& cache) {
  const AtomicRobot body = buildAtomicRobot(o, key, type, data_dir, cache, false);
  const auto dof = static_cast<std::size_t>(body.space.dof());
  const auto start = o.numbers("start", dof), goal = o.numbers("goal", dof);
  const double t0 = o.number("time_start", 0.0), t1 = o.number("time_goal");
  if (!(t1 > t0))
    o.fail("time_goal", "must be after time_start (" + std::to_string(t0) + "): the obstacle's time interval is " +
                            (t1 == t0 ? "zero" : "negative"));
  collision::MovingObstacle m;
  m.name = key;
  m.model = body.model;
  m.start = body.space.fromConfig(start);
  m.goal = body.space.fromConfig(goal);
  m.time_start = t0;
  m.time_goal = t1;
  try {
    world.addMoving(std::move(m));
  } catch (const std::invalid_argument& e) {
    o.fail("start", e.what());
  }
}

std::map<std::string, RobotEntry> loadRobots(const Reader& root, const std::string& data_dir) {
  UrdfCache urdf_cache;
  if (!root.has("robots")) root.fail("robots", "missing required field");
  const YAML::Node robots = root.node()["robots"];
  if (!robots.IsMap() || robots.size() == 0) root.fail("robots", "expected a non-empty map of robots");
  std::map<std::string, RobotEntry> entries;
  for (auto it = robots.begin(); it != robots.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const Reader r(root.file(), it->second, "robots." + key);
    if (!it->second.IsMap()) r.fail("", "expected a map");
    RobotEntry e;
    e.key = key;
    e.root = r.flag("root", false);
    const std::string type = r.text("name");
    if (type == "MultiRobot") {
      e.composite = true;
      e.members = r.strings("robots");
      if (e.members.empty()) r.fail("robots", "a MultiRobot needs at least one robot");
    } else {
      e.atomic = buildAtomicRobot(r, key, type, data_dir, urdf_cache);
    }
    entries[key] = std::move(e);
  }
  return entries;
}

// Flattens the root robot into atomic robots in nesting order (the original's config layout).
std::vector<const RobotEntry*> flattenRoot(const Reader& root, const std::map<std::string, RobotEntry>& entries,
                                           std::string* root_key) {
  const RobotEntry* top = nullptr;
  for (const auto& [key, e] : entries) {
    if (!e.root) continue;
    if (top) root.fail("robots." + key + ".root", "more than one robot is marked root (also " + top->key + ")");
    top = &e;
  }
  if (!top) root.fail("robots", "no robot is marked 'root: True'");
  *root_key = top->key;
  std::vector<const RobotEntry*> flat;
  std::set<std::string> on_path, used;
  std::function<void(const RobotEntry&)> visit = [&](const RobotEntry& e) {
    if (!e.composite) {
      if (!used.insert(e.key).second) root.fail("robots." + e.key, "robot appears twice under the root");
      flat.push_back(&e);
      return;
    }
    if (!on_path.insert(e.key).second) root.fail("robots." + e.key + ".robots", "composite robots form a cycle");
    for (const std::string& m : e.members) {
      const auto it = entries.find(m);
      if (it == entries.end()) root.fail("robots." + e.key + ".robots", "unknown robot '" + m + "'");
      visit(it->second);
    }
    on_path.erase(e.key);
  };
  visit(*top);
  return flat;
}

// Atomic robots below an entry, in nesting order. A robot may appear once: besides being
// meaningless, repeats let composites that name a member twice per level expand exponentially.
void flattenEntry(const Reader& root, const std::map<std::string, RobotEntry>& entries, const RobotEntry& e,
                  std::vector<const RobotEntry*>& out, int depth = 0) {
  if (depth > 64) root.fail("robots." + e.key + ".robots", "composite robots form a cycle");
  if (!e.composite) {
    if (std::find(out.begin(), out.end(), &e) != out.end())
      root.fail("robots." + e.key, "robot appears twice below one composite robot");
    out.push_back(&e);
    return;
  }
  for (const std::string& m : e.members) {
    const auto it = entries.find(m);
    if (it == entries.end()) root.fail("robots." + e.key + ".robots", "unknown robot '" + m + "'");
    flattenEntry(root, entries, it->second, out, depth + 1);
  }
}

// Two robots a fibration may map onto each other unchanged: same class, same state layout.
bool sameKind(const AtomicRobot& a, const AtomicRobot& b) {
  return a.model->typeName() == b.model->typeName() && a.space.storageSize() == b.space.storageSize();
}

// Projections that drop DoFs of a robot (its rotation, its arm): the child robot stands on the
// first coordinates of the parent robot, so its space must be the parent's first component(s).
// The X... variants change the last robot of a composite and keep the others.
struct DropRule {
  const char* name;
  bool last_of_composite;
  std::vector<std::string> parent_signature;  ///< components, "R*" any R^n; "..." anything after
  int child_dims;                             ///< -1: as many as the parent's first component
};

const std::vector<DropRule>& dropRules() {
  static const std::vector<DropRule> rules = {
      {"Projection_RNSO2_RN", false, {"R*", "SO2"}, -1},       {"Projection_R3SO2_R3", false, {"R3", "SO2"}, 3},
      {"Projection_XR3SO2_XR3", true, {"R3", "SO2"}, 3},       {"Projection_R3R2SO2_R3", false, {"R3", "R2", "SO2"}, 3},
      {"Projection_XR3R2SO2_XR3", true, {"R3", "R2", "SO2"}, 3}, {"Projection_SE2RN_R2", false, {"R2", "SO2", "..."}, 2},
      {"Projection_XSE2RN_XR2", true, {"R2", "SO2", "..."}, 2},
  };
  return rules;
}

const DropRule* findDropRule(const std::string& name) {
  for (const auto& rule : dropRules())
    if (name == rule.name) return &rule;
  return nullptr;
}

std::vector<std::string> signature(const spaces::Space& space) {
  std::vector<std::string> out;
  for (const auto& c : space.components()) {
    switch (c.kind) {
      case spaces::ComponentKind::Real: out.push_back("R" + std::to_string(c.size)); break;
      case spaces::ComponentKind::SO2: out.push_back("SO2"); break;
      case spaces::ComponentKind::SO3: out.push_back("SO3"); break;
      case spaces::ComponentKind::ReedsShepp: out.push_back("RS"); break;
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : " x ") + p;
  return s;
}

bool matchesSignature(const std::vector<std::string>& sig, const std::vector<std::string>& pattern) {
  std::size_t i = 0;
  for (; i < pattern.size(); ++i) {
    if (pattern[i] == "...") return true;
    if (i >= sig.size()) return false;
    if (pattern[i] == "R*" ? sig[i].rfind('R', 0) != 0 || sig[i] == "RS" : sig[i] != pattern[i]) return false;
  }
  return i == sig.size();
}

void addDropEdge(const Reader& root, const std::map<std::string, RobotEntry>& entries, const std::string& field,
                 const DropRule& rule, engine::FibrationTree& tree, int parent_node, const RobotEntry& parent,
                 const RobotEntry& child, std::map<std::string, int>& node_of) {
  auto fail = [&](const std::string& message) { throw ScenarioError(root.file(), field + ".connection", message); };
  if (node_of.count(child.key)) fail("robot " + child.key + " already is a node of the tree (a cycle or a second parent)");
  std::vector<const RobotEntry*> parent_atoms, child_atoms;
  flattenEntry(root, entries, parent, parent_atoms);
  flattenEntry(root, entries, child, child_atoms);
  if (parent_atoms.size() != child_atoms.size())
    fail(std::string(rule.name) + " maps each robot of " + parent.key + " to one of " + child.key + ", but they have " +
         std::to_string(parent_atoms.size()) + " and " + std::to_string(child_atoms.size()) + " robots");
  if (!rule.last_of_composite && parent_atoms.size() != 1)
    fail(std::string(rule.name) + " takes a single robot; " + parent.key + " holds " + std::to_string(parent_atoms.size()) +
         " (use the X... variant for a composite)");
  std::vector<engine::NodeRobot> robots;
  for (std::size_t a = 0; a < child_atoms.size(); ++a) {
    const engine::NodeRobot& over = tree.node(parent_node).robots[a];
    const AtomicRobot& p = parent_atoms[a]->atomic;
    const AtomicRobot& c = child_atoms[a]->atomic;
    std::vector<int> axes = over.root_axes;
    if (a + 1 < child_atoms.size()) {
      if (!sameKind(p, c))
        fail("robot " + child_atoms[a]->key + " must be the same kind of robot as " + parent_atoms[a]->key +
             " (only the last robot drops DoFs)");
    } else {
      const auto ps = signature(p.space), cs = signature(c.space);
      if (!matchesSignature(ps, rule.parent_signature))
        fail(std::string(rule.name) + " needs a parent robot on " + joined(rule.parent_signature) + "; " +
             parent_atoms[a]->key + " (" + p.model->typeName() + ") lives on " + joined(ps));
      const int dims = rule.child_dims > 0 ? rule.child_dims : p.space.components().front().size;
      if (cs.size() != 1 || cs[0] != "R" + std::to_string(dims))
        fail(std::string(rule.name) + " needs a child robot on R" + std::to_string(dims) + "; " + child_atoms[a]->key + " (" +
             c.model->typeName() + ") lives on " + joined(cs));
      axes.resize(static_cast<std::size_t>(dims));
    }
    robots.push_back({child_atoms[a]->key, c.model, c.space, std::move(axes)});
  }
  const int child_node = tree.addNode(child.key, std::move(robots));
  tree.connect(parent_node, child_node);
  node_of[child.key] = child_node;
}

// Projection_TimeBased: a sequential fibration from a timed robot onto the same robot without
// its time coordinate (the fiber is time).
void addTimeEdge(const Reader& root, const std::string& field, engine::FibrationTree& tree, int parent_node,
                 const RobotEntry& parent, const RobotEntry& child, std::map<std::string, int>& node_of) {
  auto fail = [&](const std::string& message) { throw ScenarioError(root.file(), field + ".connection", message); };
  if (node_of.count(child.key)) fail("robot " + child.key + " already is a node of the tree (a cycle or a second parent)");
  const engine::FibrationNode& node = tree.node(parent_node);
  if (parent.composite || node.robots.size() != 1) fail("the timed robot " + parent.key + " must be a single robot");
  if (child.composite) fail("the untimed robot " + child.key + " must be a single robot");
  const spaces::Space& ps = parent.atomic.space;
  const int time_axis = ps.timeAxis(0);
  if (time_axis < 0) fail("robot " + parent.key + " (" + parent.atomic.model->typeName() + ") has no time coordinate");
  const spaces::Space& cs = child.atomic.space;
  if (cs.isTimed()) fail("robot " + child.key + " has a time coordinate itself");
  auto sig = signature(ps);
  sig.erase(sig.begin() + static_cast<std::ptrdiff_t>(ps.components().size() - 1));  // time comes last
  if (signature(cs) != sig || cs.storageSize() != ps.storageSize() - 1 ||
      child.atomic.model->links().size() != parent.atomic.model->links().size())
    fail("robot " + child.key + " (" + joined(signature(cs)) + ") must be robot " + parent.key + " without its time (" +
         joined(sig) + ")");
  std::vector<int> axes = node.robots[0].root_axes;
  axes.erase(axes.begin() + time_axis);
  const int child_node = tree.addNode(child.key, {{child.key, child.atomic.model, cs, std::move(axes)}});
  tree.connect(parent_node, child_node);
  node_of[child.key] = child_node;
}

// ProjectionTaskSpace: a partial edge from a node of one arm onto a SphereRobot node standing for
// the arm's TCP (forward kinematics down, inverse kinematics up).
void addTaskEdge(const Reader& root, const std::map<std::string, RobotEntry>& entries, const std::string& field,
                 const std::string& frame, engine::FibrationTree& tree, int parent_node, const RobotEntry& parent,
                 const RobotEntry& child, std::map<std::string, int>& node_of) {
  if (node_of.count(child.key))
    throw ScenarioError(root.file(), field + ".connection", "robot " + child.key + " already is a node of the tree");
  const engine::FibrationNode& node = tree.node(parent_node);
  if (parent.composite || node.robots.size() != 1)
    throw ScenarioError(root.file(), field + ".connection", "the arm " + parent.key + " must be a single robot (one arm per task-space edge)");
  if (node.anchor != 0)
    throw ScenarioError(root.file(), field + ".connection", "robot " + parent.key + " is itself below a task-space edge");
  if (child.composite || child.atomic.model->typeName() != "SphereRobot")
    throw ScenarioError(root.file(), field + ".connection", "the TCP robot " + child.key + " must be a SphereRobot");
  std::shared_ptr<const collision::FrameKinematics> kinematics;
  try {
    kinematics = std::make_shared<collision::FrameKinematics>(node.robots[0].model, node.robots[0].space, frame);
  } catch (const std::invalid_argument& err) {
    throw ScenarioError(root.file(), field + (frame == kTaskFrame ? ".connection" : ".frame"), err.what());
  }
  (void)entries;
  const int child_node = tree.addNode(child.key, {{child.key, child.atomic.model, child.atomic.space, {0, 1, 2}}});
  tree.connectPartial(parent_node, child_node,
                      std::make_shared<engine::TaskSpaceMap>(std::vector<engine::TaskArm>{{kinematics, 0}}));
  node_of[child.key] = child_node;
}

// The `projections` section as a fibration tree, read as the original front-end reads it:
// ProjectionMultiRobot with one child is a sequential fibration onto the parent's member of that
// name (or the first member of the same type and size); with two or more children, child k is the
// parent's k-th member (a parallel fibration).
engine::FibrationTree loadProjections(const Reader& root, const std::map<std::string, RobotEntry>& entries,
                                      const Problem& p, const std::string& root_key) {
  engine::FibrationTree tree = p.rootOnlyTree();
  if (!root.has("projections")) return tree;
  const YAML::Node projections = root.node()["projections"];
  if (!projections.IsMap()) root.fail("projections", "expected a map of projections");
  struct Edge {
    std::string field, parent;
    std::vector<std::string> children;
    const DropRule* drop = nullptr;  ///< set for the projections that drop DoFs of a robot
    std::string task_frame;          ///< set for ProjectionTaskSpace: the frame the child stands for
    bool time = false;               ///< Projection_TimeBased: the fiber is the parent's time
  };
  std::vector<Edge> edges;
  for (auto it = projections.begin(); it != projections.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const Reader r(root.file(), it->second, "projections." + key);
    if (!it->second.IsMap()) r.fail("", "expected a map");
    const std::string type = r.text("name");
    Edge e;
    e.field = r.field("");
    e.field.pop_back();  // drop the trailing '.'
    if (type == "ProjectionMultiRobot") {
      e.parent = r.text("parent");
      e.children = r.strings("children");
      if (e.children.empty()) r.fail("children", "a projection needs at least one child");
    } else if (type == "ProjectionSubspace") {
      const auto c = r.strings("connection");
      if (c.size() != 2) r.fail("connection", "expected [parent, child]");
      e.parent = c[0];
      e.children = {c[1]};
    } else if (type == "ProjectionTaskSpace") {
      const auto c = r.strings("connection");
      if (c.size() != 2) r.fail("connection", "expected [arm, tcp]");
      e.parent = c[0];
      e.children = {c[1]};
      e.task_frame = r.has("frame") ? r.text("frame") : std::string(kTaskFrame);
    } else if (type == "Projection_TimeBased") {
      const auto c = r.strings("connection");
      if (c.size() != 2) r.fail("connection", "expected [timed robot, untimed robot]");
      e.parent = c[0];
      e.children = {c[1]};
      e.time = true;
    } else if (const DropRule* rule = findDropRule(type)) {
      const auto c = r.strings("connection");
      if (c.size() != 2) r.fail("connection", "expected [parent, child]");
      e.parent = c[0];
      e.children = {c[1]};
      e.drop = rule;
    } else {
      std::string known = "ProjectionMultiRobot, ProjectionSubspace, ProjectionTaskSpace, Projection_TimeBased";
      for (const auto& rule : dropRules()) known += std::string(", ") + rule.name;
      r.fail("name", "projection type '" + type + "' is not supported by this build (known: " + known + ")");
    }
    for (const std::string& k : e.children)
      if (!entries.count(k)) r.fail("children", "unknown robot '" + k + "'");
    if (!entries.count(e.parent)) r.fail("parent", "unknown robot '" + e.parent + "'");
    edges.push_back(std::move(e));
  }
  std::map<std::string, int> node_of{{root_key, 0}};
  std::vector<bool> done(edges.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (done[i] || !node_of.count(edges[i].parent)) continue;
      const Edge& e = edges[i];
      const RobotEntry& parent = entries.at(e.parent);
      const int parent_node = node_of.at(e.parent);
      if (!e.task_frame.empty()) {
        addTaskEdge(root, entries, e.field, e.task_frame, tree, parent_node, parent, entries.at(e.children[0]), node_of);
        done[i] = true;
        progress = true;
        continue;
      }
      if (e.time) {
        addTimeEdge(root, e.field, tree, parent_node, parent, entries.at(e.children[0]), node_of);
        done[i] = true;
        progress = true;
        continue;
      }
      if (e.drop) {
        addDropEdge(root, entries, e.field, *e.drop, tree, parent_node, parent, entries.at(e.children[0]), node_of);
        done[i] = true;
        progress = true;
        continue;
      }
      if (!parent.composite)
        throw ScenarioError(root.file(), e.field, "parent " + e.parent + " is a single robot: dropping its DoFs needs a projection type this build does not have yet");
      // Where each member of the parent starts among the parent node's robots.
      std::vector<std::size_t> member_start;
      std::vector<std::vector<const RobotEntry*>> member_atoms;
      std::size_t offset = 0;
      for (const std::string& m : parent.members) {
        std::vector<const RobotEntry*> atoms;
        flattenEntry(root, entries, entries.at(m), atoms);
        member_start.push_back(offset);
        offset += atoms.size();
        member_atoms.push_back(std::move(atoms));
      }
      std::set<std::string> siblings;
      for (std::size_t k = 0; k < e.children.size(); ++k) {
        const std::string& child_key = e.children[k];
        if (!siblings.insert(child_key).second)
          throw ScenarioError(root.file(), e.field + ".children", "robot " + child_key + " appears in two branches of the parallel fibration");
        if (node_of.count(child_key))
          throw ScenarioError(root.file(), e.field + ".children", "robot " + child_key + " already is a node of the tree (a cycle or a second parent)");
        std::vector<const RobotEntry*> child_atoms;
        flattenEntry(root, entries, entries.at(child_key), child_atoms);
        std::size_t member = k;
        auto same_shape = [&](std::size_t m) {
          if (member_atoms[m].size() != child_atoms.size()) return false;
          for (std::size_t a = 0; a < child_atoms.size(); ++a)
            if (!sameKind(member_atoms[m][a]->atomic, child_atoms[a]->atomic))
              return false;
          return true;
        };
        if (e.children.size() == 1) {
          member = parent.members.size();
          for (std::size_t m = 0; m < parent.members.size(); ++m)
            if (parent.members[m] == child_key) member = m;
          for (std::size_t m = 0; m < parent.members.size() && member == parent.members.size(); ++m)
            if (same_shape(m)) member = m;
          if (member == parent.members.size())
            throw ScenarioError(root.file(), e.field + ".children", "robot " + child_key + " matches no robot of " + e.parent);
        } else if (k >= parent.members.size()) {
          throw ScenarioError(root.file(), e.field + ".children", e.parent + " has only " + std::to_string(parent.members.size()) + " robots");
        }
        if (!same_shape(member))
          throw ScenarioError(root.file(), e.field + ".children", "robot " + child_key + " does not match " + e.parent + "'s robot " +
                              parent.members[member] + " (incompatible spaces)");
        std::vector<engine::NodeRobot> robots;
        for (std::size_t a = 0; a < child_atoms.size(); ++a) {
          const engine::NodeRobot& over = tree.node(parent_node).robots[member_start[member] + a];
          const AtomicRobot& atom = child_atoms[a]->atomic;
          robots.push_back({child_atoms[a]->key, atom.model, atom.space, over.root_axes});
        }
        const int child_node = tree.addNode(child_key, std::move(robots));
        tree.connect(parent_node, child_node);
        node_of[child_key] = child_node;
      }
      done[i] = true;
      progress = true;
    }
  }
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (!done[i])
      throw ScenarioError(root.file(), edges[i].field + ".parent", "robot " + edges[i].parent + " is not in the tree below the root robot " + root_key);
  try {
    tree.finish(p.space.metric());
  } catch (const engine::TreeError& err) {
    throw ScenarioError(root.file(), "projections", err.what());
  }
  return tree;
}

std::vector<double> readJointConfig(const Reader& problem, const std::string& which, const Problem& p) {
  const Reader r = problem.child(which);
  if (!problem.has(which)) problem.fail(which, "missing required field");
  const std::string type = r.has("type") ? r.text("type") : "joint";
  if (type != "joint" && !(type == "time" && which == "goal"))
    r.fail("type", "unknown " + which + " type '" + type + "' (known: joint, task" + (which == "goal" ? ", time)" : ")"));
  const auto config = r.numbers("config");
  if (static_cast<int>(config.size()) != p.space.dof())
    r.fail("config", "has " + std::to_string(config.size()) + " values, the root robot has " +
                         std::to_string(p.space.dof()) + " DoF");
  std::vector<double> state = p.space.fromConfig(config);
  if (!p.space.satisfiesBounds(state.data())) {
    // Name the first coordinate out of bounds.
    for (int i = 0; i < p.space.storageSize(); ++i)
      if (state[i] < p.space.lowerBound(i) || state[i] > p.space.upperBound(i))
        r.fail("config", "value " + std::to_string(i) + " (" + std::to_string(state[i]) + ") is outside the bounds [" +
                             std::to_string(p.space.lowerBound(i)) + ", " + std::to_string(p.space.upperBound(i)) + "]");
    r.fail("config", "is outside the bounds");
  }
  return state;
}

bool isTaskConfig(const Reader& problem, const std::string& which) {
  const Reader r = problem.child(which);
  return problem.has(which) && r.has("type") && r.text("type") == "task";
}

// `type: task`: TCP targets of the tree's TCP robots, lifted to one valid root state (the
// original's ComputeValidTotalState: up to max_iterations attempts, each lifting every TCP by IK
// and checking the whole root state). The lift is seeded, so a scenario loads the same every time.
struct TaskTargets {
  std::vector<double> state;
  std::shared_ptr<const engine::TaskSpaceMap> map;  ///< all lifted arms, at their root offsets
  std::vector<double> targets;                      ///< their TCP targets, 3 per arm
};

// `time`: the time every timed robot's lift is checked at (NaN: no time coordinates).
TaskTargets liftTask(const Reader& problem, const std::string& which, const Problem& p, std::uint64_t seed,
                     double time = std::numeric_limits<double>::quiet_NaN()) {
  const Reader r = problem.child(which);
  const YAML::Node node = problem.node()[which];
  const std::set<std::string> skip{"type", "time", "time_window", "threshold", "max_iterations"};
  std::vector<engine::TaskArm> arms;
  TaskTargets out;
  std::vector<std::pair<int, std::vector<double>>> lifts;  // partial child node, its target
  std::set<int> given;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (skip.count(key)) continue;
    const Reader robot = r.child(key);
    int child = -1;
    for (int i = 1; i < p.tree.size(); ++i)
      if (p.tree.node(i).name == key && p.tree.partialMap(i)) child = i;
    if (child < 0) r.fail(key, "robot " + key + " is not the TCP robot of a task-space projection (ProjectionTaskSpace)");
    const auto target = robot.numbers("config", 3);
    const auto& space = p.tree.node(child).space;
    for (int k = 0; k < 3; ++k)
      if (!(target[k] >= space.lowerBound(k) && target[k] <= space.upperBound(k)))
        robot.fail("config", "value " + std::to_string(k) + " (" + std::to_string(target[k]) + ") is outside " + key +
                                 "'s limits [" + std::to_string(space.lowerBound(k)) + ", " + std::to_string(space.upperBound(k)) + "]");
    const auto* task = dynamic_cast<const engine::TaskSpaceMap*>(p.tree.partialMap(child));
    const engine::FibrationNode& arm_node = p.tree.node(p.tree.node(child).parent);
    for (const engine::TaskArm& a : task->arms())
      arms.push_back({a.kinematics, arm_node.root_axes[static_cast<std::size_t>(a.parent_offset)]});
    out.targets.insert(out.targets.end(), target.begin(), target.end());
    lifts.push_back({child, target});
    given.insert(child);
  }
  for (int i = 1; i < p.tree.size(); ++i)
    if (p.tree.partialMap(i) && !given.count(i)) r.fail(p.tree.node(i).name, "missing: every TCP robot needs a target");
  const int attempts = static_cast<int>(r.number("max_iterations", 100));
  if (attempts < 1) r.fail("max_iterations", "must be >= 1");
  out.map = std::make_shared<engine::TaskSpaceMap>(arms);
  const auto checker = p.makeChecker();
  collision::CollisionContext ctx;
  spaces::Rng rng(seed);
  std::vector<double> q(static_cast<std::size_t>(p.space.storageSize()));
  int ik_failed = 0, valid = 0;
  std::string last_why;
  // Of the first kValidLifts valid lifts, the one farthest from its joint limits (the smallest
  // distance of a bounded coordinate to its limits, as a share of its range): the first valid
  // lift was often a twisted arm at its limits that no propagation could move through the
  // vertical maze (docs/DESIGN.md).
  constexpr int kValidLifts = 8;
  double best_margin = -1.0;
  auto wraps = [&](int axis) {
    for (const auto& c : p.space.components())
      if (c.kind == spaces::ComponentKind::SO2 && axis >= c.offset && axis < c.offset + c.size) return true;
    return false;
  };
  auto limitMargin = [&](const std::vector<double>& state) {
    double m = 1.0;
    for (const auto& [child, target] : lifts)
      for (int axis : p.tree.partialMap(child)->parentAxes()) {
        const int root_axis = p.tree.node(p.tree.node(child).parent).root_axes[static_cast<std::size_t>(axis)];
        const double lo = p.space.lowerBound(root_axis), hi = p.space.upperBound(root_axis);
        if (!(hi > lo) || !std::isfinite(hi - lo) || wraps(root_axis)) continue;
        const double v = state[static_cast<std::size_t>(root_axis)];
        m = std::min(m, std::min(v - lo, hi - v) / (hi - lo));
      }
    return m;
  };
  for (int attempt = 0; attempt < attempts && valid < kValidLifts; ++attempt) {
    p.space.sampleUniform(rng, q.data());
    for (int g = 0; g < p.space.groupCount(); ++g)  // checked at the time it is asked for, not a random one
      if (const int axis = p.space.timeAxis(g); axis >= 0) q[static_cast<std::size_t>(axis)] = time;
    bool lifted = true;
    for (const auto& [child, target] : lifts) {
      const int parent = p.tree.node(child).parent;
      std::vector<double> arm = p.tree.projectFromRoot(parent, q.data());
      if (!p.tree.partialMap(child)->lift(target.data(), rng, arm.data())) {
        lifted = false;
        break;
      }
      const auto& axes = p.tree.node(parent).root_axes;
      for (std::size_t k = 0; k < axes.size(); ++k) q[static_cast<std::size_t>(axes[k])] = arm[k];
    }
    if (!lifted) {
      ++ik_failed;
      continue;
    }
    last_why = checker->explainInvalid(q.data());
    if (last_why.empty()) {
      ++valid;
      if (const double margin = limitMargin(q); margin > best_margin) {
        best_margin = margin;
        out.state = q;
      }
    }
  }
  if (valid > 0) return out;
  if (ik_failed == attempts)
    problem.fail(which, "no lift reaches the TCP targets (inverse kinematics failed in all " + std::to_string(attempts) +
                   " attempts): out of reach");
  problem.fail(which, "every IK solution of the TCP targets found in " + std::to_string(attempts) +
                         " attempts is in collision or out of bounds (" + std::to_string(attempts - ik_failed) +
                         " solutions; the last: " + last_why + ")");
  return out;
}

// The planners a planner_settings key names: the original's names (FibrationRrt* is Fibration-RRT,
// RRT the flat RRT, ours and OMPL's) or fibtree's own ("rrt", "ompl-rrt", ...).
std::vector<engine::PlannerKind> plannersNamed(const std::string& name) {
  if (name.rfind("FibrationRrt", 0) == 0) return {engine::PlannerKind::FibrationRrt};
  if (name == "RRT") return {engine::PlannerKind::Rrt, engine::PlannerKind::OmplRrt};
  if (const auto kind = engine::parsePlanner(name)) return {*kind};
  return {};
}

void loadPlannerSettings(const Reader& root, Problem& problem) {
  if (!root.has("planner_settings")) return;
  const YAML::Node settings = root.node()["planner_settings"];
  if (!settings.IsMap()) root.fail("planner_settings", "expected a map of planner names");
  static const char* const kKeys[] = {"range", "goal_bias", "goal_mode", "selector_function_type", "use_section_search"};
  for (auto it = settings.begin(); it != settings.end(); ++it) {
    const std::string name = it->first.as<std::string>();
    const Reader r(root.file(), it->second, "planner_settings." + name);
    const std::vector<engine::PlannerKind> kinds = plannersNamed(name);
    if (kinds.empty()) {
      std::string known = "FibrationRrt..., RRT";
      for (const std::string& n : engine::plannerNames()) known += ", " + n;
      root.fail("planner_settings." + name, "unknown planner '" + name + "' (known: " + known + ")");
    }
    if (!it->second.IsMap()) root.fail("planner_settings." + name, "expected a map of settings");
    for (auto key = it->second.begin(); key != it->second.end(); ++key) {
      const std::string k = key->first.as<std::string>();
      if (std::find(std::begin(kKeys), std::end(kKeys), k) == std::end(kKeys))
        r.fail(k, "unknown setting (known: range, goal_bias, goal_mode, selector_function_type, use_section_search)");
    }
    engine::ScenarioPlannerOverrides o;
    if (r.has("range")) {
      o.range = r.number("range");
      if (!(*o.range > 0)) r.fail("range", "must be > 0");
    }
    if (r.has("goal_bias")) {
      o.goal_bias = r.number("goal_bias");
      if (!(*o.goal_bias >= 0 && *o.goal_bias <= 1)) r.fail("goal_bias", "must be in [0, 1]");
    }
    if (r.has("goal_mode")) {
      o.goal_mode = engine::parseGoalMode(r.text("goal_mode"));
      if (!o.goal_mode) r.fail("goal_mode", "expected top-down or bottom-up");
    }
    if (r.has("selector_function_type")) {
      o.selector = engine::parseSelector(r.text("selector_function_type"));
      if (!o.selector) r.fail("selector_function_type", "expected exponential, uniform or last_level");
    }
    if (r.has("use_section_search")) o.section_search = r.flag("use_section_search", true);
    for (engine::PlannerKind kind : kinds) problem.planner_overrides[kind] = o;
  }
}

Problem loadNode(const YAML::Node& doc, const std::string& file, const LoadOptions& options) {
  const Reader root(file, doc, "");
  if (!doc.IsMap()) throw ScenarioError(file, "(document)", "expected a YAML map with robots, obstacles and problem");
  Problem p;
  p.source = file;
  p.name = root.has("name") ? root.text("name") : fs::path(file).stem().string();

  auto world = std::make_shared<collision::World>();
  loadObstacles(root, *world, options.data_dir);
  p.world = world;

  const auto entries = loadRobots(root, options.data_dir);
  std::string root_key;
  const auto flat = flattenRoot(root, entries, &root_key);
  int config_offset = 0;
  for (std::size_t g = 0; g < flat.size(); ++g) {
    const AtomicRobot& a = flat[g]->atomic;
    engine::RobotInstance inst{a.key, a.model, a.space, p.space.storageSize(), config_offset, {}, {}};
    inst.tcp_lower = a.tcp_lower;  // task-rrt's sampling box (the authors' RRTtask: joint space without one)
    inst.tcp_upper = a.tcp_upper;
    p.space.append(a.space, static_cast<int>(g));
    config_offset += a.space.dof();
    p.robots.push_back(inst);
  }
  // Each limit's difference may be finite while the extent over several axes is not (its squares
  // overflow); the extents set the check step, so they must be finite.
  bool finite_extents = std::isfinite(p.space.maxExtent());
  for (double e : p.space.groupExtents()) finite_extents = finite_extents && std::isfinite(e);
  if (!finite_extents) root.fail("robots", "the robots' limits are too far apart: the space's extent overflows");

  if (!root.has("problem")) root.fail("problem", "missing required field");
  const Reader problem = root.child("problem");
  const Reader goal = problem.child("goal");
  const bool time_goal = problem.has("goal") && goal.has("type") && goal.text("type") == "time";
  const bool task_start = isTaskConfig(problem, "start");
  const bool task_goal = isTaskConfig(problem, "goal") || (time_goal && !goal.has("config"));
  // The timed robot (the first with a time coordinate): its time is the start's and the goal's.
  int timed_group = -1;
  for (int g = 0; g < p.space.groupCount() && timed_group < 0; ++g)
    if (p.space.timeAxis(g) >= 0) timed_group = g;
  const int time_axis = timed_group >= 0 ? p.space.timeAxis(timed_group) : -1;
  if (time_goal && time_axis < 0) goal.fail("type", "a time goal needs a robot with a time coordinate (a TimeBased... robot)");
  const double max_time = time_axis >= 0 ? p.space.upperBound(time_axis) : 0.0;
  double start_time = std::numeric_limits<double>::quiet_NaN();
  if (time_axis >= 0) {
    const Reader start = problem.child("start");
    start_time = start.number("time", 0.0);
    if (!(start_time >= 0 && start_time <= max_time))
      start.fail("time", "must be in [0, max_time = " + std::to_string(max_time) + "]");
  }
  // A time goal is checked at the end of its window: [earliest arrival, time_window[1] or max_time].
  double window_end = max_time;
  std::optional<double> window_begin;
  if (time_goal && goal.has("time_window")) {
    const auto w = goal.numbers("time_window", 2);
    if (!(w[0] <= w[1])) goal.fail("time_window", "the window's end must not be before its beginning");
    if (!(w[1] <= max_time)) goal.fail("time_window", "ends after max_time = " + std::to_string(max_time));
    window_begin = w[0];
    window_end = w[1];
  }
  if (!task_start) {
    p.start = readJointConfig(problem, "start", p);
    if (time_axis >= 0 && problem.child("start").has("time")) p.start[static_cast<std::size_t>(time_axis)] = start_time;
  }
  if (!task_goal) {
    p.goal = readJointConfig(problem, "goal", p);
    if (time_goal) p.goal[static_cast<std::size_t>(time_axis)] = window_end;
  }
  p.goal_threshold = goal.number("threshold", 0.0);
  if (!(p.goal_threshold >= 0)) goal.fail("threshold", "must be >= 0");
  loadPlannerSettings(root, p);
  p.tree = loadProjections(root, entries, p, root_key);
  if (task_start) p.start = liftTask(problem, "start", p, 1, start_time).state;
  if (task_goal) {
    TaskTargets lifted = liftTask(problem, "goal", p, 2, window_end);
    p.goal = std::move(lifted.state);
    p.goal_map = std::move(lifted.map);
    p.goal_task = std::move(lifted.targets);
  }
  if (time_goal) {
    // The earliest arrival, a lower bound: the distance to the goal region (configuration, or
    // TCPs, less the threshold) at full speed, a TCP moving at most `sweep` per unit of
    // configuration (RobotModel::linkSweep).
    const double v_max = p.space.maxVelocity(timed_group);
    const double t_start = p.start[static_cast<std::size_t>(time_axis)];
    double distance = 0.0, per_config = 1.0;
    if (p.goal_map) {
      p.goal_time_axis = -1;  // goalDistance without the window
      distance = p.goalDistance(p.start.data());
      const auto& model = *p.robots[static_cast<std::size_t>(timed_group)].model;
      per_config = 0.0;
      for (std::size_t l = 0; l < model.links().size(); ++l) per_config = std::max(per_config, model.linkSweep(l));
    } else {
      distance = p.space.configDistance(p.start.data(), p.goal.data(), timed_group);
    }
    const double earliest = t_start + std::max(0.0, distance - p.goal_threshold) / (v_max * std::max(per_config, 1e-12));
    if (window_end < earliest) {
      const std::string why = "the goal's time window ends at " + std::to_string(window_end) +
                              " s, before the earliest arrival at " + std::to_string(earliest) + " s (distance " +
                              std::to_string(distance) + " to the goal, less its threshold, at max_velocity " +
                              std::to_string(v_max) + ")";
      if (goal.has("time_window")) goal.fail("time_window", why);
      root.fail("robots." + p.robots[static_cast<std::size_t>(timed_group)].name + ".max_time", why);
    }
    p.goal_time_axis = time_axis;
    p.goal_time_min = std::max(earliest, window_begin.value_or(earliest));
    p.goal_time_max = window_end;
  }

  // Start and goal must be valid states: name the field and what is wrong.
  const auto checker = p.makeChecker();
  for (const char* which : {"start", "goal"}) {
    const auto& state = std::string(which) == "start" ? p.start : p.goal;
    const std::string why = checker->explainInvalid(state.data());
    if (!why.empty()) problem.child(which).fail("config", why);
  }
  return p;
}

}  // namespace

Problem loadText(const std::string& yaml, const std::string& source, const LoadOptions& options) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
  try {
    return loadNode(doc, source, options);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, "line " + std::to_string(e.mark.line + 1), e.msg);
  } catch (const spaces::SpaceError& e) {
    throw ScenarioError(source, "robots", e.what());
  }
}

Problem loadFile(const std::string& path, const LoadOptions& options) {
  std::string text;
  try {
    text = detail::readTextFile(path);
  } catch (const detail::ImportError& e) {
    throw ScenarioError(path, "(file)", std::string("cannot read the scenario file: ") + e.what());
  }
  return loadText(text, path, options);
}

}  // namespace fibtree::scenarios
