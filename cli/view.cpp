#include "view.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string_view>
#include <unordered_map>

#include "fibtree/engine/planner.hpp"
#include "output_error.hpp"
#include "report.hpp"
#include "view_assets.hpp"

namespace fibtree::cli {
namespace {

void addVertex(TriangleMesh& m, double x, double y, double z) {
  m.positions.insert(m.positions.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
}
void addTriangle(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// A latitude-longitude ball of `radius` whose upper half is lifted by `half_length` and lower half
// lowered by it: a sphere at 0, a capsule along z otherwise.
TriangleMesh ballMesh(double radius, double half_length, int rings, int segments) {
  TriangleMesh m;
  for (int i = 0; i <= rings; ++i) {
    const double polar = std::numbers::pi * i / rings;
    const double z = radius * std::cos(polar) + (i <= rings / 2 ? half_length : -half_length);
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * std::numbers::pi * j / segments;
      addVertex(m, radius * std::sin(polar) * std::cos(a), radius * std::sin(polar) * std::sin(a), z);
    }
    if (half_length > 0 && i == rings / 2) {  // the equator twice: the cylinder between the caps
      for (int j = 0; j < segments; ++j) {
        const double a = 2 * std::numbers::pi * j / segments;
        addVertex(m, radius * std::cos(a), radius * std::sin(a), -half_length);
      }
    }
  }
  const int rows = static_cast<int>(m.positions.size() / 3) / segments - 1;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < segments; ++j) {
      const auto a = static_cast<std::uint32_t>(i * segments + j);
      const auto b = static_cast<std::uint32_t>(i * segments + (j + 1) % segments);
      const auto c = a + static_cast<std::uint32_t>(segments), d = b + static_cast<std::uint32_t>(segments);
      addTriangle(m, a, c, b);
      addTriangle(m, b, c, d);
    }
  return m;
}

TriangleMesh cylinderMesh(double radius, double length, int segments) {
  TriangleMesh m;
  const double h = length / 2;
  for (double z : {-h, h})
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * std::numbers::pi * j / segments;
      addVertex(m, radius * std::cos(a), radius * std::sin(a), z);
    }
  addVertex(m, 0, 0, -h);
  addVertex(m, 0, 0, h);
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t j = 0; j < n; ++j) {
    const std::uint32_t k = (j + 1) % n;
    addTriangle(m, j, k, n + j);
    addTriangle(m, k, n + k, n + j);
    addTriangle(m, 2 * n, k, j);
    addTriangle(m, 2 * n + 1, n + j, n + k);
  }
  return m;
}

TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = size / 2;
  for (int i = 0; i < 8; ++i) addVertex(m, i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  static constexpr std::uint32_t kFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : kFaces) addTriangle(m, f[0], f[1], f[2]);
  return m;
}

}  // namespace

TriangleMesh triangulate(const collision::Shape& shape) {
  using Type = collision::Shape::Type;
  switch (shape.type) {
    case Type::Box: return boxMesh(shape.box_size);
    case Type::Cylinder: return cylinderMesh(shape.radius, shape.length, 32);
    case Type::Sphere: return ballMesh(shape.radius, 0.0, 12, 24);
    case Type::Capsule: return ballMesh(shape.radius, shape.length / 2, 12, 24);
    case Type::Mesh: {
      TriangleMesh m;
      for (const auto& v : shape.vertices) addVertex(m, v.x(), v.y(), v.z());
      for (const auto& t : shape.triangles)
        addTriangle(m, static_cast<std::uint32_t>(t.x()), static_cast<std::uint32_t>(t.y()),
                    static_cast<std::uint32_t>(t.z()));
      return m;
    }
  }
  return {};
}

namespace {

std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const std::uint32_t n = (std::uint32_t{p[i]} << 16) | (i + 1 < bytes ? std::uint32_t{p[i + 1]} << 8 : 0u) |
                            (i + 2 < bytes ? std::uint32_t{p[i + 2]} : 0u);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes ? kDigits[n & 63] : '=';
  }
  return out;
}
template <typename T>
std::string base64(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

// Distinct meshes, stored once: links of robots that share a model (or equal shapes) share one.
class MeshTable {
 public:
  int add(const collision::Shape& shape) {
    TriangleMesh m = triangulate(shape);
    std::string key(reinterpret_cast<const char*>(m.positions.data()), m.positions.size() * sizeof(float));
    key.append(reinterpret_cast<const char*>(m.indices.data()), m.indices.size() * sizeof(std::uint32_t));
    const auto [it, fresh] = index_.try_emplace(std::move(key), static_cast<int>(meshes_.size()));
    if (fresh) meshes_.push_back(std::move(m));
    return it->second;
  }
  nlohmann::json json() const {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& m : meshes_) out.push_back({{"positions", base64(m.positions)}, {"indices", base64(m.indices)}});
    return out;
  }
  int size() const { return static_cast<int>(meshes_.size()); }

 private:
  std::unordered_map<std::string, int> index_;
  std::vector<TriangleMesh> meshes_;
};

