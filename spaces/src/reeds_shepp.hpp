#pragma once
// Internal: the Reeds-Shepp curves of one car component, on top of OMPL's shortest-path solver.
// Kept out of the public header so that only fibtree_spaces sees OMPL.
//
// Threading: immutable after construction and shared by every copy of the Space that holds it;
// OMPL's reedsShepp() is const and touches only its arguments and the turning radius.
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

namespace fibtree::spaces::detail {

enum class Segment : unsigned char { None, Left, Straight, Right };

/// A Reeds-Shepp word: up to five arcs or straights, lengths signed (negative = reversing) and in
/// units of the turning radius (an arc's length is its angle).
struct Curve {
  Segment type[5] = {Segment::None, Segment::None, Segment::None, Segment::None, Segment::None};
  double length[5] = {0, 0, 0, 0, 0};
  double total = 0.0;  ///< sum of |length|
};

class ReedsSheppCurves {
 public:
  explicit ReedsSheppCurves(double turning_radius);

  double turningRadius() const { return rho_; }
  /// Shortest curve from a to b (each x, y, yaw).
  Curve shortest(const double* a, const double* b) const;
  /// Length of the shortest curve in world units.
  double distance(const double* a, const double* b) const { return rho_ * shortest(a, b).total; }
  /// The point a fraction t of the way along the shortest curve; exact at t = 0 and 1; out may alias a or b.
  void interpolate(const double* a, const double* b, double t, double* out) const;
  /// The point at arc length t x curve.total along `curve` from `a` (no snapping to an end); out may alias a.
  void walk(const double* a, const Curve& curve, double t, double* out) const;

 private:
  double rho_;
  ompl::base::ReedsSheppStateSpace ompl_;
};

}  // namespace fibtree::spaces::detail
