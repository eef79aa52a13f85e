#include "fibtree/spaces/space.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "reeds_shepp.hpp"

namespace fibtree::spaces {
namespace {

constexpr double kPi = std::numbers::pi;

// Quaternions are (w, x, y, z).
// Rotation angle between two unit quaternions. 4 atan2(|a - b|, |a + b|) (with b's sign flipped
// onto a's hemisphere) stays exact near zero, where acos(|a.b|) loses half its digits.
double quaternionAngle(const double* a, const double* b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const double s = dot < 0.0 ? -1.0 : 1.0;
  double diff = 0.0, sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    diff += (a[i] - s * b[i]) * (a[i] - s * b[i]);
    sum += (a[i] + s * b[i]) * (a[i] + s * b[i]);
  }
  return 4.0 * std::atan2(std::sqrt(diff), std::sqrt(sum));
}

void normalizeQuaternion(double* q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n > 0.0) {
    for (int i = 0; i < 4; ++i) q[i] /= n;
  } else {
    q[0] = 1.0;
    q[1] = q[2] = q[3] = 0.0;
  }
}

void slerp(const double* a, const double* b, double t, double* out) {
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  double sign = 1.0;
  if (dot < 0.0) {
    dot = -dot;
    sign = -1.0;
  }
  double wa, wb;
  if (dot > 0.9995) {  // nearly parallel: linear blend is accurate and avoids 0/0
    wa = 1.0 - t;
    wb = t * sign;
  } else {
    const double theta = std::acos(dot);
    const double s = std::sin(theta);
    wa = std::sin((1.0 - t) * theta) / s;
    wb = std::sin(t * theta) / s * sign;
  }
  double r[4];
  for (int i = 0; i < 4; ++i) r[i] = wa * a[i] + wb * b[i];
  normalizeQuaternion(r);
  std::copy(r, r + 4, out);
}

void multiplyQuaternion(const double* a, const double* b, double* out) {
  const double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  const double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  const double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  const double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
  out[0] = w;
  out[1] = x;
  out[2] = y;
  out[3] = z;
}

// Rotation angle of one component's displacement (the term the metrics combine).
inline double angleBetween(double a, double b) { return std::abs(wrapAngle(b - a)); }

}  // namespace

double wrapAngle(double angle) {
  if (angle >= -kPi && angle < kPi) return angle;
  double r = std::fmod(angle + kPi, 2.0 * kPi);
  if (r < 0.0) r += 2.0 * kPi;
  return r - kPi;
}

Space& Space::addReal(std::span<const double> lower, std::span<const double> upper, int group) {
  if (lower.size() != upper.size() || lower.empty())
    throw SpaceError("R^n component: lower and upper bounds must be non-empty and of equal length");
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]))
      throw SpaceError("R^n component: bounds must be finite");
    if (lower[i] > upper[i]) throw SpaceError("R^n component: lower bound above upper bound");
    // Extents set the check resolution: an infinite one would check a motion at its end only.
    if (!std::isfinite(upper[i] - lower[i])) throw SpaceError("R^n component: bounds too far apart (extent overflows)");
  }
  const int n = static_cast<int>(lower.size());
  components_.push_back({ComponentKind::Real, storage_, n, n, group});
  curves_.push_back(nullptr);
  lower_.insert(lower_.end(), lower.begin(), lower.end());
  upper_.insert(upper_.end(), upper.begin(), upper.end());
  finish();
  return *this;
}

Space& Space::addTime(double max_time, double max_velocity, int group) {
  if (!(max_time > 0.0) || !std::isfinite(max_time)) throw SpaceError("time component: max_time must be finite and > 0");
  if (!(max_velocity > 0.0) || !std::isfinite(max_velocity))
    throw SpaceError("time component: max_velocity must be finite and > 0");
  if (timeAxis(group) >= 0) throw SpaceError("time component: the group already has a time coordinate");
  Component c{ComponentKind::Real, storage_, 1, 1, group};
  c.time = true;
  c.max_velocity = max_velocity;
  components_.push_back(c);
  curves_.push_back(nullptr);
  lower_.push_back(0.0);
  upper_.push_back(max_time);
  finish();
  return *this;
}

