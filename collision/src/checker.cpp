#include "fibtree/collision/checker.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

namespace fibtree::collision {

struct CollisionContext::Scratch {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  std::vector<Eigen::Isometry3d> link_poses;
  std::vector<Eigen::Isometry3d> bound_poses;  // meshes' bounding boxes
  std::vector<Eigen::Vector3d> link_lo, link_hi;   // per-link world bounds
  std::vector<Eigen::Vector3d> robot_lo, robot_hi;  // per-robot world bounds
  std::vector<double> interpolated;
  std::vector<double> displacement;
  spaces::Geodesic geodesic;  // the segment being checked, its cars' curves solved once
  std::vector<char> moving;  // checkChangedMotion's robot flags
  // Moving obstacles' link poses and bounds at the time of the robot being checked.
  std::vector<Eigen::Isometry3d> moving_poses, moving_bound_poses;
  std::vector<Eigen::Vector3d> moving_lo, moving_hi;
  std::vector<double> moving_state;
};

CollisionContext::CollisionContext() : scratch_(std::make_unique<Scratch>()) {}
CollisionContext::~CollisionContext() = default;
CollisionContext::CollisionContext(CollisionContext&&) noexcept = default;
CollisionContext& CollisionContext::operator=(CollisionContext&&) noexcept = default;

namespace {

inline bool overlaps(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi, const Eigen::Vector3d& blo,
                     const Eigen::Vector3d& bhi) {
  return alo.x() <= bhi.x() && blo.x() <= ahi.x() && alo.y() <= bhi.y() && blo.y() <= ahi.y() &&
         alo.z() <= bhi.z() && blo.z() <= ahi.z();
}

inline bool fclCollide(const Geometry& a, const Eigen::Isometry3d& ta, const Geometry& b, const Eigen::Isometry3d& tb,
                       const fcl::CollisionRequestd& request, fcl::CollisionResultd& result) {
  result.clear();  // keeps its capacity: no allocation per check
  return fcl::collide(&a, ta, &b, tb, request, result) > 0;
}

// Shapes whose local z axis is the world's (rotated about z only): the planar robots' and the
// schema's obstacles. For them, cylinder-box and cylinder-cylinder contact has a closed form,
// which is exact and spares FCL's GJK path its two heap allocations per call.
inline bool upright(const Eigen::Isometry3d& pose) { return std::abs(pose.linear()(2, 2)) > 1.0 - 1e-12; }

inline double halfHeight(const Shape& s) { return s.type == Shape::Type::Box ? 0.5 * s.box_size.z() : 0.5 * s.length; }

bool uprightCylinderHitsUprightBox(const Shape& cyl, const Eigen::Isometry3d& tc, const Shape& box,
                                   const Eigen::Isometry3d& tb) {
  const Eigen::Vector3d d = tc.translation() - tb.translation();
  if (std::abs(d.z()) > halfHeight(cyl) + halfHeight(box)) return false;
  // Circle centre in the box's frame (2-D), then its distance to the rectangle.
  const Eigen::Vector3d local = tb.linear().transpose() * d;
  const double qx = std::clamp(local.x(), -0.5 * box.box_size.x(), 0.5 * box.box_size.x());
  const double qy = std::clamp(local.y(), -0.5 * box.box_size.y(), 0.5 * box.box_size.y());
  const double ex = local.x() - qx, ey = local.y() - qy;
  return ex * ex + ey * ey <= cyl.radius * cyl.radius;
}

bool uprightCylindersHit(const Shape& a, const Eigen::Isometry3d& ta, const Shape& b, const Eigen::Isometry3d& tb) {
  const Eigen::Vector3d d = ta.translation() - tb.translation();
  if (std::abs(d.z()) > halfHeight(a) + halfHeight(b)) return false;
  const double r = a.radius + b.radius;
  return d.x() * d.x() + d.y() * d.y() <= r * r;
}

inline bool shapesCollide(const Shape& sa, const Geometry& ga, const Eigen::Isometry3d& ta, const Shape& sb,
                          const Geometry& gb, const Eigen::Isometry3d& tb, const fcl::CollisionRequestd& request,
                          fcl::CollisionResultd& result) {
  using T = Shape::Type;
  if (upright(ta) && upright(tb)) {
    if (sa.type == T::Cylinder && sb.type == T::Box) return uprightCylinderHitsUprightBox(sa, ta, sb, tb);
    if (sa.type == T::Box && sb.type == T::Cylinder) return uprightCylinderHitsUprightBox(sb, tb, sa, ta);
    if (sa.type == T::Cylinder && sb.type == T::Cylinder) return uprightCylindersHit(sa, ta, sb, tb);
  }
  return fclCollide(ga, ta, gb, tb, request, result);
}

// Contact, or closer than `clearance` (mesh links keep their safety margin as a distance).
inline bool linksHit(const Shape& sa, const Geometry& ga, const Eigen::Isometry3d& ta, const Shape& sb,
                     const Geometry& gb, const Eigen::Isometry3d& tb, double clearance,
                     const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                     const fcl::DistanceRequestd& distance_request, fcl::DistanceResultd& distance_result) {
  if (shapesCollide(sa, ga, ta, sb, gb, tb, request, result)) return true;
  if (clearance <= 0.0) return false;
  distance_result.clear();
  return fcl::distance(&ga, ta, &gb, tb, distance_request, distance_result) < clearance;
}

}  // namespace

bool shapesIntersect(const Shape& a, const Eigen::Isometry3d& pose_a, const Shape& b, const Eigen::Isometry3d& pose_b) {
  const auto ga = a.makeGeometry(), gb = b.makeGeometry();
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return shapesCollide(a, *ga, pose_a, b, *gb, pose_b, request, result);
}

bool fclShapesIntersect(const Shape& a, const Eigen::Isometry3d& pose_a, const Shape& b, const Eigen::Isometry3d& pose_b) {
  const auto ga = a.makeGeometry(), gb = b.makeGeometry();
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fclCollide(*ga, pose_a, *gb, pose_b, request, result);
}

namespace {

// The group of the component that holds storage index `axis`.
int groupOfAxis(const spaces::Space& space, int axis) {
  for (const auto& c : space.components())
    if (axis >= c.offset && axis < c.offset + c.size) return c.group;
  return 0;
}

// World bounds of a placed link (a mesh by its grown bounding box, which includes its clearance).
void linkBounds(const Link& link, const Eigen::Isometry3d& pose, Eigen::Isometry3d& bound_pose, Eigen::Vector3d& lo,
                Eigen::Vector3d& hi) {
  if (link.shape.type == Shape::Type::Mesh) {
    bound_pose = pose * Eigen::Translation3d(link.bound_centre);
    link.bound.worldBounds(bound_pose, lo, hi);
  } else {
    link.shape.worldBounds(pose, lo, hi);
  }
}

}  // namespace

ValidityChecker::ValidityChecker(spaces::Space space, std::shared_ptr<const World> world,
                                 std::vector<RobotPlacement> robots, bool check_robot_pairs, double moving_obstacle_step)
    : space_(std::move(space)), world_(std::move(world)), robots_(std::move(robots)),
      check_robot_pairs_(check_robot_pairs) {
  if (!world_) throw std::invalid_argument("ValidityChecker: world is null");
  if (!(moving_obstacle_step >= 0.0) || !std::isfinite(moving_obstacle_step))
    throw std::invalid_argument("ValidityChecker: moving obstacle step must be finite and >= 0");
  for (const RobotPlacement& r : robots_) {
    if (!r.model) throw std::invalid_argument("ValidityChecker: robot model is null");
    if (r.state_offset < 0 || r.state_offset >= space_.storageSize())
      throw std::invalid_argument("ValidityChecker: robot state offset outside the state");
    first_link_.push_back(link_count_);
    link_count_ += r.model->links().size();
    time_axis_.push_back(space_.timeAxis(groupOfAxis(space_, r.state_offset)));
    std::vector<int> axes;
    const int group = groupOfAxis(space_, r.state_offset);
    for (const spaces::Component& c : space_.components())
      if (c.group == group)
        for (int a = 0; a < c.size; ++a) axes.push_back(c.offset + a);
    robot_axes_.push_back(std::move(axes));
  }
  for (const MovingObstacle& m : world_->moving()) {
    std::shared_ptr<const RobotModel> model = m.model;
    if (moving_obstacle_step > 0.0) {
      std::vector<double> margins(model->links().size());
      for (std::size_t l = 0; l < margins.size(); ++l) margins[l] = 0.5 * moving_obstacle_step * m.speed() * model->linkSweep(l);
      model = std::make_shared<RobotModel>(model->inflated(margins));
    }
    moving_first_link_.push_back(moving_link_count_);
    moving_link_count_ += model->links().size();
    moving_models_.push_back(std::move(model));
  }
}

double timeStepBound(const spaces::Space& space, double resolution_fraction) {
  double step = 0.0;
  for (int g = 0; g < space.groupCount(); ++g)
    if (space.timeAxis(g) >= 0) step = std::max(step, resolution_fraction * space.groupExtents()[static_cast<std::size_t>(g)]);
  return step;
}

bool ValidityChecker::hitsMoving(std::size_t r, double time, CollisionContext& ctx, std::string* why) const {
  CollisionContext::Scratch& s = *ctx.scratch_;
  const auto& moving = world_->moving();
  if (s.moving_poses.size() != moving_link_count_) {
    s.moving_poses.resize(moving_link_count_);
    s.moving_bound_poses.resize(moving_link_count_);
    s.moving_lo.resize(moving_link_count_);
    s.moving_hi.resize(moving_link_count_);
  }
  const auto& links = robots_[r].model->links();
  for (std::size_t m = 0; m < moving.size(); ++m) {
    const RobotModel& model = *moving_models_[m];
    const std::size_t first = moving_first_link_[m];
    s.moving_state.resize(moving[m].start.size());
    moving[m].stateAt(time, s.moving_state.data());
    model.linkPoses(s.moving_state.data(), s.moving_poses.data() + first);
    for (std::size_t j = 0; j < model.links().size(); ++j)
      linkBounds(model.links()[j], s.moving_poses[first + j], s.moving_bound_poses[first + j], s.moving_lo[first + j],
                 s.moving_hi[first + j]);
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::size_t k = first_link_[r] + i;
      for (std::size_t j = 0; j < model.links().size(); ++j) {
        const std::size_t o = first + j;
        if (!overlaps(s.link_lo[k], s.link_hi[k], s.moving_lo[o], s.moving_hi[o])) continue;
        const Link& a = links[i];
        const Link& b = model.links()[j];
        if (a.bound_geometry || b.bound_geometry) {
          const bool a_box = a.bound_geometry != nullptr, b_box = b.bound_geometry != nullptr;
          if (!shapesCollide(a_box ? a.bound : a.shape, a_box ? *a.bound_geometry : *a.geometry,
                             a_box ? s.bound_poses[k] : s.link_poses[k], b_box ? b.bound : b.shape,
                             b_box ? *b.bound_geometry : *b.geometry, b_box ? s.moving_bound_poses[o] : s.moving_poses[o],
                             s.request, s.result))
            continue;
        }
        if (linksHit(a.shape, *a.geometry, s.link_poses[k], b.shape, *b.geometry, s.moving_poses[o],
                     a.clearance + b.clearance, s.request, s.result, s.distance_request, s.distance_result)) {
          if (why)
            *why = "robot " + std::to_string(r) + " (" + robots_[r].model->typeName() + ") hits moving obstacle " +
                   moving[m].name + " at t = " + std::to_string(time);
          return true;
        }
      }
    }
  }
  return false;
}

