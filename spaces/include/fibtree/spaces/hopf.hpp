#pragma once
// The Hopf fibration S^3 -> S^2 (spec A.9; the paper's appendix): unit quaternions (rotations, up
// to sign) over the sphere of directions, the fiber a circle. Used as a worked example of a
// fibration that is not a coordinate map: project, lift, and the closed-form fiber coordinate.
//
// Conventions: q = (w, x, y, z) unit; base point (theta, phi) with theta = atan2(x1, x0) in
// [-pi, pi] and phi = arccos(x2) in [0, pi] for the image x = (w^2 + x^2 - y^2 - z^2,
// 2(wz + xy), 2(xz - wy)); fiber coordinate lambda in [-pi, pi). The lift is singular at the base
// point (-1, 0, 0) (theta = +-pi, phi = pi/2), where no chart of this form exists.
// Threading: pure functions.
#include <array>

namespace fibtree::spaces {

struct SpherePoint {
  double theta = 0.0;  ///< azimuth in [-pi, pi]
  double phi = 0.0;    ///< polar angle in [0, pi]
};

/// The base point of a unit quaternion.
SpherePoint hopfProject(const std::array<double, 4>& q);
/// The fiber coordinate of a unit quaternion (closed form: wrap(atan2(-w, x) - pi)).
double hopfFiber(const std::array<double, 4>& q);
/// The quaternion over `base` at fiber coordinate `lambda`: hopfProject(hopfLift(b, l)) == b and
/// hopfLift(hopfProject(q), hopfFiber(q)) == q (not just up to sign), away from the singular point.
std::array<double, 4> hopfLift(const SpherePoint& base, double lambda);
/// How close a base point is to the lift's singular point (1 + p_x, 0 there, 2 at the opposite pole).
double hopfChartMargin(const SpherePoint& base);
/// The unit vector of a base point.
std::array<double, 3> sphereVector(const SpherePoint& base);
/// Great-circle angle between two base points.
double sphereDistance(const SpherePoint& a, const SpherePoint& b);

}  // namespace fibtree::spaces