int Space::timeAxis(int group) const {
  for (const Component& c : components_)
    if (c.time && c.group == group) return c.offset;
  return -1;
}

double Space::maxVelocity(int group) const {
  for (const Component& c : components_)
    if (c.time && c.group == group) return c.max_velocity;
  return 0.0;
}

double Space::configDistance(const double* a, const double* b, int group) const {
  double sq = 0.0;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    if (c.group != group || c.time) continue;
    const double* pa = a + c.offset;
    const double* pb = b + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
      case ComponentKind::ReedsShepp:  // x, y and yaw as stored, the yaw wrapped
        for (int i = 0; i < c.size; ++i) {
          const double d = c.kind == ComponentKind::ReedsShepp && i == 2 ? angleBetween(pa[i], pb[i]) : pa[i] - pb[i];
          sq += d * d;
        }
        break;
      case ComponentKind::SO2: {
        const double d = angleBetween(pa[0], pb[0]);
        sq += d * d;
        break;
      }
      case ComponentKind::SO3: {
        const double d = quaternionAngle(pa, pb);
        sq += d * d;
        break;
      }
    }
  }
  return std::sqrt(sq);
}

bool Space::reachableInTime(const double* a, const double* b) const {
  if (!timed_) return true;
  for (const Component& c : components_) {
    if (!c.time) continue;
    const double dt = b[c.offset] - a[c.offset];
    if (!(dt >= 0.0)) return false;
    const double move = configDistance(a, b, c.group);
    if (move > c.max_velocity * dt * (1.0 + 1e-9) + 1e-12) return false;
  }
  return true;
}

Space& Space::addSO2(int group) {
  components_.push_back({ComponentKind::SO2, storage_, 1, 1, group});
  curves_.push_back(nullptr);
  lower_.push_back(-kPi);
  upper_.push_back(kPi);
  finish();
  return *this;
}

Space& Space::addSO3(int group) {
  components_.push_back({ComponentKind::SO3, storage_, 4, 3, group});
  curves_.push_back(nullptr);
  for (int i = 0; i < 4; ++i) {
    lower_.push_back(-1.0);
    upper_.push_back(1.0);
  }
  finish();
  return *this;
}

Space& Space::addReedsShepp(std::span<const double> lower_xy, std::span<const double> upper_xy,
                            double turning_radius, int group) {
  if (lower_xy.size() != 2 || upper_xy.size() != 2)
    throw SpaceError("Reeds-Shepp component: needs two lower and two upper bounds (x, y)");
  for (std::size_t i = 0; i < 2; ++i) {
    if (!std::isfinite(lower_xy[i]) || !std::isfinite(upper_xy[i]))
      throw SpaceError("Reeds-Shepp component: bounds must be finite");
    if (lower_xy[i] > upper_xy[i]) throw SpaceError("Reeds-Shepp component: lower bound above upper bound");
    if (!std::isfinite(upper_xy[i] - lower_xy[i]))
      throw SpaceError("Reeds-Shepp component: bounds too far apart (extent overflows)");
  }
  if (!(turning_radius > 0.0) || !std::isfinite(turning_radius))
    throw SpaceError("Reeds-Shepp component: turning radius must be positive and finite");
  components_.push_back({ComponentKind::ReedsShepp, storage_, 3, 3, group});
  curves_.push_back(std::make_shared<const detail::ReedsSheppCurves>(turning_radius));
  lower_.insert(lower_.end(), {lower_xy[0], lower_xy[1], -kPi});
  upper_.insert(upper_.end(), {upper_xy[0], upper_xy[1], kPi});
  finish();
  return *this;
}

