#pragma once
// Confidence intervals for success rates (every rate fibtree's benchmark tables and success graphs
// print carries one).
#include <algorithm>
#include <cmath>

namespace fibtree::cli {

struct RateInterval {
  double low = 0.0, high = 1.0;
};

/// Wilson score interval for `successes` out of `trials` (95 % by default): unlike the normal
/// approximation it stays inside [0, 1] and is not empty at 0/n or n/n. trials == 0: [0, 1].
inline RateInterval wilsonInterval(int successes, int trials, double z = 1.959963984540054) {
  if (trials <= 0) return {};
  const double n = trials, p = static_cast<double>(successes) / n, z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace fibtree::cli
