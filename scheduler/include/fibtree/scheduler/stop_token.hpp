#pragma once
// One stop token through every solve: a flag any thread may trip plus a deadline.
// Threading: all members are safe to call concurrently from any thread.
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

  void setTimeLimit(double time_limit_s);
  void setDeadline(Clock::time_point deadline) { deadline_ns_.store(deadline.time_since_epoch().count(), std::memory_order_relaxed); }
  Clock::time_point deadline() const { return Clock::time_point(Clock::duration(deadline_ns_.load(std::memory_order_relaxed))); }

  /// Trips the token; the first reason recorded wins. Returns true if this call tripped it.
  bool requestStop(StopReason reason);
  /// True once tripped or past the deadline (which trips it with TimeLimit).
  bool stopRequested() const {
    if (reason_.load(std::memory_order_acquire) != 0) return true;
    if (Clock::now().time_since_epoch().count() < deadline_ns_.load(std::memory_order_relaxed)) return false;
    const_cast<StopToken*>(this)->requestStop(StopReason::TimeLimit);
    return true;
  }
  StopReason reason() const { return static_cast<StopReason>(reason_.load(std::memory_order_acquire)); }

 private:
  std::atomic<int> reason_{0};
  std::atomic<Clock::rep> deadline_ns_{Clock::duration::max().count()};
};

}  // namespace fibtree::scheduler