Space& Space::append(const Space& other, int group_offset) {
  for (const Component& c : other.components_) {
    Component copy = c;
    copy.offset = storage_ + c.offset;
    copy.group = c.group + group_offset;
    components_.push_back(copy);
  }
  curves_.insert(curves_.end(), other.curves_.begin(), other.curves_.end());  // shared, never copied
  lower_.insert(lower_.end(), other.lower_.begin(), other.lower_.end());
  upper_.insert(upper_.end(), other.upper_.begin(), other.upper_.end());
  finish();
  return *this;
}

Space& Space::setMetric(Metric metric) {
  metric_ = metric;
  finish();
  return *this;
}

Space Space::realVector(std::span<const double> lower, std::span<const double> upper) {
  Space s;
  s.addReal(lower, upper);
  return s;
}

Space Space::se2(std::span<const double> lower_xy, std::span<const double> upper_xy) {
  Space s;
  s.addReal(lower_xy, upper_xy).addSO2();
  return s;
}

Space Space::se3(std::span<const double> lower_xyz, std::span<const double> upper_xyz) {
  Space s;
  s.addReal(lower_xyz, upper_xyz).addSO3();
  return s;
}

void Space::finish() {
  storage_ = 0;
  dof_ = 0;
  group_count_ = 0;
  all_real_ = true;
  timed_ = false;
  has_curves_ = false;
  euclidean_axes_.clear();
  for (const Component& c : components_) {
    timed_ = timed_ || c.time;
    has_curves_ = has_curves_ || c.kind == ComponentKind::ReedsShepp;
    storage_ = std::max(storage_, c.offset + c.size);
    dof_ += c.dof;
    group_count_ = std::max(group_count_, c.group + 1);
    if (c.kind == ComponentKind::Real) {
      for (int i = 0; i < c.size; ++i) euclidean_axes_.push_back(c.offset + i);
    } else {
      all_real_ = false;
      // A car's curve is at least as long as the chord between its positions; the yaw bounds nothing.
      if (c.kind == ComponentKind::ReedsShepp) {
        euclidean_axes_.push_back(c.offset);
        euclidean_axes_.push_back(c.offset + 1);
      }
    }
  }
  // Extents: L-infinity takes the largest per-DoF range, L2 the diagonal; a rotation spans pi.
  group_extent_.assign(group_count_, 0.0);
  double max_term = 0.0, sum_squares = 0.0;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    double group_sq = 0.0;
    if (c.kind == ComponentKind::Real) {
      for (int i = 0; i < c.size; ++i) {
        const double side = upper_[c.offset + i] - lower_[c.offset + i];
        max_term = std::max(max_term, side);
        group_sq += side * side;
      }
    } else if (c.kind == ComponentKind::ReedsShepp) {
      // Box diagonal plus a half turn: the scale of the longest curves (a car turning round in place
      // drives about pi x its radius).
      const double extent = std::hypot(upper_[c.offset] - lower_[c.offset], upper_[c.offset + 1] - lower_[c.offset + 1]) +
                            kPi * curves_[k]->turningRadius();
      max_term = std::max(max_term, extent);
      group_sq = extent * extent;
    } else {
      max_term = std::max(max_term, kPi);
      group_sq = kPi * kPi;
    }
    sum_squares += group_sq;
    double& g = group_extent_[c.group];
    g = std::sqrt(g * g + group_sq);
  }
  max_extent_ = metric_ == Metric::LInfinity ? max_term : std::sqrt(sum_squares);
}

