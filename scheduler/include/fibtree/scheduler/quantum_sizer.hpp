#pragma once
// Adaptive quantum size: how many RRT iterations the next quantum of a node runs.
//
// A quantum should carry about 50-100 us of work: long enough that the per-quantum costs (select,
// counters, an RNG stream) vanish, short enough that the scheduler re-decides often, siblings
// interleave and a newly activated parent gets workers soon. Iteration costs differ by three
// orders of magnitude between nodes (a 2-D disk with closed-form checks vs a 6-D node of cars), so
// a fixed K is wrong for most of them.
//
// The size of quantum q of node i also decides which iterations draw from the RNG stream
// (seed, i, q), so it must not depend on timing wherever the result must not:
//   - Proxy (one thread, and --deterministic at any thread count): K follows the node's own work
//     counters: state checks (weighed by the node's check weight, its robot count: a check of k
//     robots tests k robots), distances evaluated by nearest queries (they grow with the tree and
//     dominate with cheap checks) and a fixed cost per iteration (sampling, bookkeeping), in units
//     of one single-robot state check. These counters depend only on the node's RNG streams and trees,
//     so K is a deterministic function of the seed as long as records arrive in a deterministic
//     order: the one-thread loop and the deterministic rounds' serial merge both guarantee that.
//   - WallTime (free-running, several threads; results are timing-dependent there anyway): K
//     follows the measured time per iteration, which also captures what the proxy cannot see
//     (a mesh check costs 100x a closed-form one).
//   - Fixed: K = initial always.
// Both adaptive modes keep an exponential moving average of the cost per iteration, per node, and
// set K = target / cost, clamped to [min, max].
//
// Threading: iterations() and record() are safe from any thread at once (relaxed atomics, one
// cache line per node). Concurrent records of one node may overwrite each other's average: a
// heuristic input, never a correctness one.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace fibtree::scheduler {

enum class QuantumMode { Fixed, Proxy, WallTime };

struct QuantumSettings {
  std::uint64_t initial = 16;       ///< K of a node's first quantum (and always, in Fixed mode)
  std::uint64_t min = 1;            ///< bounds of K
  std::uint64_t max = 4096;
  double target_us = 75.0;          ///< WallTime: wall time per quantum
  /// Proxy: work units per quantum. A unit is one single-robot state check; a nearest-query
  /// distance counts `units_per_distance`, every iteration `units_per_iteration` on top.
  /// Calibrated on the disk scenarios (closed-form checks: about 0.05 us per unit), see
  /// docs/DESIGN.md.
  double target_units = 1536.0;
  double units_per_distance = 0.5;
  double units_per_iteration = 2.0;
  double smoothing = 0.25;          ///< weight of the newest quantum in the moving average
};

class QuantumSizer {
 public:
  /// One node per entry of `check_weights` (Proxy: units per state check of that node, >= 0).
  /// Throws std::invalid_argument unless 1 <= min <= initial <= max and the targets are > 0.
  QuantumSizer(std::vector<double> check_weights, QuantumMode mode, QuantumSettings settings = {});

  QuantumMode mode() const { return mode_; }
  const QuantumSettings& settings() const { return settings_; }

  /// Iterations for the next quantum of `node`, in [min, max].
  std::uint64_t iterations(int node) const { return cost_[node].k.load(std::memory_order_relaxed); }

  /// What one quantum did (Proxy reads the counts, WallTime the time).
  struct Work {
    std::uint64_t iterations = 0;
    std::uint64_t state_checks = 0;
    std::uint64_t distance_evaluations = 0;
    std::uint64_t elapsed_ns = 0;
  };
  /// After a quantum of `node`. A quantum that ran no iteration (stopped, or solved at once)
  /// teaches nothing and is ignored.
  void record(int node, const Work& work);

 private:
  struct alignas(64) NodeCost {
    std::atomic<double> per_iteration{0.0};  ///< units or ns per iteration; 0: nothing measured yet
    std::atomic<std::uint64_t> k{0};
  };

  QuantumMode mode_;
  QuantumSettings settings_;
  std::vector<double> check_weights_;
  std::unique_ptr<NodeCost[]> cost_;
};

}  // namespace fibtree::scheduler