void appendPose(std::vector<float>& out, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  out.insert(out.end(), {static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(t.z()),
                         static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
                         static_cast<float>(q.w())});
}

// Every link of every robot (robots in scenario order, links in model order) at a root state.
void appendLinkPoses(const engine::Problem& problem, const std::vector<double>& state, std::vector<float>& out) {
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& robot : problem.robots) {
    poses.resize(robot.model->links().size());
    robot.model->linkPoses(state.data() + robot.state_offset, poses.data());
    for (const auto& p : poses) appendPose(out, p);
  }
}

// Robot colours: well-separated hues that stay readable on the light background.
std::string robotColour(std::size_t r) {
  static constexpr const char* kPalette[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#17becf",
                                             "#e377c2", "#8c564b", "#bcbd22", "#393b79", "#637939", "#843c39"};
  return kPalette[r % std::size(kPalette)];
}

std::string nodeColour(std::size_t n) {
  static constexpr const char* kPalette[] = {"#444444", "#e6550d", "#3182bd", "#31a354", "#756bb1", "#de2d26",
                                             "#636363", "#fd8d3c", "#6baed6", "#74c476", "#9e9ac8", "#fc9272"};
  return kPalette[n % std::size(kPalette)];
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON inside <script>: "</" would end the element early, so it is written as the JSON escape "<\/".
std::string scriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size() + 16);
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

template <typename T>
T field(const nlohmann::json& j, const char* key, T fallback) {
  if (!j.contains(key)) return fallback;
  try {
    return j[key].get<T>();
  } catch (const nlohmann::json::exception&) {
    return fallback;
  }
}

// The search trees of a result, projected onto the robots' positions: per node, one point per
// (vertex, robot of the node) and one segment per (edge, robot). Thinned evenly to `budget` bytes.
struct TreeLayer {
  nlohmann::json json = nlohmann::json::array();
  std::size_t shown = 0, total = 0;
  bool capped = false;
};

