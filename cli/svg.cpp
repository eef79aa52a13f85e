// SVG output: the top-down scene picture (svg.hpp) and the success graph (success_graph.hpp).
// Both are written by hand as plain SVG 1.1 so that no plotting tool is needed; coordinates are
// mapped to pixels here (y flipped), so text is never drawn through a mirroring transform.
#include "svg.hpp"
#include "output_error.hpp"

#include <filesystem>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "report.hpp"
#include "stats.hpp"
#include "success_graph.hpp"

namespace fibtree::cli {

namespace {

using Vec2 = Eigen::Vector2d;

// Tableau-10: distinct, readable on white, and the order most plots use.
constexpr std::array<const char*, 10> kPalette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                                  "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

const char* colour(std::size_t i) { return kPalette[i % kPalette.size()]; }

std::string escapeXml(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0 text; drop them.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

/// Pixel coordinates with two decimals: plenty for a picture, and keeps files small.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// A tick label: short, without trailing zeros ("0.5", "10", "0.001").
std::string label(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// 1, 2 or 5 times a power of ten, close to range / target.
double niceStep(double range, int target) {
  const double raw = range / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}

/// Multiples of `step` within [lo, hi], by index so that rounding cannot drop the last one.
std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  const double eps = 1e-9 * step;
  for (auto i = static_cast<long long>(std::ceil((lo - eps) / step)); i * step <= hi + eps; ++i) out.push_back(i * step);
  return out;
}

void writeFile(const std::string& text, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw OutputError(path + ": cannot write the SVG file");
  out << text;
  out.flush();
  if (!out) throw OutputError(path + ": cannot write the SVG file");
}

void beginSvg(std::ostringstream& s, double width, double height) {
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << px(width) << "\" height=\"" << px(height)
    << "\" viewBox=\"0 0 " << px(width) << " " << px(height) << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << px(width) << "\" height=\"" << px(height) << "\" fill=\"white\"/>\n";
}

// ---- the view: an orthographic projection along one world axis ---------------------------------

/// World points to picture coordinates (right, up), before scaling to pixels. Side views keep z up;
/// the tick labels show world coordinates (`right_sign` = -1: they decrease to the right).
struct Projection {
  Eigen::Vector3d right = Eigen::Vector3d::UnitX(), up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d toward_camera = Eigen::Vector3d::UnitZ();
  double right_sign = 1.0, up_sign = 1.0;
  const char* right_axis = "x";
  const char* up_axis = "y";
  const char* name = "+z";
  Vec2 operator()(const Eigen::Vector3d& p) const { return {right.dot(p), up.dot(p)}; }
  bool fromAbove() const { return std::abs(toward_camera.z()) > 0.5; }
};

Projection projectionFrom(ViewFrom from) {
  using V = Eigen::Vector3d;
  Projection p;
  auto set = [&p](V right, V up, V toward, double rs, double us, const char* ra, const char* ua, const char* name) {
    p.right = right, p.up = up, p.toward_camera = toward, p.right_sign = rs, p.up_sign = us;
    p.right_axis = ra, p.up_axis = ua, p.name = name;
  };
  switch (from) {
    case ViewFrom::Auto:
    case ViewFrom::PlusZ: break;
    case ViewFrom::MinusZ: set(-V::UnitX(), V::UnitY(), -V::UnitZ(), -1, 1, "x", "y", "-z"); break;
    case ViewFrom::PlusX: set(V::UnitY(), V::UnitZ(), V::UnitX(), 1, 1, "y", "z", "+x"); break;
    case ViewFrom::MinusX: set(-V::UnitY(), V::UnitZ(), -V::UnitX(), -1, 1, "y", "z", "-x"); break;
    case ViewFrom::PlusY: set(-V::UnitX(), V::UnitZ(), V::UnitY(), -1, 1, "x", "z", "+y"); break;
    case ViewFrom::MinusY: set(V::UnitX(), V::UnitZ(), -V::UnitY(), 1, 1, "x", "z", "-y"); break;
  }
  return p;
}

// ---- footprints: what a shape covers in the view ------------------------------------------------

struct Footprint {
  enum class Kind { Circle, Polygon, Triangles };
  Kind kind = Kind::Polygon;
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  std::vector<Vec2> points;  ///< polygon outline, or 3 points per triangle

  void bounds(Vec2& lo, Vec2& hi) const {
    if (kind == Kind::Circle) {
      lo = lo.cwiseMin(centre - Vec2::Constant(radius));
      hi = hi.cwiseMax(centre + Vec2::Constant(radius));
      return;
    }
    for (const Vec2& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
};

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Convex hull, counter-clockwise (monotone chain).
std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

constexpr int kCircleSamples = 32;
// Above this, a mesh is drawn as its projected hull: every triangle would bloat the file.
constexpr std::size_t kMaxDrawnTriangles = 20000;

/// Points of the circle of `radius` about `centre` in the plane spanned by e1, e2, projected.
void addCircle(std::vector<Vec2>& out, const Projection& proj, const Eigen::Vector3d& centre, const Eigen::Vector3d& e1,
               const Eigen::Vector3d& e2, double radius) {
  for (int i = 0; i < kCircleSamples; ++i) {
    const double u = 2.0 * std::numbers::pi * i / kCircleSamples;
    out.push_back(proj(centre + radius * (std::cos(u) * e1 + std::sin(u) * e2)));
  }
}

Footprint footprint(const collision::Shape& shape, const Eigen::Isometry3d& pose, const Projection& proj) {
  using Type = collision::Shape::Type;
  Footprint f;
  const Eigen::Vector3d origin = pose.translation();
  const Eigen::Vector3d axis = pose.linear().col(2);
  switch (shape.type) {
    case Type::Sphere:
      f.kind = Footprint::Kind::Circle;
      f.centre = proj(origin);
      f.radius = shape.radius;
      return f;
    case Type::Cylinder:
    case Type::Capsule: {
      // Seen along its axis (the usual disk robot or pillar from above): exactly a circle.
      if (std::abs(axis.dot(proj.toward_camera)) > 0.9999) {
        f.kind = Footprint::Kind::Circle;
        f.centre = proj(origin);
        f.radius = shape.radius;
        return f;
      }
      std::vector<Vec2> pts;
      const Eigen::Vector3d a = origin - 0.5 * shape.length * axis, b = origin + 0.5 * shape.length * axis;
      if (shape.type == Type::Cylinder) {
        const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
        addCircle(pts, proj, a, e1, e2, shape.radius);
        addCircle(pts, proj, b, e1, e2, shape.radius);
      } else {  // a capsule's end spheres project to discs
        addCircle(pts, proj, a, proj.right, proj.up, shape.radius);
        addCircle(pts, proj, b, proj.right, proj.up, shape.radius);
      }
      f.points = convexHull(std::move(pts));
      return f;
    }
    case Type::Box: {
      std::vector<Vec2> pts;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
        pts.push_back(proj(pose * corner.cwiseProduct(shape.box_size)));
      }
      f.points = convexHull(std::move(pts));
      return f;
    }
    case Type::Mesh: {
      if (shape.triangles.size() <= kMaxDrawnTriangles) {
        f.kind = Footprint::Kind::Triangles;
        for (const auto& t : shape.triangles)
          for (int k = 0; k < 3; ++k) f.points.push_back(proj(pose * shape.vertices[t[k]]));
        return f;
      }
      std::vector<Vec2> pts;
      for (const auto& v : shape.vertices) pts.push_back(proj(pose * v));
      f.points = convexHull(std::move(pts));
      return f;
    }
  }
  return f;
}

/// World (x, y) to pixels: y grows up in the world and down on screen.
struct View {
  double xmin = 0, ymax = 0, scale = 1, left = 0, top = 0;
  Vec2 operator()(const Vec2& w) const { return {left + (w.x() - xmin) * scale, top + (ymax - w.y()) * scale}; }
};

void drawFootprint(std::ostringstream& s, const Footprint& f, const View& view, const std::string& style) {
  switch (f.kind) {
    case Footprint::Kind::Circle: {
      const Vec2 c = view(f.centre);
      s << "<circle cx=\"" << px(c.x()) << "\" cy=\"" << px(c.y()) << "\" r=\"" << px(f.radius * view.scale) << "\" "
        << style << "/>\n";
      return;
    }
    case Footprint::Kind::Polygon: {
      if (f.points.size() < 2) return;
      s << "<polygon points=\"";
      for (std::size_t i = 0; i < f.points.size(); ++i) {
        const Vec2 p = view(f.points[i]);
        s << (i ? " " : "") << px(p.x()) << "," << px(p.y());
      }
      s << "\" " << style << "/>\n";
      return;
    }
    case Footprint::Kind::Triangles: {
      // One path for the whole mesh; with the stroke off the union of triangles reads as the outline.
      s << "<path d=\"";
      for (std::size_t i = 0; i + 2 < f.points.size(); i += 3) {
        const Vec2 a = view(f.points[i]), b = view(f.points[i + 1]), c = view(f.points[i + 2]);
        s << "M" << px(a.x()) << " " << px(a.y()) << "L" << px(b.x()) << " " << px(b.y()) << "L" << px(c.x()) << " "
          << px(c.y()) << "Z";
      }
      s << "\" " << style << "/>\n";
      return;
    }
  }
}

/// Every link of `model` at `state` (the model's own layout), posed by forward kinematics.
std::vector<Footprint> modelFootprints(const collision::RobotModel& model, const double* state, const Projection& proj) {
  std::vector<Footprint> out;
  std::vector<Eigen::Isometry3d> poses(model.links().size());
  model.linkPoses(state, poses.data());
  for (std::size_t l = 0; l < poses.size(); ++l) out.push_back(footprint(model.links()[l].shape, poses[l], proj));
  return out;
}

std::vector<Footprint> robotFootprints(const engine::RobotInstance& robot, const std::vector<double>& state,
                                       const Projection& proj) {
  return modelFootprints(*robot.model, state.data() + robot.state_offset, proj);
}

/// A robot with a driven joint chain below its base: its path is also drawn at the chain's last
/// frame (a serial arm's end effector), where fixed-base arms do all their moving.
bool hasArm(const collision::RobotModel& model) {
  return std::any_of(model.joints().begin(), model.joints().end(), [](const collision::Joint& j) { return j.driven; });
}

Eigen::Vector3d endEffector(const collision::RobotModel& model, const double* state) {
  std::vector<Eigen::Isometry3d> frames(model.joints().size() + 1);
  model.framePoses(state, frames.data());
  return frames.back().translation();
}

/// States along `path` with `substeps` per segment on the space's geodesic (cars drive curves).
template <class Visit>
void alongPath(const engine::Problem& problem, const std::vector<std::vector<double>>& path, int substeps, Visit visit) {
  std::vector<double> q(problem.space.storageSize());
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i == 0) {
      visit(path[0].data());
      continue;
    }
    for (int k = 1; k <= substeps; ++k) {
      problem.space.interpolate(path[i - 1].data(), path[i].data(), static_cast<double>(k) / substeps, q.data());
      visit(q.data());
    }
  }
}

/// The view Auto means for `problem`: from above when a base moves; otherwise along the axis on
/// which the arms' end effectors spread least (their TCP boxes when the scenario gives them, else
/// their start and goal positions: a wall task is seen face on), from the side of the arms' bases.
ViewFrom autoView(const engine::Problem& problem) {
  bool any_arm = false, any_box = false;
  for (const auto& r : problem.robots) {
    if (r.model->translationDims() > 0) return ViewFrom::PlusZ;
    any_arm = any_arm || hasArm(*r.model);
    any_box = any_box || r.tcp_lower.size() == 3;
  }
  if (!any_arm) return ViewFrom::PlusZ;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Eigen::Vector3d tcp_sum = Eigen::Vector3d::Zero(), base_sum = Eigen::Vector3d::Zero();
  for (const auto& r : problem.robots) {
    if (!hasArm(*r.model)) continue;
    for (const auto* q : {&problem.start, &problem.goal}) {
      const Eigen::Vector3d e = endEffector(*r.model, q->data() + r.state_offset);
      tcp_sum += e, base_sum += r.model->basePosition(q->data() + r.state_offset);
      if (!any_box) lo = lo.cwiseMin(e), hi = hi.cwiseMax(e);
    }
    if (any_box && r.tcp_lower.size() == 3 && r.tcp_upper.size() == 3) {
      lo = lo.cwiseMin(Eigen::Vector3d(r.tcp_lower[0], r.tcp_lower[1], r.tcp_lower[2]));
      hi = hi.cwiseMax(Eigen::Vector3d(r.tcp_upper[0], r.tcp_upper[1], r.tcp_upper[2]));
    }
  }
  int axis = 0;
  (hi - lo).minCoeff(&axis);
  if (axis == 2) return ViewFrom::PlusZ;
  const bool bases_below = base_sum[axis] <= tcp_sum[axis];  // the camera on the bases' side
  if (axis == 0) return bases_below ? ViewFrom::MinusX : ViewFrom::PlusX;
  return bases_below ? ViewFrom::MinusY : ViewFrom::PlusY;
}

/// The time of a root state: the first timed robot's time coordinate (NaN when none has one).
double stateTime(const engine::Problem& problem, const double* state) {
  for (int g = 0; g < problem.space.groupCount(); ++g)
    if (const int axis = problem.space.timeAxis(g); axis >= 0) return state[axis];
  return std::numeric_limits<double>::quiet_NaN();
}

double robotsLowestZ(const engine::Problem& problem) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& robot : problem.robots) {
    std::vector<Eigen::Isometry3d> poses(robot.model->links().size());
    robot.model->linkPoses(problem.start.data() + robot.state_offset, poses.data());
    for (std::size_t l = 0; l < poses.size(); ++l) {
      Eigen::Vector3d lo, hi;
      robot.model->links()[l].shape.worldBounds(poses[l], lo, hi);
      lowest = std::min(lowest, lo.z());
    }
  }
  return lowest;
}