double Space::distance(const double* a, const double* b) const {
  if (all_real_) {
    if (metric_ == Metric::LInfinity) {
      double m = 0.0;
      for (int i = 0; i < storage_; ++i) m = std::max(m, std::abs(a[i] - b[i]));
      return m;
    }
    double s = 0.0;
    for (int i = 0; i < storage_; ++i) {
      const double d = a[i] - b[i];
      s += d * d;
    }
    return std::sqrt(s);
  }
  double m = 0.0, s = 0.0;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    const double* pa = a + c.offset;
    const double* pb = b + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) {
          const double d = std::abs(pa[i] - pb[i]);
          m = std::max(m, d);
          s += d * d;
        }
        break;
      case ComponentKind::ReedsShepp: {  // the curve length is the car's single term
        const double d = curves_[k]->distance(pa, pb);
        m = std::max(m, d);
        s += d * d;
        break;
      }
      case ComponentKind::SO2: {
        const double d = angleBetween(pa[0], pb[0]);
        m = std::max(m, d);
        s += d * d;
        break;
      }
      case ComponentKind::SO3: {
        const double d = quaternionAngle(pa, pb);
        m = std::max(m, d);
        s += d * d;
        break;
      }
    }
  }
  return metric_ == Metric::LInfinity ? m : std::sqrt(s);
}

double Space::distanceWithin(const double* a, const double* b, double bound) const {
  if (!has_curves_) return distance(a, b);
  // Pass 1: the exact terms of every other component, and per car the larger of its chord and its
  // turn x radius (a curve's arcs turn it by at least its heading change). Shrunk (by 1e-9, and
  // 1e-8 radii: the solver accepts curves that miss the goal by 1e-9 radii) so that rounding can
  // never make the bound exceed the exact distance.
  double exact_max = 0.0, low_max = 0.0, low_sum = 0.0;
  // The cars by their lower bounds, so that pass 2 solves the likeliest to exceed the bound first.
  constexpr std::size_t kSortedCars = 32;
  std::pair<double, std::size_t> cars[kSortedCars];
  std::size_t car_count = 0;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    const double* pa = a + c.offset;
    const double* pb = b + c.offset;
    double d = 0.0;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) {
          const double di = std::abs(pa[i] - pb[i]);
          exact_max = std::max(exact_max, di);
          low_sum += di * di;
        }
        continue;
      case ComponentKind::ReedsShepp: {
        const double rho = curves_[k]->turningRadius();
        const double chord = std::hypot(pa[0] - pb[0], pa[1] - pb[1]);
        const double turn = rho * angleBetween(pa[2], pb[2]);
        d = std::max(0.0, std::max(chord, turn) * (1.0 - 1e-9) - 1e-8 * rho);
        low_max = std::max(low_max, d);
        if (car_count < kSortedCars) cars[car_count] = {d, k};
        ++car_count;
        low_sum += d * d;
        continue;
      }
      case ComponentKind::SO2: d = angleBetween(pa[0], pb[0]); break;
      case ComponentKind::SO3: d = quaternionAngle(pa, pb); break;
    }
    exact_max = std::max(exact_max, d);
    low_sum += d * d;
  }
  if (metric_ == Metric::L2) {
    const double low = std::sqrt(low_sum) * (1.0 - 1e-12);  // a sum in another order than distance()'s
    return low > bound ? low : distance(a, b);
  }
  double m = std::max(exact_max, low_max);
  if (m > bound) return m;
  // Pass 2 (L-infinity): the curves, stopping at the first above the bound. A maximum does not
  // depend on the order of its terms, so within the bound this is distance(a, b) exactly.
  m = exact_max;
  if (car_count <= kSortedCars) {
    std::sort(cars, cars + car_count, [](const auto& x, const auto& y) { return x.first > y.first; });
    for (std::size_t i = 0; i < car_count; ++i) {
      const Component& c = components_[cars[i].second];
      m = std::max(m, curves_[cars[i].second]->distance(a + c.offset, b + c.offset));
      if (m > bound) return m;
    }
    return m;
  }
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    if (c.kind != ComponentKind::ReedsShepp) continue;
    m = std::max(m, curves_[k]->distance(a + c.offset, b + c.offset));
    if (m > bound) return m;
  }
  return m;
}

void Space::groupDisplacement(const double* a, const double* b, double* out) const {
  groupDisplacementAlong(a, b, nullptr, out);
}

