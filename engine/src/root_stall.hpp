#pragma once
// Internal: whether a root has stopped gaining on its goal (issue 13, docs/DESIGN.md "Search
// tails"). The prioritized fallback chain used to start after a fixed number of root iterations;
// where an iteration costs milliseconds (Reeds-Shepp curves, 16 drones, mesh manipulators) that
// number came seconds after the root had stalled, or never. A root that has run `patience`
// iterations since its best goal distance last fell by a relative `min_gain` counts as stalled.
// The watch reads only the root's own counters and vertices, so at one thread the moment it
// fires is a function of the seed.
//
// Threading: update() from any worker after a root quantum (one updates at a time, the others
// skip); stalled() lock-free from any worker.
#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>

#include "node_planner.hpp"

namespace fibtree::engine::detail {

class RootStallWatch {
 public:
  /// `patience` 0: never stalled.
  explicit RootStallWatch(std::uint64_t patience, double min_gain = 0.01) : patience_(patience), min_gain_(min_gain) {}

  /// Scans the root's vertices added since the last call (goal distances of new vertices only).
  void update(const NodePlanner& root) {
    if (patience_ == 0 || stalled_.load(std::memory_order_relaxed)) return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const std::size_t n = root.vertices();
    for (; scanned_ < n; ++scanned_) {
      const double d = root.setup().goal->distance(root.store().state(static_cast<VertexId>(scanned_)));
      if (d < best_ * (1.0 - min_gain_) || (best_ == std::numeric_limits<double>::infinity())) {
        best_ = d;
        gained_at_ = root.iterations();
      }
    }
    if (root.iterations() >= gained_at_ + patience_) stalled_.store(true, std::memory_order_relaxed);
  }

  /// Counts the root as stalled now (its section search found no order of its children's paths).
  void markStalled() {
    if (patience_ > 0) stalled_.store(true, std::memory_order_relaxed);
  }

  bool stalled() const { return stalled_.load(std::memory_order_relaxed); }
  double bestGoalDistance() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return best_;
  }

 private:
  std::uint64_t patience_;
  double min_gain_;
  mutable std::mutex mutex_;  // the update path only
  std::size_t scanned_ = 0;
  double best_ = std::numeric_limits<double>::infinity();
  std::uint64_t gained_at_ = 0;
  std::atomic<bool> stalled_{false};
};

}  // namespace fibtree::engine::detail
