#include "reeds_shepp.hpp"

#include <algorithm>
#include <cmath>

#include "fibtree/spaces/space.hpp"

namespace fibtree::spaces::detail {
namespace {

namespace ob = ompl::base;

// An SE(2) state that lives on the stack: OMPL's allocState() would cost two heap allocations per
// distance call. OMPL only reads through the component pointers.
class StackSE2 {
 public:
  explicit StackSE2(const double* q) {
    xy_values_[0] = q[0];
    xy_values_[1] = q[1];
    xy_.values = xy_values_;
    yaw_.value = q[2];
    parts_[0] = &xy_;
    parts_[1] = &yaw_;
    se2_.components = parts_;
  }
  StackSE2(const StackSE2&) = delete;
  StackSE2& operator=(const StackSE2&) = delete;
  ~StackSE2() { se2_.components = nullptr; }  // not OMPL's to free

  const ob::State* get() const { return &se2_; }

 private:
  double xy_values_[2];
  ob::RealVectorStateSpace::StateType xy_;
  ob::SO2StateSpace::StateType yaw_;
  ob::State* parts_[2];
  ob::SE2StateSpace::StateType se2_;
};

}  // namespace

ReedsSheppCurves::ReedsSheppCurves(double turning_radius) : rho_(turning_radius), ompl_(turning_radius) {}

ReedsSheppCurves::Path ReedsSheppCurves::shortest(const double* a, const double* b) const {
  const StackSE2 sa(a), sb(b);
  return ompl_.reedsShepp(sa.get(), sb.get());
}

void ReedsSheppCurves::walk(const double* a, const Path& path, double t, double* out) const {
  using Seg = ob::ReedsSheppStateSpace::ReedsSheppPathSegmentType;
  // Integrate the unit-radius car from the origin with a's heading; segment lengths are signed
  // (negative = reversing), and `left` is the arc length still to drive.
  double left = t * path.length();
  double x = 0.0, y = 0.0, phi = a[2];
  for (int i = 0; i < 5 && left > 0.0; ++i) {
    const double len = path.length_[i];
    const double v = len < 0.0 ? std::max(-left, len) : std::min(left, len);
    left -= std::abs(v);
    switch (path.type_[i]) {
      case Seg::RS_LEFT:  // centre of the turn at heading + 90 degrees
        x += std::sin(phi + v) - std::sin(phi);
        y += std::cos(phi) - std::cos(phi + v);
        phi += v;
        break;
      case Seg::RS_RIGHT:  // centre at heading - 90 degrees
        x += std::sin(phi) - std::sin(phi - v);
        y += std::cos(phi - v) - std::cos(phi);
        phi -= v;
        break;
      case Seg::RS_STRAIGHT:
        x += v * std::cos(phi);
        y += v * std::sin(phi);
        break;
      case Seg::RS_NOP: break;
    }
  }
  out[0] = a[0] + rho_ * x;
  out[1] = a[1] + rho_ * y;
  out[2] = wrapAngle(phi);
}

void ReedsSheppCurves::interpolate(const double* a, const double* b, double t, double* out) const {
  // The ends are returned exactly: the solver's curve can miss b by rounding.
  if (t >= 1.0) {
    std::copy(b, b + 3, out);
    return;
  }
  if (t <= 0.0) {
    std::copy(a, a + 3, out);
    return;
  }
  const Path path = shortest(a, b);
  const double start[3] = {a[0], a[1], a[2]};  // out may alias a
  walk(start, path, t, out);
}

}  // namespace fibtree::spaces::detail
