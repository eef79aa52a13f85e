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

// ---- footprints: what a shape covers seen from +z ---------------------------------------------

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

/// Points of the circle of `radius` about `centre` in the plane spanned by e1, e2, projected to xy.
void addCircle(std::vector<Vec2>& out, const Eigen::Vector3d& centre, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2,
               double radius) {
  for (int i = 0; i < kCircleSamples; ++i) {
    const double u = 2.0 * std::numbers::pi * i / kCircleSamples;
    const Eigen::Vector3d q = centre + radius * (std::cos(u) * e1 + std::sin(u) * e2);
    out.emplace_back(q.x(), q.y());
  }
}

Footprint footprint(const collision::Shape& shape, const Eigen::Isometry3d& pose) {
  using Type = collision::Shape::Type;
  Footprint f;
  const Eigen::Vector3d origin = pose.translation();
  const Eigen::Vector3d axis = pose.linear().col(2);
  switch (shape.type) {
    case Type::Sphere:
      f.kind = Footprint::Kind::Circle;
      f.centre = origin.head<2>();
      f.radius = shape.radius;
      return f;
    case Type::Cylinder:
    case Type::Capsule: {
      // Upright (the usual disk robot or pillar): exactly a circle.
      if (std::abs(axis.z()) > 0.9999) {
        f.kind = Footprint::Kind::Circle;
        f.centre = origin.head<2>();
        f.radius = shape.radius;
        return f;
      }
      std::vector<Vec2> pts;
      const Eigen::Vector3d a = origin - 0.5 * shape.length * axis, b = origin + 0.5 * shape.length * axis;
      if (shape.type == Type::Cylinder) {
        const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
        addCircle(pts, a, e1, e2, shape.radius);
        addCircle(pts, b, e1, e2, shape.radius);
      } else {  // a capsule's end spheres project to discs
        addCircle(pts, a, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), shape.radius);
        addCircle(pts, b, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), shape.radius);
      }
      f.points = convexHull(std::move(pts));
      return f;
    }
    case Type::Box: {
      std::vector<Vec2> pts;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
        const Eigen::Vector3d q = pose * corner.cwiseProduct(shape.box_size);
        pts.emplace_back(q.x(), q.y());
      }
      f.points = convexHull(std::move(pts));
      return f;
    }
    case Type::Mesh: {
      if (shape.triangles.size() <= kMaxDrawnTriangles) {
        f.kind = Footprint::Kind::Triangles;
        for (const auto& t : shape.triangles)
          for (int k = 0; k < 3; ++k) f.points.push_back((pose * shape.vertices[t[k]]).head<2>());
        return f;
      }
      std::vector<Vec2> pts;
      for (const auto& v : shape.vertices) pts.push_back((pose * v).head<2>());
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

std::vector<Footprint> robotFootprints(const engine::RobotInstance& robot, const std::vector<double>& state) {
  std::vector<Footprint> out;
  std::vector<Eigen::Isometry3d> poses(robot.model->links().size());
  robot.model->linkPoses(state.data() + robot.state_offset, poses.data());
  for (std::size_t l = 0; l < poses.size(); ++l) out.push_back(footprint(robot.model->links()[l].shape, poses[l]));
  return out;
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
  return o.shape.type == collision::Shape::Type::Box && size.z() <= 0.1 + 1e-9 && size.x() > 0.8 * workspace.x() &&
         size.y() > 0.8 * workspace.y();
}

}  // namespace