bool ValidityChecker::check(const double* state, CollisionContext& ctx, std::string* why, const char* moving) const {
  ++ctx.state_checks;
  if (moving) {
    for (std::size_t r = 0; r < robots_.size(); ++r)
      if (moving[r]) ctx.link_checks += robots_[r].model->links().size();
  } else {
    ctx.link_checks += link_count_;
  }
  if (!space_.isFinite(state)) {
    if (why) *why = "state has a non-finite value";
    return false;
  }
  if (!space_.satisfiesBounds(state)) {
    if (why) *why = "state is out of bounds";
    return false;
  }
  CollisionContext::Scratch& s = *ctx.scratch_;
  if (s.link_poses.size() != link_count_) {
    s.link_poses.resize(link_count_);
    s.bound_poses.resize(link_count_);
    s.link_lo.resize(link_count_);
    s.link_hi.resize(link_count_);
    s.robot_lo.resize(robots_.size());
    s.robot_hi.resize(robots_.size());
  }
  const auto& obstacles = world_->obstacles();
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const RobotModel& model = *robots_[r].model;
    model.linkPoses(state + robots_[r].state_offset, s.link_poses.data() + first_link_[r]);
    Eigen::Vector3d rlo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d rhi = -rlo;
    for (std::size_t l = 0; l < model.links().size(); ++l) {
      const Link& link = model.links()[l];
      const std::size_t k = first_link_[r] + l;
      if (link.shape.type == Shape::Type::Mesh) {
        s.bound_poses[k] = s.link_poses[k] * Eigen::Translation3d(link.bound_centre);
        link.bound.worldBounds(s.bound_poses[k], s.link_lo[k], s.link_hi[k]);  // clearance included
      } else {
        link.shape.worldBounds(s.link_poses[k], s.link_lo[k], s.link_hi[k]);
      }
      rlo = rlo.cwiseMin(s.link_lo[k]);
      rhi = rhi.cwiseMax(s.link_hi[k]);
      if (moving && !moving[r]) continue;  // where it was in a valid state
      // Robot against the world, link by link, behind an AABB test (and a box test for meshes).
      for (const Obstacle& o : obstacles) {
        if (!overlaps(s.link_lo[k], s.link_hi[k], o.aabb_lo, o.aabb_hi)) continue;
        if (link.bound_geometry && !shapesCollide(link.bound, *link.bound_geometry, s.bound_poses[k], o.shape, *o.geometry,
                                                  o.pose, s.request, s.result))
          continue;
        if (linksHit(link.shape, *link.geometry, s.link_poses[k], o.shape, *o.geometry, o.pose, link.clearance, s.request, s.result,
                     s.distance_request, s.distance_result)) {
          if (why) *why = "robot " + std::to_string(r) + " (" + model.typeName() + ") hits obstacle " + o.name;
          return false;
        }
      }
    }
    s.robot_lo[r] = rlo;
    s.robot_hi[r] = rhi;
    if ((!moving || moving[r]) && time_axis_[r] >= 0 && !moving_models_.empty() && hitsMoving(r, state[time_axis_[r]], ctx, why))
      return false;
  }
  if (!check_robot_pairs_) return true;
  for (std::size_t a = 0; a < robots_.size(); ++a) {
    for (std::size_t b = a + 1; b < robots_.size(); ++b) {
      if (moving && !moving[a] && !moving[b]) continue;  // both where they were in a valid state
      if (!overlaps(s.robot_lo[a], s.robot_hi[a], s.robot_lo[b], s.robot_hi[b])) continue;
      const auto& la = robots_[a].model->links();
      const auto& lb = robots_[b].model->links();
      for (std::size_t i = 0; i < la.size(); ++i) {
        const std::size_t ka = first_link_[a] + i;
        for (std::size_t j = 0; j < lb.size(); ++j) {
          const std::size_t kb = first_link_[b] + j;
          if (!overlaps(s.link_lo[ka], s.link_hi[ka], s.link_lo[kb], s.link_hi[kb])) continue;
          if (la[i].bound_geometry || lb[j].bound_geometry) {
            // Boxes (grown by the clearances) first: apart, the links are apart too.
            const bool a_box = la[i].bound_geometry != nullptr, b_box = lb[j].bound_geometry != nullptr;
            if (!shapesCollide(a_box ? la[i].bound : la[i].shape, a_box ? *la[i].bound_geometry : *la[i].geometry,
                               a_box ? s.bound_poses[ka] : s.link_poses[ka], b_box ? lb[j].bound : lb[j].shape,
                               b_box ? *lb[j].bound_geometry : *lb[j].geometry, b_box ? s.bound_poses[kb] : s.link_poses[kb],
                               s.request, s.result))
              continue;
          }
          if (linksHit(la[i].shape, *la[i].geometry, s.link_poses[ka], lb[j].shape, *lb[j].geometry, s.link_poses[kb],
                       la[i].clearance + lb[j].clearance, s.request, s.result, s.distance_request, s.distance_result)) {
            if (why) *why = "robot " + std::to_string(a) + " hits robot " + std::to_string(b);
            return false;
          }
        }
      }
    }
  }
  return true;
}

