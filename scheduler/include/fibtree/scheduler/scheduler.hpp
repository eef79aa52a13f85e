#pragma once
// The central importance-based scheduler, generic over a tree of work items (it knows no robots).
//
// It holds the active set (leaves first; a parent joins once all its children are solved), picks
// the next node to expand by the exponential importance 1 / (|V|^(1/n) + 1) (or uniformly, or the
// last unsolved node), skips solved nodes whose siblings are unsolved, and runs quanta of work on
// a tbb::task_arena until the stop token trips.
//
// Threading: select, markSolved, setVertexCount and the queries are safe from any thread; run()
// is called by one thread and blocks until every worker has returned.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <tbb/task_arena.h>

#include "fibtree/scheduler/selector.hpp"
#include "fibtree/scheduler/stop_token.hpp"
#include "fibtree/spaces/rng.hpp"


namespace fibtree::scheduler {

/// Runs work(0) on the calling thread and work(1..threads-1) as tasks of the current TBB arena,
/// and returns when all have. Exceptions propagate (the first one). Under ThreadSanitizer the
/// extra workers are std::threads instead: libtbb is not instrumented, so TSan cannot see its
/// hand-off of a task to a worker and would report the task's own captures as races.
void runOnWorkers(int threads, const std::function<void(int)>& work);

/// An arena of `threads` slots for solves started on the calling thread, created on first use and
/// kept for the thread's lifetime. Why not one per solve: oneTBB 2021.8 (Debian 12) keeps about
/// 4 KB of every arena that a worker joined (oneTBB issue 967), so a process running thousands
/// of solves would grow without bound. Threading: each thread has its own arenas.
tbb::task_arena& arenaFor(int threads);

/// Where a solve's workers run: an arena of its own (arenaFor), or the arena the calling thread is
/// in (an embedding program's task_arena::execute), whose thread limit then applies.
enum class ArenaChoice { Own, Caller };

/// Runs `body` inside arenaFor(threads), or directly (in the caller's arena) for Caller and for
/// one thread, which needs no arena.
void runInArena(ArenaChoice where, int threads, const std::function<void()>& body);

struct WorkItem {
  int parent = -1;    ///< index of the parent item, -1 for the root
  int dimension = 1;  ///< n in the importance criterion
  /// Multiplies the item's selection weight (a node whose iterations are worth more, e.g. a root
  /// over task-space arms once its arms are solved; 1: the paper's criterion).
  double share = 1.0;
};

class Scheduler {
 public:
  /// Items must form a tree (exactly one root, parents valid, no cycles); throws std::invalid_argument otherwise.
  Scheduler(std::vector<WorkItem> items, Selector selector = Selector::Exponential);

  int size() const { return static_cast<int>(items_.size()); }
  int root() const { return root_; }
  const std::vector<int>& children(int node) const { return children_[node]; }
  bool isActive(int node) const { return state_[node].active.load(std::memory_order_acquire); }
  bool isSolved(int node) const { return state_[node].solved.load(std::memory_order_acquire); }
  void setVertexCount(int node, std::uint64_t vertices) { state_[node].vertices.store(vertices, std::memory_order_relaxed); }
  /// Iterations in the node's quanta (default 1). select() weighs a node by importance / K, so
  /// that a node's share of *iterations* follows the importance criterion (the paper selects
  /// per iteration) whatever size its quanta have.
  void setQuantumIterations(int node, std::uint64_t k) {
    state_[node].quantum_iterations.store(std::max<std::uint64_t>(1, k), std::memory_order_relaxed);
  }

  /// Multiplies the selection weight of every selectable unsolved node (1: the paper's
  /// criterion). Such a node is the search's frontier: all its children are solved, while its
  /// solved relatives keep growing for completeness; in a prioritization chain of 16 nodes the
  /// one unsolved node otherwise gets a sixteenth of the iterations. Set before run().
  void setUnsolvedShare(double factor) { unsolved_share_ = factor; }

  /// Importance of a node from its vertex count and dimension.
  static double importance(std::uint64_t vertices, int dimension);
  /// Whether a node may be chosen now: active, and not a solved node with unsolved siblings.
  bool selectable(int node) const;
  /// Draws the next node to expand; -1 when nothing is selectable.
  int select(spaces::Rng& rng) const;
  /// Records a first solution of `node`; activates its parent once all the parent's children are
  /// solved. Returns true if this call made the node solved.
  bool markSolved(int node);

  /// Work callback: expand `node` for one quantum; `quantum` counts that node's quanta from 0;
  /// `worker` is in [0, threads).
  using Quantum = std::function<void(int node, std::uint64_t quantum, int worker)>;

  /// Runs `threads` workers, each selecting nodes and running quanta, until `stop` trips or
  /// nothing is selectable; in arenaFor(threads), or as tasks of the caller's arena (which runs
  /// them as its slots free up). A worker exception trips `stop` with Error and is rethrown here.
  void run(int threads, std::uint64_t seed, StopToken& stop, const Quantum& quantum,
           ArenaChoice where = ArenaChoice::Own);

  /// Quanta run so far on each node.
  std::uint64_t quantaRun(int node) const { return state_[node].quanta.load(std::memory_order_relaxed); }

 private:
  struct NodeState {
    std::atomic<bool> active{false};
    std::atomic<bool> solved{false};
    std::atomic<std::uint64_t> vertices{0};
    std::atomic<std::uint64_t> quanta{0};
    std::atomic<std::uint64_t> quantum_iterations{1};
  };

  std::vector<WorkItem> items_;
  std::vector<std::vector<int>> children_;
  std::unique_ptr<NodeState[]> state_;
  Selector selector_;
  double unsolved_share_ = 1.0;
  int root_ = -1;
};

}  // namespace fibtree::scheduler
