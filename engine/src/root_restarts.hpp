#pragma once
// Internal: restarts of a stalled root with growing (Luby) budgets, keeping the work below it.
// A root that has not solved within unit x luby(k) iterations of its k-th attempt is replaced by
// a fresh one (same setup: restriction sampling over the children's trees as they are now, a new
// section search); the children keep their trees and paths. Retired roots stay alive until the
// solve ends (a worker may still be in a quantum on one, and if that quantum solves it, its path
// is as good as any), so nothing is freed under a reader.
//
// Threading: current() from any worker; afterQuantum() from any worker (one restarts at a time,
// the others go on with the root they hold).
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "node_planner.hpp"

namespace fibtree::engine::detail {

/// The Luby sequence 1, 1, 2, 1, 1, 2, 4, 1, ... (i from 1).
inline std::uint64_t luby(std::uint64_t i) {
  for (std::uint64_t k = 1;; ++k) {
    const std::uint64_t full = (std::uint64_t{1} << k) - 1;  // 2^k - 1
    if (i == full) return std::uint64_t{1} << (k - 1);
    if (i < full) return luby(i - ((std::uint64_t{1} << (k - 1)) - 1));
  }
}

class RootRestarts {
 public:
  /// `first` is the solve's root (owned by the caller); `unit` 0 disables restarts.
  RootRestarts(NodePlanner& first, NodeSetup setup, std::uint64_t unit)
      : setup_(std::move(setup)), unit_(unit), current_(&first), all_{&first} {}

  NodePlanner& current() const { return *current_.load(std::memory_order_acquire); }
  int restarts() const { return restarts_.load(std::memory_order_relaxed); }

  /// After a quantum on `root`: restarts when its budget is spent. Returns the new root, or null.
  NodePlanner* afterQuantum(const NodePlanner& root) {
    if (unit_ == 0 || root.solved() || &root != &current()) return nullptr;
    const std::uint64_t attempt = static_cast<std::uint64_t>(restarts_.load(std::memory_order_relaxed)) + 1;
    if (root.iterations() < unit_ * luby(attempt)) return nullptr;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);  // the restart path only
    if (!lock.owns_lock() || &root != &current()) return nullptr;
    owned_.push_back(std::make_unique<NodePlanner>(setup_));
    NodePlanner* next = owned_.back().get();
    all_.push_back(next);
    restarts_.fetch_add(1, std::memory_order_relaxed);
    current_.store(next, std::memory_order_release);
    return next;
  }

  /// Every root so far, first included (call when the workers have returned).
  const std::vector<NodePlanner*>& all() const { return all_; }
  /// A solved root, else the current one (when the workers have returned).
  const NodePlanner& best() const {
    for (const NodePlanner* r : all_)
      if (r->solved()) return *r;
    return current();
  }

 private:
  NodeSetup setup_;
  std::uint64_t unit_;
  std::atomic<NodePlanner*> current_;
  std::atomic<int> restarts_{0};
  std::mutex mutex_;
  std::vector<std::unique_ptr<NodePlanner>> owned_;
  std::vector<NodePlanner*> all_;
};

}  // namespace fibtree::engine::detail