TreeLayer searchTreeLayer(const engine::Problem& problem, const nlohmann::json& result, const std::string& file,
                          std::size_t budget) {
  if (!result.contains("search_trees") || !result["search_trees"].is_array())
    throw InputError(file + ": search_trees: missing; solve with --save-trees N to keep the search trees in the result");
  const std::string tree_name = field<std::string>(result, "tree", "scenario");
  const std::string planner = field<std::string>(result, "planner", "fibration-rrt");
  const auto choice = planner == "fibration-rrt" ? engine::parseTreeChoice(tree_name) : engine::TreeChoice::None;
  if (!choice) throw InputError(file + ": tree: unknown tree '" + tree_name + "'");
  const engine::FibrationTree tree = engine::buildTree(problem, *choice);

  struct Parsed {
    int node;
    std::vector<std::vector<double>> states;  // node storage layout
    std::vector<std::int64_t> parents;
    std::uint64_t total_in_solve = 0;
  };
  std::vector<Parsed> parsed;
  std::size_t points_total = 0;
  const auto& trees = result["search_trees"];
  for (std::size_t t = 0; t < trees.size(); ++t) {
    const std::string where = file + ": search_trees[" + std::to_string(t) + "]";
    const auto& j = trees[t];
    Parsed p;
    p.node = j.is_object() ? field<int>(j, "node", -1) : -1;
    p.total_in_solve = j.is_object() ? field<std::uint64_t>(j, "total_vertices", 0) : 0;
    if (p.node < 0 || p.node >= tree.size())
      throw InputError(where + ".node: not a node of the " + tree_name + " tree (" + std::to_string(tree.size()) + " nodes)");
    const engine::FibrationNode& node = tree.node(p.node);
    if (!j.contains("states") || !j["states"].is_array() || !j.contains("parents") || !j["parents"].is_array() ||
        j["parents"].size() != j["states"].size())
      throw InputError(where + ".states: expected lists 'states' and 'parents' of equal length");
    for (std::size_t v = 0; v < j["states"].size(); ++v) {
      const auto& c = j["states"][v];
      if (!c.is_array() || static_cast<int>(c.size()) != node.space.dof())
        throw InputError(where + ".states[" + std::to_string(v) + "]: expected " + std::to_string(node.space.dof()) +
                         " numbers (node " + node.name + ")");
      std::vector<double> config;
      for (const auto& x : c) {
        if (!x.is_number()) throw InputError(where + ".states[" + std::to_string(v) + "]: expected numbers");
        config.push_back(x.get<double>());
      }
      p.states.push_back(node.space.fromConfig(config));
      const auto& up = j["parents"][v];
      const std::int64_t parent = up.is_number_integer() ? up.get<std::int64_t>() : -2;
      if (parent < -1 || parent >= static_cast<std::int64_t>(v))
        throw InputError(where + ".parents[" + std::to_string(v) + "]: expected -1 or an earlier vertex");
      p.parents.push_back(parent);
    }
    points_total += p.states.size() * node.robots.size();
    parsed.push_back(std::move(p));
  }

  TreeLayer layer;
  // A point costs 12 bytes and its edge 24, as float32 in base64 (x 4/3).
  const std::size_t bytes_per_point = (12 + 24) * 4 / 3;
  const std::size_t stride = std::max<std::size_t>(1, (points_total * bytes_per_point + budget - 1) / std::max<std::size_t>(budget, 1));
  layer.capped = stride > 1;
  for (const Parsed& p : parsed) {
    const engine::FibrationNode& node = tree.node(p.node);
    std::vector<float> points, edges;
    auto position = [&](std::size_t v, std::size_t r) {
      return node.robots[r].model->basePosition(p.states[v].data() + node.state_offsets[r]);
    };
    for (std::size_t v = 0; v < p.states.size(); ++v) {
      layer.total += node.robots.size();
      if (v % stride != 0) continue;
      // The edge runs to the nearest ancestor that is drawn as well.
      std::int64_t up = p.parents[v];
      while (up >= 0 && static_cast<std::size_t>(up) % stride != 0) up = p.parents[static_cast<std::size_t>(up)];
      for (std::size_t r = 0; r < node.robots.size(); ++r) {
        const Eigen::Vector3d a = position(v, r);
        points.insert(points.end(), {static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z())});
        ++layer.shown;
        if (up < 0) continue;
        const Eigen::Vector3d b = position(static_cast<std::size_t>(up), r);
        edges.insert(edges.end(), {static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z()),
                                   static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z())});
      }
    }
    layer.json.push_back({{"node", p.node}, {"name", node.name}, {"colour", nodeColour(static_cast<std::size_t>(p.node))},
                          {"vertices_in_result", p.states.size()}, {"vertices_in_solve", std::max<std::uint64_t>(p.total_in_solve, p.states.size())},
                          {"points", base64(points)}, {"edges", base64(edges)}});
  }
  return layer;
}

void writeFileAtomically(const std::string& text, const std::string& out_file) {
  const std::filesystem::path target(out_file);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::string tmp_name = target.filename().string();
  tmp_name.insert(0, 1, '.').append(".XXXXXX");
  std::string tmp = (dir / tmp_name).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw OutputError(out_file + ": (file): cannot create the page in " + dir.string() + ": " + std::strerror(errno));
  ::close(fd);
  bool ok = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    ok = static_cast<bool>(out);
  }
  std::error_code ec;
  if (ok) std::filesystem::permissions(tmp, std::filesystem::perms(0644), ec);
  if (ok) std::filesystem::rename(tmp, target, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmp, ec);
    throw OutputError(out_file + ": (file): cannot write the page");
  }
}

// Replaces the one occurrence of `marker` in `page` by `text` (the page template's slots).
void fill(std::string& page, std::string_view marker, const std::string& text) {
  const auto at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("view page template lacks " + std::string(marker));
  page.replace(at, marker.size(), text);
}

}  // namespace