void Space::groupDisplacementAlong(const double* a, const double* b, const detail::Curve* curves,
                                   double* out) const {
  std::fill(out, out + group_count_, 0.0);
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    const double* pa = a + c.offset;
    const double* pb = b + c.offset;
    double sq = 0.0;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) sq += (pa[i] - pb[i]) * (pa[i] - pb[i]);
        break;
      case ComponentKind::ReedsShepp: {
        // The car sweeps its curve, not the chord. A body point r from the car's origin moves at
        // most s (1 + r / radius) over a curve of length s; dividing s by a radius below 1 keeps
        // that within (1 + r) x the displacement, the bound SE(2) displacements also obey.
        const double length = curves ? curves_[k]->turningRadius() * (curves++)->total : curves_[k]->distance(pa, pb);
        const double d = length / std::min(1.0, curves_[k]->turningRadius());
        sq = d * d;
        break;
      }
      case ComponentKind::SO2: {
        const double d = angleBetween(pa[0], pb[0]);
        sq = d * d;
        break;
      }
      case ComponentKind::SO3: {
        const double d = quaternionAngle(pa, pb);
        sq = d * d;
        break;
      }
    }
    out[c.group] = std::sqrt(out[c.group] * out[c.group] + sq);
  }
}

void Space::interpolate(const double* a, const double* b, double t, double* out) const {
  interpolateAlong(a, b, t, nullptr, out);
}

void Space::interpolateAlong(const double* a, const double* b, double t, const detail::Curve* curves,
                             double* out) const {
  // The ends exactly, as the other components return them: a + (b - a) can miss b by an ulp, which
  // puts a goal on a bound (airship-coordination's x = -1.5) out of bounds at t = 1.
  if (t >= 1.0) {
    std::copy(b, b + storage_, out);
    return;
  }
  if (all_real_) {
    for (int i = 0; i < storage_; ++i) out[i] = a[i] + t * (b[i] - a[i]);
    return;
  }
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    const double* pa = a + c.offset;
    const double* pb = b + c.offset;
    double* po = out + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) po[i] = pa[i] + t * (pb[i] - pa[i]);
        break;
      case ComponentKind::ReedsShepp:
        if (!curves)
          curves_[k]->interpolate(pa, pb, t, po);
        else if (t >= 1.0)  // the ends exactly, as ReedsSheppCurves::interpolate returns them
          std::copy(pb, pb + 3, po);
        else if (t <= 0.0)
          std::copy(pa, pa + 3, po);
        else
          curves_[k]->walk(pa, *curves, t, po);
        if (curves) ++curves;
        break;
      case ComponentKind::SO2:
        po[0] = t >= 1.0 ? pb[0] : wrapAngle(pa[0] + t * wrapAngle(pb[0] - pa[0]));
        break;
      case ComponentKind::SO3:
        if (t >= 1.0)
          std::copy(pb, pb + 4, po);
        else
          slerp(pa, pb, t, po);
        break;
    }
  }
}

void Space::sampleUniform(Rng& rng, double* out) const {
  for (const Component& c : components_) {
    double* po = out + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) po[i] = rng.uniform(lower_[c.offset + i], upper_[c.offset + i]);
        break;
      case ComponentKind::SO2:
        po[0] = rng.uniform(-kPi, kPi);
        break;
      case ComponentKind::ReedsShepp:
        for (int i = 0; i < 2; ++i) po[i] = rng.uniform(lower_[c.offset + i], upper_[c.offset + i]);
        po[2] = rng.uniform(-kPi, kPi);
        break;
      case ComponentKind::SO3: {  // Shoemake's uniform quaternion
        const double u1 = rng.uniform01(), u2 = rng.uniform(0, 2 * kPi), u3 = rng.uniform(0, 2 * kPi);
        const double r1 = std::sqrt(1.0 - u1), r2 = std::sqrt(u1);
        po[0] = r2 * std::cos(u3);
        po[1] = r1 * std::sin(u2);
        po[2] = r1 * std::cos(u2);
        po[3] = r2 * std::sin(u3);
        break;
      }
    }
  }
}

