#pragma once
// A stop token: a flag any thread may trip, a deadline, and optionally a parent token it follows.
//
// fibtree never writes into a token it was given: each solve makes a token of its own whose parent
// is the caller's (as OMPL composes termination conditions), and trips only that one (solved,
// limits, its own deadline). So one caller token may be shared by concurrent solves (the first to
// finish does not stop the others) and reused for the next solve.
//
// Threading: all members are safe to call concurrently from any thread. A parent must outlive
// its children.
#include <atomic>
#include <chrono>

namespace fibtree::scheduler {

enum class StopReason : int { None = 0, Solved, TimeLimit, Cancelled, VertexLimit, MemoryLimit, Error };

class StopToken {
 public:
  using Clock = std::chrono::steady_clock;

  StopToken() = default;
  /// A token that trips by itself `time_limit_s` seconds from now (infinite or huge: never).
  explicit StopToken(double time_limit_s) { setTimeLimit(time_limit_s); }
  /// A token that also trips when `parent` does (a null parent: none). It only reads the parent.
  explicit StopToken(const StopToken* parent) : parent_(parent) {}
  StopToken(const StopToken&) = delete;
  StopToken& operator=(const StopToken&) = delete;

  void setTimeLimit(double time_limit_s);
  void setDeadline(Clock::time_point deadline) { deadline_ns_.store(deadline.time_since_epoch().count(), std::memory_order_relaxed); }
  /// This token's own deadline (the parent's is not folded in).
  Clock::time_point deadline() const { return Clock::time_point(Clock::duration(deadline_ns_.load(std::memory_order_relaxed))); }
  const StopToken* parent() const { return parent_; }

  /// Trips the token; the first reason recorded wins. Returns true if this call tripped it.
  bool requestStop(StopReason reason) { return trip(reason); }
  /// Clears the reason, so that a cancelled token can serve again (the deadline stays).
  void reset() { reason_.store(0, std::memory_order_release); }

  /// True once tripped, past its deadline (which trips it with TimeLimit), or once an ancestor
  /// reads stopped (which trips this token with the ancestor's TimeLimit, or else Cancelled).
  bool stopRequested() const {
    if (reason_.load(std::memory_order_acquire) != 0) return true;
    if (parent_ == nullptr) {
      if (Clock::now().time_since_epoch().count() < deadline_ns_.load(std::memory_order_relaxed)) return false;
      trip(StopReason::TimeLimit);
      return true;
    }
    return followParent();
  }
  StopReason reason() const { return static_cast<StopReason>(reason_.load(std::memory_order_acquire)); }

 private:
  bool trip(StopReason reason) const;
  bool followParent() const;

  // mutable: a token that reads its deadline as passed records that (a cache of the answer).
  mutable std::atomic<int> reason_{0};
  std::atomic<Clock::rep> deadline_ns_{Clock::duration::max().count()};
  const StopToken* parent_ = nullptr;
};

}  // namespace fibtree::scheduler
