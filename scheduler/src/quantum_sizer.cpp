#include "fibtree/scheduler/quantum_sizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fibtree::scheduler {

QuantumSizer::QuantumSizer(std::vector<double> check_weights, QuantumMode mode, QuantumSettings settings)
    : mode_(mode), settings_(settings), check_weights_(std::move(check_weights)) {
  const int nodes = static_cast<int>(check_weights_.size());
  if (nodes < 1) throw std::invalid_argument("quantum sizer: no nodes");
  for (double w : check_weights_)
    if (!(w >= 0.0) || !std::isfinite(w)) throw std::invalid_argument("quantum sizer: check weights must be >= 0");
  if (!(settings_.min >= 1 && settings_.min <= settings_.initial && settings_.initial <= settings_.max))
    throw std::invalid_argument("quantum sizer: bounds must satisfy 1 <= min <= initial <= max");
  if (!(settings_.target_us > 0.0) || !(settings_.target_units > 0.0) || !(settings_.units_per_iteration >= 0.0) ||
      !(settings_.units_per_distance >= 0.0) ||
      !(settings_.smoothing > 0.0 && settings_.smoothing <= 1.0))
    throw std::invalid_argument("quantum sizer: targets must be > 0 and smoothing in (0, 1]");
  cost_.reset(new NodeCost[static_cast<std::size_t>(nodes)]);
  for (int i = 0; i < nodes; ++i) cost_[i].k.store(settings_.initial, std::memory_order_relaxed);
}

void QuantumSizer::record(int node, const Work& work) {
  if (mode_ == QuantumMode::Fixed || work.iterations == 0) return;
  const double n = static_cast<double>(work.iterations);
  const double sample =
      mode_ == QuantumMode::Proxy
          ? (check_weights_[static_cast<std::size_t>(node)] * static_cast<double>(work.state_checks) +
             settings_.units_per_distance * static_cast<double>(work.distance_evaluations)) / n +
                settings_.units_per_iteration
          : static_cast<double>(work.elapsed_ns) / n;
  NodeCost& c = cost_[node];
  const double old = c.per_iteration.load(std::memory_order_relaxed);
  const double w = settings_.smoothing;
  // One sample moves the average at most 4x up: a worker preempted mid-quantum (wall time) must
  // not collapse K for the quanta after it.
  const double avg = old > 0.0 ? (1.0 - w) * old + w * std::min(sample, 4.0 * old) : sample;
  c.per_iteration.store(avg, std::memory_order_relaxed);
  const double target = mode_ == QuantumMode::Proxy ? settings_.target_units : settings_.target_us * 1e3;
  // A zero cost (no clock tick, or a proxy without per-iteration units) means "very cheap".
  const double ideal = avg > 0.0 ? target / avg : static_cast<double>(settings_.max);
  const double k = std::clamp(std::round(ideal), static_cast<double>(settings_.min), static_cast<double>(settings_.max));
  c.k.store(static_cast<std::uint64_t>(k), std::memory_order_relaxed);
}

}  // namespace fibtree::scheduler
