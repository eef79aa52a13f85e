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

Segment fromOmpl(ob::ReedsSheppStateSpace::ReedsSheppPathSegmentType type) {
  switch (type) {
    case ob::ReedsSheppStateSpace::RS_LEFT: return Segment::Left;
    case ob::ReedsSheppStateSpace::RS_STRAIGHT: return Segment::Straight;
    case ob::ReedsSheppStateSpace::RS_RIGHT: return Segment::Right;
    case ob::ReedsSheppStateSpace::RS_NOP: break;
  }
  return Segment::None;
}

// How far (in turning radii) a goal may sit off a two-segment curve and still be taken as on it.
constexpr double kOnCurve = 1e-9;

void consider(Segment first, double first_length, Segment second, double second_length, Curve& best) {
  const double total = std::abs(first_length) + std::abs(second_length);
  if (!(total < best.total - 1e-12)) return;  // ties stay with OMPL's answer
  best = Curve{};
  best.type[0] = first;
  best.type[1] = second;
  best.length[0] = first_length;
  best.length[1] = second_length;
  best.total = total;
}

// The unit car from the origin, heading 0, to (x, y, phi) with one left arc and one straight (in
// either order, either direction). OMPL's CSC formulas reject these when rounding makes the
// missing third segment's length -1e-15, so goals lying on an arc-then-straight curve (which is
// exactly where interpolation puts them) would get a longer detour instead.
void tryArcAndStraight(double x, double y, double phi, Segment turn, Curve& best) {
  const double s = std::sin(phi), c = std::cos(phi);
  {  // arc to heading phi, ending at (sin phi, 1 - cos phi); the rest must run along phi
    const double dx = x - s, dy = y - (1.0 - c);
    if (std::abs(-dx * s + dy * c) <= kOnCurve) consider(turn, phi, Segment::Straight, dx * c + dy * s, best);
  }
  {  // straight along heading 0, then the arc
    if (std::abs(y - (1.0 - c)) <= kOnCurve) consider(Segment::Straight, x - s, turn, phi, best);
  }
}

}  // namespace

ReedsSheppCurves::ReedsSheppCurves(double turning_radius) : rho_(turning_radius), ompl_(turning_radius) {}

Curve ReedsSheppCurves::shortest(const double* a, const double* b) const {
  const StackSE2 sa(a), sb(b);
  const ob::ReedsSheppStateSpace::ReedsSheppPath path = ompl_.reedsShepp(sa.get(), sb.get());
  Curve best;
  for (int i = 0; i < 5; ++i) {
    best.type[i] = fromOmpl(path.type_[i]);
    best.length[i] = path.length_[i];
  }
  best.total = path.length();
  // b in a's frame, in turning radii; right turns are left turns of the mirrored goal.
  const double c = std::cos(a[2]), s = std::sin(a[2]);
  const double dx = (b[0] - a[0]) / rho_, dy = (b[1] - a[1]) / rho_;
  const double x = c * dx + s * dy, y = -s * dx + c * dy, phi = wrapAngle(b[2] - a[2]);
  tryArcAndStraight(x, y, phi, Segment::Left, best);
  tryArcAndStraight(x, -y, -phi, Segment::Right, best);
  return best;
}

void ReedsSheppCurves::walk(const double* a, const Curve& curve, double t, double* out) const {
  // Integrate the unit-radius car from the origin with a's heading; `left` is the arc length
  // still to drive.
  double left = t * curve.total;
  double x = 0.0, y = 0.0, phi = a[2];
  for (int i = 0; i < 5 && left > 0.0; ++i) {
    const double len = curve.length[i];
    const double v = len < 0.0 ? std::max(-left, len) : std::min(left, len);
    left -= std::abs(v);
    switch (curve.type[i]) {
      case Segment::Left:  // centre of the turn at heading + 90 degrees
        x += std::sin(phi + v) - std::sin(phi);
        y += std::cos(phi) - std::cos(phi + v);
        phi += v;
        break;
      case Segment::Right:  // centre at heading - 90 degrees
        x += std::sin(phi) - std::sin(phi - v);
        y += std::cos(phi - v) - std::cos(phi);
        phi -= v;
        break;
      case Segment::Straight:
        x += v * std::cos(phi);
        y += v * std::sin(phi);
        break;
      case Segment::None: break;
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
  walk(a, shortest(a, b), t, out);
}

}  // namespace fibtree::spaces::detail