/// Floors would cover the whole picture: skip slabs that lie below every robot, and thin slabs
/// that span most of the robots' workspace (the original schema's floor is 0.1 thick).
bool isFloor(const collision::Obstacle& o, double robots_lowest_z, const Vec2& workspace) {
  const Eigen::Vector3d size = o.aabb_hi - o.aabb_lo;
  if (o.aabb_hi.z() <= robots_lowest_z + 1e-9) return true;
  return o.shape.type == collision::Shape::Type::Box && workspace.minCoeff() > 0.0 && size.z() <= 0.1 + 1e-9 &&
         size.x() > 0.8 * workspace.x() &&
         size.y() > 0.8 * workspace.y();
}

}  // namespace

ViewFrom parseViewFrom(std::string_view text) {
  static constexpr std::pair<std::string_view, ViewFrom> kNames[] = {
      {"auto", ViewFrom::Auto},   {"+z", ViewFrom::PlusZ},   {"z", ViewFrom::PlusZ}, {"-z", ViewFrom::MinusZ},
      {"+x", ViewFrom::PlusX},    {"x", ViewFrom::PlusX},    {"-x", ViewFrom::MinusX}, {"+y", ViewFrom::PlusY},
      {"y", ViewFrom::PlusY},     {"-y", ViewFrom::MinusY}};
  for (const auto& [name, from] : kNames)
    if (name == text) return from;
  throw std::invalid_argument("--from: '" + std::string(text) + "' is not one of auto, +z, -z, +x, -x, +y, -y");
}