ViewSummary writeViewPage(const engine::Problem& problem, const nlohmann::json& result, const ViewOptions& options,
                          const std::string& out_file) {
  const std::string& file = options.result_file;
  requireSameScenario(result, problem, file);
  const std::vector<std::vector<double>> path = resultPath(result, problem, file);
  if (options.frames < 2) throw InputError("--frames: must be at least 2");

  ViewSummary summary;
  MeshTable meshes;
  nlohmann::json data;
  data["scenario"] = problem.name;
  data["scenario_argument"] = field<std::string>(result, "scenario", problem.name);
  data["source"] = problem.source;
  data["result_file"] = file;
  for (const char* key : {"planner", "status", "tree"}) data[key] = field<std::string>(result, key, "");
  for (const char* key : {"time_s", "path_length", "goal_distance"}) data[key] = field<double>(result, key, 0.0);
  for (const char* key : {"seed", "threads", "iterations", "vertices", "collision_checks"})
    data[key] = field<std::uint64_t>(result, key, 0);
  data["solved"] = field<bool>(result, "solved", false);
  data["path_states"] = path.size();
  data["nodes"] = result.contains("nodes") && result["nodes"].is_array() ? result["nodes"] : nlohmann::json::array();

  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& o : problem.world->obstacles()) {
    std::vector<float> pose;
    appendPose(pose, o.pose);
    obstacles.push_back({{"name", o.name}, {"mesh", meshes.add(o.shape)}, {"pose", pose}});
  }
  data["obstacles"] = obstacles;

  nlohmann::json robots = nlohmann::json::array();
  for (std::size_t r = 0; r < problem.robots.size(); ++r) {
    const auto& robot = problem.robots[r];
    nlohmann::json links = nlohmann::json::array();
    for (const auto& link : robot.model->links()) links.push_back({{"name", link.name}, {"mesh", meshes.add(link.shape)}});
    summary.links += static_cast<int>(robot.model->links().size());
    robots.push_back({{"name", robot.name}, {"type", robot.model->typeName()}, {"colour", robotColour(r)}, {"links", links}});
  }

  // Poses per frame: every link, 7 floats (position, quaternion x y z w); the robot frames'
  // origins as well, for the trails.
  const std::vector<std::vector<double>> states = evenlySpacedStates(problem, path, options.frames);
  std::vector<float> poses, bases;
  poses.reserve(states.size() * static_cast<std::size_t>(summary.links) * 7);
  for (const auto& q : states) {
    appendLinkPoses(problem, q, poses);
    for (const auto& robot : problem.robots) {
      const Eigen::Vector3d b = robot.model->basePosition(q.data() + robot.state_offset);
      bases.insert(bases.end(), {static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z())});
    }
  }
  std::vector<float> goal_poses, start_poses;
  appendLinkPoses(problem, problem.goal, goal_poses);
  appendLinkPoses(problem, problem.start, start_poses);
  data["robots"] = robots;
  data["frames"] = states.size();
  data["links"] = summary.links;
  data["poses"] = base64(poses);
  data["bases"] = base64(bases);
  data["goal_poses"] = base64(goal_poses);
  data["start_poses"] = base64(start_poses);
  data["goal_threshold"] = problem.goal_threshold;
  data["meshes"] = meshes.json();
  data["max_bytes"] = options.max_bytes;

  std::string page(view_assets::pageTemplate());
  fill(page, "@TITLE@", htmlEscape(problem.name + " - fibtree view"));
  fill(page, "/*@THREE@*/", std::string(view_assets::threeMinJs()));
  fill(page, "/*@ORBIT_CONTROLS@*/", std::string(view_assets::orbitControlsJs()));

  if (options.search_trees) {
    const std::string without_trees = scriptSafe(data.dump());
    const std::size_t used = page.size() + without_trees.size();
    const std::size_t budget = options.max_bytes > used + 4096 ? options.max_bytes - used - 4096 : 1;
    TreeLayer layer = searchTreeLayer(problem, result, file, budget);
    data["trees"] = std::move(layer.json);
    data["trees_capped"] = layer.capped;
    data["tree_points_shown"] = layer.shown;
    data["tree_points_total"] = layer.total;
    summary.tree_vertices_shown = layer.shown;
    summary.tree_vertices_total = layer.total;
    summary.capped = layer.capped;
  }
  fill(page, "/*@DATA@*/", scriptSafe(data.dump()));
  summary.frames = static_cast<int>(states.size());
  summary.meshes = meshes.size();
  summary.bytes = page.size();
  writeFileAtomically(page, out_file);
  return summary;
}

}  // namespace fibtree::cli
