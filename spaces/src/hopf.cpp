#include "fibtree/spaces/hopf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fibtree/spaces/space.hpp"

namespace fibtree::spaces {

SpherePoint hopfProject(const std::array<double, 4>& q) {
  const auto [a, b, c, d] = q;
  const double x0 = a * a + b * b - c * c - d * d, x1 = 2 * (a * d + b * c), x2 = 2 * (b * d - a * c);
  const double r = std::sqrt(x0 * x0 + x1 * x1 + x2 * x2);
  return {std::atan2(x1, x0), std::acos(std::clamp(x2 / r, -1.0, 1.0))};
}

double hopfFiber(const std::array<double, 4>& q) { return wrapAngle(std::atan2(-q[0], q[1]) - std::numbers::pi); }

std::array<double, 3> sphereVector(const SpherePoint& p) {
  return {std::sin(p.phi) * std::cos(p.theta), std::sin(p.phi) * std::sin(p.theta), std::cos(p.phi)};
}

double hopfChartMargin(const SpherePoint& base) { return 1.0 + sphereVector(base)[0]; }

std::array<double, 4> hopfLift(const SpherePoint& base, double lambda) {
  const auto [px, py, pz] = sphereVector(base);
  const double n = std::sqrt(2.0 * (1.0 + px));
  const double t1 = (1.0 + px) / n, t2 = py / n, t3 = pz / n;
  const double l = lambda + std::numbers::pi;  // the paper's lambda' in [0, 2 pi]
  const double s = std::sin(l), c = std::cos(l);
  return {-t1 * s, t1 * c, t2 * c + t3 * s, t3 * c - t2 * s};
}

double sphereDistance(const SpherePoint& a, const SpherePoint& b) {
  const auto u = sphereVector(a), v = sphereVector(b);
  const double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot);
}

}  // namespace fibtree::spaces
