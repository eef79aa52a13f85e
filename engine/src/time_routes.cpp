#include "time_routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fibtree::engine::detail {

namespace {

double euclidean(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

}  // namespace

RouteMemory::RouteMemory(const FibrationTree& tree, int child, int points)
    : tree_(tree), child_(child), image_(tree.node(child).children.size() == 1 ? tree.node(child).children[0] : child),
      points_(std::max(2, points)) {}

// The path's image (a heuristic: raw coordinates, Euclidean, angles not wrapped).
std::vector<std::vector<double>> RouteMemory::image(const std::vector<std::vector<double>>& path, bool of_image) const {
  std::vector<std::vector<double>> image;
  const auto size = static_cast<std::size_t>(tree_.node(image_).space.storageSize());
  for (const auto& q : path) {
    if (image_ == child_ || of_image) {
      image.push_back(q);
      continue;
    }
    std::vector<double> p(size);
    if (tree_.project(image_, q.data(), p.data())) image.push_back(std::move(p));
  }
  return image;
}

bool RouteMemory::wall(const std::vector<double>& child_state, double radius) {
  auto point = image({child_state}, false);
  if (point.empty()) return false;
  for (const auto& c : clear_)
    if (c.size() == point.front().size() && euclidean(c, point.front()) < radius) return false;
  walls_.push_back(std::move(point.front()));
  return true;
}

void RouteMemory::keepClear(const std::vector<double>& child_state) {
  auto point = image({child_state}, false);
  if (!point.empty()) clear_.push_back(std::move(point.front()));
}

double RouteMemory::clearance(const std::vector<std::vector<double>>& path, bool of_image) const {
  double least = std::numeric_limits<double>::infinity();
  if (walls_.empty()) return least;
  const auto points = image(path, of_image);
  for (const auto& w : walls_) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& a = points[i];
      const auto& b = i + 1 < points.size() ? points[i + 1] : points[i];
      if (a.size() != w.size() || b.size() != w.size()) continue;
      // Distance from w to the segment ab.
      double ab2 = 0.0, dot = 0.0;
      for (std::size_t d = 0; d < w.size(); ++d) {
        ab2 += (b[d] - a[d]) * (b[d] - a[d]);
        dot += (w[d] - a[d]) * (b[d] - a[d]);
      }
      const double f = ab2 > 0.0 ? std::clamp(dot / ab2, 0.0, 1.0) : 0.0;
      double s = 0.0;
      for (std::size_t d = 0; d < w.size(); ++d) {
        const double e = a[d] + f * (b[d] - a[d]) - w[d];
        s += e * e;
      }
      least = std::min(least, std::sqrt(s));
    }
  }
  return least;
}

std::vector<std::vector<double>> RouteMemory::route(const std::vector<std::vector<double>>& path, bool of_image) const {
  const std::vector<std::vector<double>> image = this->image(path, of_image);
  std::vector<std::vector<double>> out;
  if (image.empty()) return out;
  std::vector<double> cumulative{0.0};
  for (std::size_t i = 1; i < image.size(); ++i) cumulative.push_back(cumulative.back() + euclidean(image[i - 1], image[i]));
  const double total = cumulative.back();
  std::size_t segment = 1;
  for (int k = 0; k < points_; ++k) {
    const double s = total * k / (points_ - 1);
    while (segment + 1 < cumulative.size() && cumulative[segment] < s) ++segment;
    if (image.size() == 1 || total <= 0.0) {
      out.push_back(image.front());
      continue;
    }
    const double length = cumulative[segment] - cumulative[segment - 1];
    const double f = length > 0.0 ? std::clamp((s - cumulative[segment - 1]) / length, 0.0, 1.0) : 1.0;
    std::vector<double> p(image[segment].size());
    for (std::size_t d = 0; d < p.size(); ++d) p[d] = image[segment - 1][d] + f * (image[segment][d] - image[segment - 1][d]);
    out.push_back(std::move(p));
  }
  return out;
}

double RouteMemory::novelty(const std::vector<std::vector<double>>& route) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& other : tried_) {
    if (other.size() != route.size() || route.empty()) continue;
    double sum = 0.0;
    for (std::size_t k = 0; k < route.size(); ++k) sum += euclidean(route[k], other[k]);
    nearest = std::min(nearest, sum / static_cast<double>(route.size()));
  }
  return nearest;
}

std::size_t mostNovel(const RouteMemory& memory, const std::vector<std::vector<std::vector<double>>>& candidates,
                      bool of_image) {
  std::size_t best = 0;
  double best_novelty = -1.0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double n = memory.novelty(memory.route(candidates[i], of_image));
    if (n > best_novelty) {
      best_novelty = n;
      best = i;
    }
  }
  return best;
}

}  // namespace fibtree::engine::detail