void writeSceneSvg(const engine::Problem& problem, const engine::Result& result, const std::string& path,
                   const std::vector<double>* robots_at, const std::string& caption, ViewFrom from) {
  // ---- what to draw, and the scene's extent ----
  const Projection proj = projectionFrom(from == ViewFrom::Auto ? autoView(problem) : from);
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  // Robots whose base translates span their bounds (the arena); fixed arms only what they reach.
  Vec2 workspace = Vec2::Zero();  // planar extent of the translating bases, for telling floors apart
  {
    Eigen::Vector3d wlo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), whi = -wlo;
    for (const auto& r : problem.robots) {
      const int dims = r.model->translationDims();
      if (dims < 2) continue;
      const int o = r.state_offset;
      const double z = r.model->basePosition(problem.start.data() + o).z();
      const Eigen::Vector3d blo(problem.space.lowerBound(o), problem.space.lowerBound(o + 1),
                                dims > 2 ? problem.space.lowerBound(o + 2) : z);
      const Eigen::Vector3d bhi(problem.space.upperBound(o), problem.space.upperBound(o + 1),
                                dims > 2 ? problem.space.upperBound(o + 2) : z);
      wlo = wlo.cwiseMin(blo), whi = whi.cwiseMax(bhi);
      for (int c = 0; c < 8; ++c) {
        const Vec2 p = proj(Eigen::Vector3d(c & 1 ? bhi.x() : blo.x(), c & 2 ? bhi.y() : blo.y(), c & 4 ? bhi.z() : blo.z()));
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      }
    }
    if (wlo.allFinite()) workspace = (whi - wlo).head<2>().cwiseMax(Vec2::Zero());
  }
  const double lowest = robotsLowestZ(problem);
  std::vector<Footprint> obstacles;
  std::vector<double> obstacle_near;
  if (problem.world)
    for (const auto& o : problem.world->obstacles())
      if (!isFloor(o, lowest, workspace)) {
        obstacles.push_back(footprint(o.shape, o.pose, proj));
        // How near the camera the obstacle reaches: its box's corner furthest along the view.
        obstacle_near.push_back(proj.toward_camera.cwiseMax(Eigen::Vector3d::Zero()).dot(o.aabb_hi) +
                                proj.toward_camera.cwiseMin(Eigen::Vector3d::Zero()).dot(o.aabb_lo));
      }
  // Moving obstacles: where they are at the drawn state's time, or at both ends of their motion.
  std::vector<Footprint> movers_now, movers_ends;
  if (problem.world) {
    const double t = robots_at ? stateTime(problem, robots_at->data()) : std::numeric_limits<double>::quiet_NaN();
    for (const auto& m : problem.world->moving()) {
      if (std::isfinite(t)) {
        std::vector<double> q(m.start.size());
        m.stateAt(t, q.data());
        for (auto& f : modelFootprints(*m.model, q.data(), proj)) movers_now.push_back(std::move(f));
      }
      for (const auto* q : {&m.start, &m.goal})
        for (auto& f : modelFootprints(*m.model, q->data(), proj)) movers_ends.push_back(std::move(f));
    }
  }
  std::vector<std::vector<Footprint>> at_start, at_goal;
  std::vector<std::vector<Vec2>> base_paths, tip_paths;
  for (const auto& r : problem.robots) {
    at_start.push_back(robotFootprints(r, problem.start, proj));
    at_goal.push_back(robotFootprints(r, problem.goal, proj));
    std::vector<Vec2> base_trace, tip_trace;
    const bool base_moves = r.model->translationDims() > 0, arm = hasArm(*r.model);
    alongPath(problem, result.path, 16, [&](const double* q) {
      if (base_moves) base_trace.push_back(proj(r.model->basePosition(q + r.state_offset)));
      if (arm) tip_trace.push_back(proj(endEffector(*r.model, q + r.state_offset)));
    });
    base_paths.push_back(std::move(base_trace));
    tip_paths.push_back(std::move(tip_trace));
  }
  for (const auto* set : {&obstacles, &movers_ends})
    for (const auto& f : *set) f.bounds(lo, hi);
  for (const auto* set : {&at_start, &at_goal})
    for (const auto& robot : *set)
      for (const auto& f : robot) f.bounds(lo, hi);
  for (const auto* set : {&base_paths, &tip_paths})
    for (const auto& trace : *set)
      for (const Vec2& p : trace) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  if (!lo.allFinite() || !hi.allFinite()) lo = Vec2::Zero(), hi = Vec2::Ones();
  Vec2 extent = hi - lo;
  const double pad = 0.03 * std::max({extent.x(), extent.y(), 1e-9});
  lo -= Vec2::Constant(pad), hi += Vec2::Constant(pad);
  extent = hi - lo;

  // ---- layout: title on top, axes left and bottom, legend on the right ----
  const double plot_px = 720.0;
  View view;
  view.scale = plot_px / std::max(extent.x(), extent.y());
  view.left = 70.0;
  view.top = 56.0;
  view.xmin = lo.x();
  view.ymax = hi.y();
  const double plot_w = extent.x() * view.scale, plot_h = extent.y() * view.scale;
  const double legend_x = view.left + plot_w + 24.0;
  std::size_t longest_name = problem.world && !problem.world->moving().empty() ? 27 : 19;  // the key's entries
  for (const auto& r : problem.robots) longest_name = std::max(longest_name, r.name.size());
  const double width = legend_x + 40.0 + 7.5 * static_cast<double>(longest_name) + 20.0;
  const double height = std::max(view.top + plot_h + 60.0, view.top + 40.0 + 22.0 * (problem.robots.size() + 3));

  std::ostringstream s;
  beginSvg(s, width, height);
  char time_buf[48];
  std::snprintf(time_buf, sizeof time_buf, "%.3f s", result.time_s);
  s << "<text x=\"" << px(view.left) << "\" y=\"28\" font-size=\"18\" font-weight=\"bold\">"
    << escapeXml(problem.name.empty() ? problem.source : problem.name) << " &#8211; " << escapeXml(result.planner)
    << " &#8211; " << escapeXml(engine::toString(result.status)) << "</text>\n";
  s << "<text x=\"" << px(view.left) << "\" y=\"46\" font-size=\"12\" fill=\"#555\">" << problem.robots.size()
    << " robots, " << problem.space.dof() << " DoF, " << time_buf << ", path of " << result.path.size()
    << " states; seen from " << proj.name << (caption.empty() ? "" : "; ") << escapeXml(caption) << "</text>\n";

  // Grid and axis ticks, in world units.
  const double step = niceStep(std::max(extent.x(), extent.y()), 8);
  s << "<g stroke=\"#e6e6e6\" stroke-width=\"1\">\n";
  for (double x : ticks(lo.x(), hi.x(), step)) {
    const double X = view(Vec2(x, 0)).x();
    s << "<line x1=\"" << px(X) << "\" y1=\"" << px(view.top) << "\" x2=\"" << px(X) << "\" y2=\""
      << px(view.top + plot_h) << "\"/>\n";
  }
  for (double y : ticks(lo.y(), hi.y(), step)) {
    const double Y = view(Vec2(0, y)).y();
    s << "<line x1=\"" << px(view.left) << "\" y1=\"" << px(Y) << "\" x2=\"" << px(view.left + plot_w) << "\" y2=\""
      << px(Y) << "\"/>\n";
  }
  s << "</g>\n";

  // Obstacles far from the camera first and lighter, near ones last and darker (a wall behind a
  // maze stays behind it); all one grey when they reach equally near, as flat scenes from above do.
  {
    std::vector<std::size_t> order(obstacles.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return obstacle_near[a] < obstacle_near[b]; });
    const auto [near_lo, near_hi] = std::minmax_element(obstacle_near.begin(), obstacle_near.end());
    const double span = obstacles.empty() ? 0.0 : *near_hi - *near_lo;
    s << "<g stroke=\"#616161\" stroke-width=\"1\">\n";
    for (const std::size_t i : order) {
      char fill[40];
      const int grey = span > 1e-9 ? static_cast<int>(std::lround(225.0 - 90.0 * (obstacle_near[i] - *near_lo) / span)) : 158;
      std::snprintf(fill, sizeof fill, "fill=\"#%02x%02x%02x\"", grey, grey, grey);
      drawFootprint(s, obstacles[i], view, std::string(fill) + (obstacles[i].kind == Footprint::Kind::Triangles ? " stroke=\"none\"" : ""));
    }
    s << "</g>\n";
  }
  if (!movers_ends.empty()) {
    // Both ends of each moving obstacle's motion as outlines; solid where it is at this frame.
    s << "<g id=\"moving\">\n";
    for (const auto& f : movers_ends)
      drawFootprint(s, f, view, "fill=\"#616161\" fill-opacity=\"0.06\" stroke=\"#616161\" stroke-width=\"1\" stroke-dasharray=\"3 3\"");
    for (const auto& f : movers_now) drawFootprint(s, f, view, "fill=\"#616161\" fill-opacity=\"0.8\" stroke=\"#333\"");
    s << "</g>\n";
  }

  // Layers across robots: starts, then goals, then paths. Robots often swap places, and a goal
  // outline must stay visible on top of another robot's filled start.
  s << "<g id=\"starts\">\n";
  for (std::size_t r = 0; r < problem.robots.size(); ++r) {
    const std::string c = colour(r);
    for (const auto& f : at_start[r])
      drawFootprint(s, f, view, "fill=\"" + c + "\" fill-opacity=\"0.3\" stroke=\"" + c + "\" stroke-width=\"1.5\"");
  }
  s << "</g>\n<g id=\"goals\">\n";
  for (std::size_t r = 0; r < problem.robots.size(); ++r) {
    const std::string c = colour(r);
    for (const auto& f : at_goal[r])
      drawFootprint(s, f, view, "fill=\"" + c + "\" fill-opacity=\"0.08\" stroke=\"" + c +
                                    "\" stroke-width=\"2\" stroke-dasharray=\"6 4\"");
  }
  s << "</g>\n<g id=\"paths\">\n";
  auto polyline = [&](const std::vector<Vec2>& trace, const std::string& c, const char* extra) {
    if (trace.empty()) return;
    s << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\""
      << extra << " points=\"";
    for (std::size_t i = 0; i < trace.size(); ++i) {
      const Vec2 p = view(trace[i]);
      s << (i ? " " : "") << px(p.x()) << "," << px(p.y());
    }
    s << "\"/>\n";
  };
  const bool any_base = std::any_of(base_paths.begin(), base_paths.end(), [](const auto& t) { return !t.empty(); });
  const bool any_tip = std::any_of(tip_paths.begin(), tip_paths.end(), [](const auto& t) { return !t.empty(); });
  // End-effector paths are dashed only beside base paths, to tell the two apart.
  const char* tip_style = any_base ? " stroke-dasharray=\"5 3\"" : "";
  for (std::size_t r = 0; r < problem.robots.size(); ++r) {
    polyline(base_paths[r], colour(r), "");
    polyline(tip_paths[r], colour(r), tip_style);
  }
  s << "</g>\n";
  if (robots_at) {
    s << "<g id=\"robots\">\n";
    for (std::size_t r = 0; r < problem.robots.size(); ++r) {
      const std::string c = colour(r);
      for (const auto& f : robotFootprints(problem.robots[r], *robots_at, proj))
        drawFootprint(s, f, view, "fill=\"" + c + "\" fill-opacity=\"0.75\" stroke=\"#222\" stroke-width=\"1\"");
    }
    s << "</g>\n";
  }

  // Frame, ticks and labels.
  s << "<rect x=\"" << px(view.left) << "\" y=\"" << px(view.top) << "\" width=\"" << px(plot_w) << "\" height=\""
    << px(plot_h) << "\" fill=\"none\" stroke=\"#333\" stroke-width=\"1\"/>\n";
  s << "<g font-size=\"11\" fill=\"#333\">\n";
  for (double x : ticks(lo.x(), hi.x(), step)) {
    const double X = view(Vec2(x, 0)).x(), Y = view.top + plot_h;
    s << "<line x1=\"" << px(X) << "\" y1=\"" << px(Y) << "\" x2=\"" << px(X) << "\" y2=\"" << px(Y + 5)
      << "\" stroke=\"#333\"/>\n";
    s << "<text x=\"" << px(X) << "\" y=\"" << px(Y + 18) << "\" text-anchor=\"middle\">" << label(proj.right_sign * x)
      << "</text>\n";
  }
  for (double y : ticks(lo.y(), hi.y(), step)) {
    const double Y = view(Vec2(0, y)).y();
    s << "<line x1=\"" << px(view.left - 5) << "\" y1=\"" << px(Y) << "\" x2=\"" << px(view.left) << "\" y2=\""
      << px(Y) << "\" stroke=\"#333\"/>\n";
    s << "<text x=\"" << px(view.left - 8) << "\" y=\"" << px(Y + 4) << "\" text-anchor=\"end\">"
      << label(proj.up_sign * y) << "</text>\n";
  }
  s << "<text x=\"" << px(view.left + plot_w / 2) << "\" y=\"" << px(view.top + plot_h + 38)
    << "\" text-anchor=\"middle\" font-size=\"12\">" << proj.right_axis << " (m)</text>\n";
  s << "<text transform=\"translate(" << px(view.left - 48) << " " << px(view.top + plot_h / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">" << proj.up_axis << " (m)</text>\n";
  s << "</g>\n";

  // Legend: one entry per robot, then the key to start/goal/path styles.
  s << "<g font-size=\"13\">\n";
  double ly = view.top + 14.0;
  for (std::size_t r = 0; r < problem.robots.size(); ++r, ly += 22.0) {
    const std::string c = colour(r);
    s << "<rect x=\"" << px(legend_x) << "\" y=\"" << px(ly - 10) << "\" width=\"28\" height=\"12\" fill=\"" << c
      << "\" fill-opacity=\"0.3\" stroke=\"" << c << "\" stroke-width=\"1.5\"/>\n";
    s << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">" << escapeXml(problem.robots[r].name)
      << "</text>\n";
  }
  ly += 10.0;
  s << "<g fill=\"#555\" font-size=\"12\">\n";
  s << "<rect x=\"" << px(legend_x) << "\" y=\"" << px(ly - 10) << "\" width=\"28\" height=\"12\" fill=\"#888\" "
    << "fill-opacity=\"0.3\" stroke=\"#555\" stroke-width=\"1.5\"/>\n"
    << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">start</text>\n";
  ly += 20.0;
  s << "<rect x=\"" << px(legend_x) << "\" y=\"" << px(ly - 10) << "\" width=\"28\" height=\"12\" fill=\"none\" "
    << "stroke=\"#555\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>\n"
    << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">goal</text>\n";
  ly += 20.0;
  if (any_base || !any_tip) {
    s << "<line x1=\"" << px(legend_x) << "\" y1=\"" << px(ly - 4) << "\" x2=\"" << px(legend_x + 28) << "\" y2=\""
      << px(ly - 4) << "\" stroke=\"#555\" stroke-width=\"2\"/>\n"
      << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">path (base)</text>\n";
    ly += 20.0;
  }
  if (any_tip)
    s << "<line x1=\"" << px(legend_x) << "\" y1=\"" << px(ly - 4) << "\" x2=\"" << px(legend_x + 28) << "\" y2=\""
      << px(ly - 4) << "\" stroke=\"#555\" stroke-width=\"2\"" << tip_style << "/>\n"
      << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">path (end effector)</text>\n";
  if (!movers_ends.empty()) {
    ly += 20.0;
    s << "<rect x=\"" << px(legend_x) << "\" y=\"" << px(ly - 10) << "\" width=\"28\" height=\"12\" fill=\"#616161\" "
      << "fill-opacity=\"0.06\" stroke=\"#616161\" stroke-dasharray=\"3 3\"/>\n"
      << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">moving obstacle, both ends</text>\n";
  }
  s << "</g>\n</g>\n</svg>\n";
  writeFile(s.str(), path);
}