bool ValidityChecker::isValid(const double* state, CollisionContext& ctx) const { return check(state, ctx, nullptr); }

bool ValidityChecker::isValidMoving(const double* state, const std::vector<char>& moving, CollisionContext& ctx) const {
  if (moving.size() != robots_.size()) throw std::invalid_argument("ValidityChecker: one moving flag per robot");
  return check(state, ctx, nullptr, moving.data());
}

void ValidityChecker::movingRobots(const double* a, const double* b, std::vector<char>& moving) const {
  moving.assign(robots_.size(), 0);
  for (std::size_t r = 0; r < robots_.size(); ++r)
    for (int i : robot_axes_[r])
      if (!(a[i] == b[i])) {  // NaN counts as moving: it is checked (and fails)
        moving[r] = 1;
        break;
      }
}

std::string ValidityChecker::explainInvalid(const double* state) const {
  CollisionContext ctx;
  std::string why;
  if (check(state, ctx, &why)) return {};
  return why;
}

MotionValidator::MotionValidator(std::shared_ptr<const ValidityChecker> checker, double resolution_fraction)
    : checker_(std::move(checker)), resolution_fraction_(resolution_fraction) {
  if (!checker_) throw std::invalid_argument("MotionValidator: checker is null");
  if (!(resolution_fraction_ > 0.0) || !std::isfinite(resolution_fraction_))
    throw std::invalid_argument("MotionValidator: resolution fraction must be positive and finite");
  for (double extent : checker_->space().groupExtents())
    group_resolution_.push_back(std::max(resolution_fraction_ * extent, 1e-12));
}