void writeSceneSvg(const engine::Problem& problem, const engine::Result& result, const std::string& path,
                   const std::vector<double>* robots_at, const std::string& caption) {
  // ---- what to draw, and the scene's extent ----
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& r : problem.robots) {
    const int o = r.state_offset;
    lo = lo.cwiseMin(Vec2(problem.space.lowerBound(o), problem.space.lowerBound(o + 1)));
    hi = hi.cwiseMax(Vec2(problem.space.upperBound(o), problem.space.upperBound(o + 1)));
  }
  const Vec2 workspace = (hi - lo).cwiseMax(Vec2::Zero());
  const double lowest = robotsLowestZ(problem);
  std::vector<Footprint> obstacles;
  if (problem.world)
    for (const auto& o : problem.world->obstacles())
      if (!isFloor(o, lowest, workspace)) obstacles.push_back(footprint(o.shape, o.pose));
  std::vector<std::vector<Footprint>> at_start, at_goal;
  std::vector<std::vector<Vec2>> paths;
  for (const auto& r : problem.robots) {
    at_start.push_back(robotFootprints(r, problem.start));
    at_goal.push_back(robotFootprints(r, problem.goal));
    // Sample every segment along the space's geodesic: cars drive curves, not chords.
    std::vector<Vec2> trace;
    std::vector<double> q(problem.space.storageSize());
    constexpr int kSubsteps = 16;
    for (std::size_t i = 0; i < result.path.size(); ++i) {
      const int steps = i == 0 ? 1 : kSubsteps;
      for (int k = 1; k <= steps; ++k) {
        if (i == 0)
          q = result.path[0];
        else
          problem.space.interpolate(result.path[i - 1].data(), result.path[i].data(), static_cast<double>(k) / steps, q.data());
        trace.push_back(r.model->basePosition(q.data() + r.state_offset).head<2>());
      }
    }
    paths.push_back(std::move(trace));
  }
  for (const auto& f : obstacles) f.bounds(lo, hi);
  for (const auto* set : {&at_start, &at_goal})
    for (const auto& robot : *set)
      for (const auto& f : robot) f.bounds(lo, hi);
  for (const auto& trace : paths)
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
  std::size_t longest_name = 12;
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
    << " states; seen from +z" << (caption.empty() ? "" : "; ") << escapeXml(caption) << "</text>\n";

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

  s << "<g fill=\"#9e9e9e\" stroke=\"#616161\" stroke-width=\"1\">\n";
  for (const auto& f : obstacles)
    drawFootprint(s, f, view, f.kind == Footprint::Kind::Triangles ? "stroke=\"none\"" : "");
  s << "</g>\n";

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
  for (std::size_t r = 0; r < problem.robots.size(); ++r) {
    const std::string c = colour(r);
    if (!paths[r].empty()) {
      s << "<polyline fill=\"none\" stroke=\"" << c
        << "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"";
      for (std::size_t i = 0; i < paths[r].size(); ++i) {
        const Vec2 p = view(paths[r][i]);
        s << (i ? " " : "") << px(p.x()) << "," << px(p.y());
      }
      s << "\"/>\n";
    }
  }
  s << "</g>\n";
  if (robots_at) {
    s << "<g id=\"robots\">\n";
    for (std::size_t r = 0; r < problem.robots.size(); ++r) {
      const std::string c = colour(r);
      for (const auto& f : robotFootprints(problem.robots[r], *robots_at))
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
    s << "<text x=\"" << px(X) << "\" y=\"" << px(Y + 18) << "\" text-anchor=\"middle\">" << label(x) << "</text>\n";
  }
  for (double y : ticks(lo.y(), hi.y(), step)) {
    const double Y = view(Vec2(0, y)).y();
    s << "<line x1=\"" << px(view.left - 5) << "\" y1=\"" << px(Y) << "\" x2=\"" << px(view.left) << "\" y2=\""
      << px(Y) << "\" stroke=\"#333\"/>\n";
    s << "<text x=\"" << px(view.left - 8) << "\" y=\"" << px(Y + 4) << "\" text-anchor=\"end\">" << label(y)
      << "</text>\n";
  }
  s << "<text x=\"" << px(view.left + plot_w / 2) << "\" y=\"" << px(view.top + plot_h + 38)
    << "\" text-anchor=\"middle\" font-size=\"12\">x (m)</text>\n";
  s << "<text transform=\"translate(" << px(view.left - 48) << " " << px(view.top + plot_h / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">y (m)</text>\n";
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
  s << "<line x1=\"" << px(legend_x) << "\" y1=\"" << px(ly - 4) << "\" x2=\"" << px(legend_x + 28) << "\" y2=\""
    << px(ly - 4) << "\" stroke=\"#555\" stroke-width=\"2\"/>\n"
    << "<text x=\"" << px(legend_x + 36) << "\" y=\"" << px(ly) << "\">path (base)</text>\n";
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
                                           const std::string& dir, int frames) {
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
    char name[32], caption[64];
    std::snprintf(name, sizeof name, "frame_%03d.svg", k);
    std::snprintf(caption, sizeof caption, "frame %d of %d, %.0f%% of the path", k + 1, frames,
                  total > 0 ? 100.0 * s / total : 0.0);
    const std::string file = (std::filesystem::path(dir) / name).string();
    writeSceneSvg(problem, result, file, &q, caption);
    files.push_back(file);
  }
  return files;
}

}  // namespace fibtree::cli