namespace {
// "[49-94 %]": the 95 % Wilson interval of a curve's final rate.
std::string percentInterval(const SuccessCurve& c) {
  const RateInterval ci = wilsonInterval(static_cast<int>(c.solve_times.size()), c.runs);
  char buf[48];
  std::snprintf(buf, sizeof buf, "[%.0f-%.0f %%]", 100.0 * ci.low, 100.0 * ci.high);
  return buf;
}
}  // namespace

void writeSuccessGraph(const std::vector<SuccessCurve>& curves, const SuccessGraphOptions& options,
                       const std::string& path) {
  // ---- time range: log scale from a decade at or below the fastest solve to the limit ----
  double fastest = std::numeric_limits<double>::infinity(), slowest = 0.0;
  for (const auto& c : curves)
    for (double t : c.solve_times) {
      fastest = std::min(fastest, t);
      slowest = std::max(slowest, t);
    }
  double tmax = std::max(options.max_time_s, slowest);
  if (!(tmax > 0.0) || !std::isfinite(tmax)) tmax = 1.0;
  double tmin = options.min_time_s;
  if (!(tmin > 0.0)) tmin = std::isfinite(fastest) && fastest > 0.0 ? std::pow(10.0, std::floor(std::log10(fastest))) : 1e-3;
  tmin = std::max(tmin, 1e-6);
  if (tmin >= tmax) tmin = std::pow(10.0, std::floor(std::log10(tmax)) - 1.0);
  const double lmin = std::log10(tmin), lmax = std::log10(tmax);

  const double left = 70.0, top = 56.0, plot_w = 480.0, plot_h = 320.0;
  std::size_t longest = 10;
  for (const auto& c : curves) longest = std::max(longest, c.label.size() + 10);
  const double legend_x = left + plot_w + 24.0;
  const double width = legend_x + 40.0 + 7.0 * static_cast<double>(longest) + 16.0;
  const double height = std::max(top + plot_h + 62.0, top + 22.0 * (curves.size() + 1));
  auto X = [&](double t) { return left + (std::log10(std::clamp(t, tmin, tmax)) - lmin) / (lmax - lmin) * plot_w; };
  auto Y = [&](double pct) { return top + (100.0 - pct) / 100.0 * plot_h; };

  std::ostringstream s;
  beginSvg(s, width, height);
  s << "<text x=\"" << px(left) << "\" y=\"28\" font-size=\"18\" font-weight=\"bold\">" << escapeXml(options.title)
    << "</text>\n";
  s << "<text x=\"" << px(left) << "\" y=\"46\" font-size=\"12\" fill=\"#555\">success(t) = share of runs solved in "
    << "less than t; time limit " << label(options.max_time_s) << " s</text>\n";

  // Grid: decades (labelled) and their 2..9 multiples, every 20 %.
  s << "<g stroke=\"#ececec\" stroke-width=\"1\">\n";
  for (double d = std::floor(lmin); d <= lmax + 1e-9; d += 1.0)
    for (int m = 1; m <= 9; ++m) {
      const double t = m * std::pow(10.0, d);
      if (t < tmin * (1 - 1e-9) || t > tmax * (1 + 1e-9)) continue;
      s << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(X(t)) << "\" y2=\""
        << px(top + plot_h) << "\"" << (m == 1 ? " stroke=\"#d0d0d0\"" : "") << "/>\n";
    }
  for (int p = 20; p < 100; p += 20)
    s << "<line x1=\"" << px(left) << "\" y1=\"" << px(Y(p)) << "\" x2=\"" << px(left + plot_w) << "\" y2=\""
      << px(Y(p)) << "\" stroke=\"#d0d0d0\"/>\n";
  s << "</g>\n";

  // Step curves: the rate jumps just after each solve time (strict <), flat to the limit.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c = curves[i];
    if (c.runs <= 0) continue;
    std::vector<double> times = c.solve_times;
    std::sort(times.begin(), times.end());
    std::size_t below = 0;
    while (below < times.size() && times[below] < tmin) ++below;
    auto pct = [&](std::size_t n) { return 100.0 * static_cast<double>(n) / c.runs; };
    // The 95 % Wilson band of the rate, stepping with it: upper edge left to right, lower edge back.
    {
      auto bound = [&](std::size_t n, bool upper) {
        const RateInterval ci = wilsonInterval(static_cast<int>(n), c.runs);
        return 100.0 * (upper ? ci.high : ci.low);
      };
      std::vector<std::pair<double, std::size_t>> steps{{tmin, below}};
      for (std::size_t k = below; k < times.size() && times[k] < tmax; ++k) steps.emplace_back(times[k], k + 1);
      s << "<path fill=\"" << colour(i) << "\" fill-opacity=\"0.12\" stroke=\"none\" d=\"M" << px(X(tmin)) << " "
        << px(Y(bound(below, true)));
      for (std::size_t k = 1; k < steps.size(); ++k)
        s << " H" << px(X(steps[k].first)) << " V" << px(Y(bound(steps[k].second, true)));
      s << " H" << px(X(tmax)) << " V" << px(Y(bound(steps.back().second, false)));
      for (std::size_t k = steps.size() - 1; k >= 1; --k)
        s << " H" << px(X(steps[k].first)) << " V" << px(Y(bound(steps[k - 1].second, false)));
      s << " H" << px(X(tmin)) << " Z\"/>\n";
    }
    s << "<path fill=\"none\" stroke=\"" << colour(i) << "\" stroke-width=\"2.2\" stroke-linejoin=\"miter\" d=\"M"
      << px(X(tmin)) << " " << px(Y(pct(below)));
    for (std::size_t k = below; k < times.size() && times[k] < tmax; ++k)
      s << " H" << px(X(times[k])) << " V" << px(Y(pct(k + 1)));
    s << " H" << px(X(tmax)) << "\"/>\n";
  }

  s << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(plot_w) << "\" height=\"" << px(plot_h)
    << "\" fill=\"none\" stroke=\"#333\" stroke-width=\"1\"/>\n";
  s << "<g font-size=\"11\" fill=\"#333\">\n";
  for (double d = std::ceil(lmin - 1e-9); d <= lmax + 1e-9; d += 1.0) {
    const double t = std::pow(10.0, d);
    s << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top + plot_h) << "\" x2=\"" << px(X(t)) << "\" y2=\""
      << px(top + plot_h + 6) << "\" stroke=\"#333\"/>\n"
      << "<text x=\"" << px(X(t)) << "\" y=\"" << px(top + plot_h + 19) << "\" text-anchor=\"middle\">" << label(t)
      << "</text>\n";
  }
  for (double d = std::floor(lmin); d <= lmax + 1e-9; d += 1.0)
    for (int m = 2; m <= 9; ++m) {
      const double t = m * std::pow(10.0, d);
      if (t < tmin || t > tmax) continue;
      s << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top + plot_h) << "\" x2=\"" << px(X(t)) << "\" y2=\""
        << px(top + plot_h + 3) << "\" stroke=\"#333\"/>\n";
    }
  for (int p = 0; p <= 100; p += 20)
    s << "<line x1=\"" << px(left - 5) << "\" y1=\"" << px(Y(p)) << "\" x2=\"" << px(left) << "\" y2=\"" << px(Y(p))
      << "\" stroke=\"#333\"/>\n"
      << "<text x=\"" << px(left - 8) << "\" y=\"" << px(Y(p) + 4) << "\" text-anchor=\"end\">" << p << "</text>\n";
  s << "<text x=\"" << px(left + plot_w / 2) << "\" y=\"" << px(top + plot_h + 40)
    << "\" text-anchor=\"middle\" font-size=\"12\">time (s, log scale)</text>\n";
  s << "<text transform=\"translate(" << px(left - 44) << " " << px(top + plot_h / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">success (%)</text>\n";
  s << "</g>\n";

  s << "<g font-size=\"13\">\n";
  double ly = top + 14.0;
  for (std::size_t i = 0; i < curves.size(); ++i, ly += 22.0) {
    const auto& c = curves[i];
    s << "<line x1=\"" << px(legend_x) << "\" y1=\"" << px(ly - 4) << "\" x2=\"" << px(legend_x + 28) << "\" y2=\""
      << px(ly - 4) << "\" stroke=\"" << colour(i) << "\" stroke-width=\"2.2\"/>\n"
      << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">" << escapeXml(c.label) << ": "
      << c.solve_times.size() << "/" << c.runs << " " << percentInterval(c) << "</text>\n";
  }
  s << "</g>\n</svg>\n";
  writeFile(s.str(), path);
}