void Space::sampleUniformNear(Rng& rng, const double* center, double radius, double* out) const {
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const Component& c = components_[k];
    const double* pc = center + c.offset;
    double* po = out + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) {
          const double lo = std::max(lower_[c.offset + i], pc[i] - radius);
          const double hi = std::min(upper_[c.offset + i], pc[i] + radius);
          po[i] = lo <= hi ? rng.uniform(lo, hi) : std::clamp(pc[i], lower_[c.offset + i], upper_[c.offset + i]);
        }
        break;
      case ComponentKind::ReedsShepp: {
        for (int i = 0; i < 2; ++i) {
          const double lo = std::max(lower_[c.offset + i], pc[i] - radius);
          const double hi = std::min(upper_[c.offset + i], pc[i] + radius);
          po[i] = lo <= hi ? rng.uniform(lo, hi) : std::clamp(pc[i], lower_[c.offset + i], upper_[c.offset + i]);
        }
        // Turning by an angle drives at least angle x radius, so a curve of `radius` turns at most this.
        const double turn = std::min(radius / curves_[k]->turningRadius(), kPi);
        po[2] = wrapAngle(pc[2] + rng.uniform(-turn, turn));
        break;
      }
      case ComponentKind::SO2:
        po[0] = wrapAngle(pc[0] + rng.uniform(-radius, radius));
        break;
      case ComponentKind::SO3: {  // rotate by a random axis and an angle up to radius
        double axis[3] = {rng.gaussian(), rng.gaussian(), rng.gaussian()};
        const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        const double angle = rng.uniform(0.0, std::min(radius, kPi));
        const double s = n > 0 ? std::sin(angle / 2) / n : 0.0;
        const double delta[4] = {std::cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s};
        double q[4];
        multiplyQuaternion(delta, pc, q);
        normalizeQuaternion(q);
        std::copy(q, q + 4, po);
        break;
      }
    }
  }
}

bool Space::isFinite(const double* q) const {
  for (int i = 0; i < storage_; ++i)
    if (!std::isfinite(q[i])) return false;
  return true;
}

bool Space::satisfiesBounds(const double* q) const {
  for (const Component& c : components_) {
    const double* p = q + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i)
          if (!(p[i] >= lower_[c.offset + i] && p[i] <= upper_[c.offset + i])) return false;
        break;
      case ComponentKind::SO2:
        if (!(p[0] >= -kPi && p[0] <= kPi)) return false;
        break;
      case ComponentKind::ReedsShepp:
        for (int i = 0; i < 2; ++i)
          if (!(p[i] >= lower_[c.offset + i] && p[i] <= upper_[c.offset + i])) return false;
        if (!(p[2] >= -kPi && p[2] <= kPi)) return false;
        break;
      case ComponentKind::SO3: {
        const double n = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3];
        if (!(std::abs(n - 1.0) < 1e-9)) return false;
        break;
      }
    }
  }
  return true;
}

void Space::enforceBounds(double* q) const {
  for (const Component& c : components_) {
    double* p = q + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) p[i] = std::clamp(p[i], lower_[c.offset + i], upper_[c.offset + i]);
        break;
      case ComponentKind::SO2:
        p[0] = wrapAngle(p[0]);
        break;
      case ComponentKind::ReedsShepp:
        for (int i = 0; i < 2; ++i) p[i] = std::clamp(p[i], lower_[c.offset + i], upper_[c.offset + i]);
        p[2] = wrapAngle(p[2]);
        break;
      case ComponentKind::SO3:
        normalizeQuaternion(p);
        break;
    }
  }
}