int MotionValidator::segmentCount(const double* a, const double* b, CollisionContext& ctx) const {
  CollisionContext::Scratch& s = *ctx.scratch_;
  const spaces::Space& space = checker_->space();
  s.displacement.resize(space.groupCount());
  space.groupDisplacement(a, b, s.displacement.data());
  return segmentCountOf(s.displacement);
}

int MotionValidator::segmentCountOf(const std::vector<double>& displacement) const {
  int n = 1;
  for (std::size_t g = 0; g < group_resolution_.size(); ++g) {
    // Saturate: a huge or NaN count must not wrap (UB) into a check of the end state alone.
    const double steps = std::ceil(displacement[g] / group_resolution_[g]);
    n = std::max(n, steps < static_cast<double>(INT_MAX) ? static_cast<int>(steps) : INT_MAX);
  }
  return n;
}

bool MotionValidator::checkMotion(const double* a, const double* b, CollisionContext& ctx) const {
  return checkSegment(a, b, ctx, nullptr);
}

bool MotionValidator::checkChangedMotion(const double* a, const double* b, CollisionContext& ctx) const {
  CollisionContext::Scratch& s = *ctx.scratch_;
  checker_->movingRobots(a, b, s.moving);
  return checkSegment(a, b, ctx, &s.moving);
}

