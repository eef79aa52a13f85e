#include "fibtree/scheduler/stop_token.hpp"

#include <cmath>

namespace fibtree::scheduler {

void StopToken::setTimeLimit(double time_limit_s) {
  if (!(time_limit_s < 1e9)) {  // infinite, NaN-free huge: no deadline
    deadline_ns_.store(Clock::duration::max().count(), std::memory_order_relaxed);
    return;
  }
  const auto now = Clock::now();
  const auto span = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(0.0, time_limit_s)));
  setDeadline(now + span);
}

bool StopToken::trip(StopReason reason) const {
  int expected = 0;
  return reason_.compare_exchange_strong(expected, static_cast<int>(reason), std::memory_order_acq_rel);
}

// One clock read for the whole chain: the earliest deadline decides. Ancestors are only read
// (their reason flags and deadlines), never tripped.
bool StopToken::followParent() const {
  Clock::rep deadline = deadline_ns_.load(std::memory_order_relaxed);
  for (const StopToken* t = parent_; t != nullptr; t = t->parent_) {
    const int reason = t->reason_.load(std::memory_order_acquire);
    if (reason != 0) {
      trip(reason == static_cast<int>(StopReason::TimeLimit) ? StopReason::TimeLimit : StopReason::Cancelled);
      return true;
    }
    deadline = std::min(deadline, t->deadline_ns_.load(std::memory_order_relaxed));
  }
  if (Clock::now().time_since_epoch().count() < deadline) return false;
  trip(StopReason::TimeLimit);
  return true;
}

}  // namespace fibtree::scheduler
