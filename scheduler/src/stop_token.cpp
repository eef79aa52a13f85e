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

bool StopToken::requestStop(StopReason reason) {
  int expected = 0;
  return reason_.compare_exchange_strong(expected, static_cast<int>(reason), std::memory_order_acq_rel);
}

}  // namespace fibtree::scheduler
