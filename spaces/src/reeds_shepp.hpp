#pragma once
// Internal: the Reeds-Shepp curves of one car component, on top of OMPL's shortest-path solver.
// Kept out of the public header so that only fibtree_spaces sees OMPL.
//
// Threading: immutable after construction and shared by every copy of the Space that holds it;
// OMPL's reedsShepp() is const and touches only its arguments and the turning radius.
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

namespace fibtree::spaces::detail {

class ReedsSheppCurves {
 public:
  using Path = ompl::base::ReedsSheppStateSpace::ReedsSheppPath;

  explicit ReedsSheppCurves(double turning_radius);

  double turningRadius() const { return rho_; }
  /// Shortest curve from a to b (each x, y, yaw); segment lengths in units of the turning radius.
  Path shortest(const double* a, const double* b) const;
  /// Length of the shortest curve in world units.
  double distance(const double* a, const double* b) const { return rho_ * shortest(a, b).length(); }
  /// The point a fraction t of the way along the shortest curve; out may alias a or b.
  void interpolate(const double* a, const double* b, double t, double* out) const;
  /// The point at arc parameter t * length along `path` starting from `a` (no endpoint snapping).
  void walk(const double* a, const Path& path, double t, double* out) const;

 private:
  double rho_;
  ompl::base::ReedsSheppStateSpace ompl_;
};

}  // namespace fibtree::spaces::detail