bool MotionValidator::checkMotionOf(const double* a, const double* b, const std::vector<char>& moving,
                                    CollisionContext& ctx) const {
  if (moving.size() != checker_->robots().size()) throw std::invalid_argument("MotionValidator: one moving flag per robot");
  return checkSegment(a, b, ctx, &moving);
}

bool MotionValidator::checkSegment(const double* a, const double* b, CollisionContext& ctx,
                                   const std::vector<char>* moving) const {
  auto valid = [&](const double* q) { return moving ? checker_->isValidMoving(q, *moving, ctx) : checker_->isValid(q, ctx); };
  ++ctx.motion_checks;
  const spaces::Space& space = checker_->space();
  if (!space.reachableInTime(a, b)) return false;  // the same speed along the whole segment
  if (!valid(b)) return false;
  CollisionContext::Scratch& s = *ctx.scratch_;
  s.geodesic.reset(space, a, b);
  s.displacement.resize(space.groupCount());
  s.geodesic.groupDisplacement(s.displacement.data());
  const int n = segmentCountOf(s.displacement);
  s.interpolated.resize(space.storageSize());
  double* q = s.interpolated.data();
  // Bisection order: every i in (0, n) is odd * 2^k for exactly one k; coarse strides first.
  int stride = 1;
  while (stride * 2 < n) stride *= 2;
  int until_poll = Interrupt::kInterruptStride;
  for (; stride >= 1; stride /= 2) {
    for (int i = stride; i < n; i += 2 * stride) {
      if (--until_poll == 0) {
        if (ctx.interrupt()) return false;
        until_poll = Interrupt::kInterruptStride;
      }
      s.geodesic.point(static_cast<double>(i) / n, q);
      if (!valid(q)) return false;
    }
  }
  return true;
}

}  // namespace fibtree::collision