std::vector<std::string> writeRenderFrames(const engine::Problem& problem, const engine::Result& result,
                                           const std::string& dir, int frames, ViewFrom from) {
  if (frames < 1) throw std::invalid_argument("--frames: must be >= 1");
  std::filesystem::create_directories(dir);
  const auto& path = result.path;
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += problem.space.distance(path[i - 1].data(), path[i].data());
  const std::vector<std::vector<double>> states = evenlySpacedStates(problem, path, frames);
  std::vector<std::string> files;
  for (int k = 0; k < frames; ++k) {
    const double s = frames == 1 ? 0.0 : total * k / (frames - 1);
    const std::vector<double>& q = states[static_cast<std::size_t>(k)];
    char name[32], caption[96];
    std::snprintf(name, sizeof name, "frame_%03d.svg", k);
    const int used = std::snprintf(caption, sizeof caption, "frame %d of %d, %.0f%% of the path", k + 1, frames,
                                   total > 0 ? 100.0 * s / total : 0.0);
    if (const double t = stateTime(problem, q.data()); std::isfinite(t) && used > 0)
      std::snprintf(caption + used, sizeof caption - static_cast<std::size_t>(used), ", t = %.2f s", t);
    const std::string file = (std::filesystem::path(dir) / name).string();
    writeSceneSvg(problem, result, file, &q, caption, from);
    files.push_back(file);
  }
  return files;
}

}  // namespace fibtree::cli