void Space::fromConfig(std::span<const double> config, double* out) const {
  if (static_cast<int>(config.size()) != dof_)
    throw SpaceError("configuration has " + std::to_string(config.size()) + " values, the space has " +
                     std::to_string(dof_) + " DoF");
  std::size_t k = 0;
  for (const Component& c : components_) {
    double* po = out + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) po[i] = config[k++];
        break;
      case ComponentKind::SO2:
        po[0] = config[k++];
        break;
      case ComponentKind::ReedsShepp:  // (x, y, yaw) as stored
        for (int i = 0; i < 3; ++i) po[i] = config[k++];
        break;
      case ComponentKind::SO3: {
        const double yaw = config[k], pitch = config[k + 1], roll = config[k + 2];
        k += 3;
        const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
        const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
        const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
        po[0] = cr * cp * cy + sr * sp * sy;
        po[1] = sr * cp * cy - cr * sp * sy;
        po[2] = cr * sp * cy + sr * cp * sy;
        po[3] = cr * cp * sy - sr * sp * cy;
        break;
      }
    }
  }
}

void Space::toConfig(const double* q, double* out) const {
  std::size_t k = 0;
  for (const Component& c : components_) {
    const double* p = q + c.offset;
    switch (c.kind) {
      case ComponentKind::Real:
        for (int i = 0; i < c.size; ++i) out[k++] = p[i];
        break;
      case ComponentKind::SO2:
        out[k++] = p[0];
        break;
      case ComponentKind::ReedsShepp:
        for (int i = 0; i < 3; ++i) out[k++] = p[i];
        break;
      case ComponentKind::SO3: {
        const double w = p[0], x = p[1], y = p[2], z = p[3];
        out[k++] = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
        out[k++] = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
        out[k++] = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
        break;
      }
    }
  }
}

std::vector<double> Space::fromConfig(std::span<const double> config) const {
  std::vector<double> q(storage_);
  fromConfig(config, q.data());
  return q;
}

std::vector<double> Space::toConfig(const double* q) const {
  std::vector<double> c(dof_);
  toConfig(q, c.data());
  return c;
}

std::string Space::describe() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    if (i) out << " x ";
    switch (c.kind) {
      case ComponentKind::Real:
        if (c.time)
          out << "T[v<=" << c.max_velocity << "]";
        else
          out << "R^" << c.size;
        break;
      case ComponentKind::SO2: out << "SO(2)"; break;
      case ComponentKind::SO3: out << "SO(3)"; break;
      case ComponentKind::ReedsShepp: {
        out << "RS(2)";
        const double rho = curves_[i]->turningRadius();
        if (rho != 1.0) out << "[r=" << rho << "]";
        break;
      }
    }
  }
  return out.str();
}

Geodesic::Geodesic() = default;
Geodesic::Geodesic(const Space& space, const double* a, const double* b) { reset(space, a, b); }
Geodesic::Geodesic(const Geodesic&) = default;
Geodesic::Geodesic(Geodesic&&) noexcept = default;
Geodesic& Geodesic::operator=(const Geodesic&) = default;
Geodesic& Geodesic::operator=(Geodesic&&) noexcept = default;
Geodesic::~Geodesic() = default;

void Geodesic::reset(const Space& space, const double* a, const double* b) {
  space_ = &space;
  const int n = space.storageSize();
  a_.assign(a, a + n);
  b_.assign(b, b + n);
  curves_.clear();
  if (!space.has_curves_) return;
  for (std::size_t k = 0; k < space.components_.size(); ++k) {
    const Component& c = space.components_[k];
    if (c.kind == ComponentKind::ReedsShepp) curves_.push_back(space.curves_[k]->shortest(a + c.offset, b + c.offset));
  }
}

void Geodesic::point(double t, double* out) const {
  if (!space_) throw SpaceError("Geodesic: point() before reset()");
  space_->interpolateAlong(a_.data(), b_.data(), t, curves_.empty() ? nullptr : curves_.data(), out);
}

void Geodesic::groupDisplacement(double* out) const {
  if (!space_) throw SpaceError("Geodesic: groupDisplacement() before reset()");
  space_->groupDisplacementAlong(a_.data(), b_.data(), curves_.empty() ? nullptr : curves_.data(), out);
}

}  // namespace fibtree::spaces