namespace fibtree::collision {

double MotionValidator::validFraction(const double* a, const double* b, CollisionContext& ctx) const {
  ++ctx.motion_checks;
  const spaces::Space& space = checker_->space();
  if (!space.reachableInTime(a, b)) return 0.0;  // every prefix has the segment's speed
  CollisionContext::Scratch& s = *ctx.scratch_;
  s.geodesic.reset(space, a, b);
  s.displacement.resize(space.groupCount());
  s.geodesic.groupDisplacement(s.displacement.data());
  const int n = segmentCountOf(s.displacement);
  s.interpolated.resize(space.storageSize());
  for (int i = 1; i <= n; ++i) {
    if (i % Interrupt::kInterruptStride == 0 && ctx.interrupt()) return static_cast<double>(i - 1) / n;
    const double t = static_cast<double>(i) / n;
    s.geodesic.point(t, s.interpolated.data());
    if (!checker_->isValid(s.interpolated.data(), ctx)) return static_cast<double>(i - 1) / n;
  }
  return 1.0;
}

}  // namespace fibtree::collision

namespace fibtree::collision {

std::vector<RobotPlacement> inflateForResolution(const spaces::Space& space, const std::vector<RobotPlacement>& robots,
                                                 double resolution_fraction, double scale) {
  std::vector<RobotPlacement> out;
  const auto& extents = space.groupExtents();
  for (const RobotPlacement& r : robots) {
    // The robot's group: the component that holds its first coordinate.
    int group = 0;
    for (const auto& c : space.components())
      if (r.state_offset >= c.offset && r.state_offset < c.offset + c.size) group = c.group;
    const double step = resolution_fraction * extents[group];
    std::vector<double> margins(r.model->links().size());
    bool grows = false;
    for (std::size_t l = 0; l < margins.size(); ++l) {
      margins[l] = 0.5 * step * r.model->linkSweep(l) * scale;
      grows = grows || margins[l] > 0.0;
    }
    out.push_back({grows ? std::make_shared<RobotModel>(r.model->inflated(margins)) : r.model, r.state_offset});
  }
  return out;
}

}  // namespace fibtree::collision
