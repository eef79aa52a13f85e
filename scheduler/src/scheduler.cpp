#include "fibtree/scheduler/scheduler.hpp"

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace fibtree::scheduler {

#if defined(__SANITIZE_THREAD__)
#define FIBTREE_WORKERS_ARE_THREADS 1
#endif

tbb::task_arena& arenaFor(int threads) {
  thread_local std::map<int, std::unique_ptr<tbb::task_arena>> arenas;
  auto& arena = arenas[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(threads);
  return *arena;
}

void runInArena(ArenaChoice where, int threads, const std::function<void()>& body) {
  if (where == ArenaChoice::Caller || threads <= 1)
    body();
  else
    arenaFor(threads).execute(body);
}

void runOnWorkers(int threads, const std::function<void(int)>& work) {
  if (threads <= 1) {
    work(0);
    return;
  }
#ifdef FIBTREE_WORKERS_ARE_THREADS
  std::vector<std::thread> extra;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  for (int w = 1; w < threads; ++w)
    extra.emplace_back([&, w] {
      try {
        work(w);
      } catch (...) {
        errors[static_cast<std::size_t>(w)] = std::current_exception();
      }
    });
  try {
    work(0);
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (auto& t : extra) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
#else
  tbb::task_group group;
  for (int w = 1; w < threads; ++w) group.run([&work, w] { work(w); });
  try {
    work(0);
  } catch (...) {
    group.wait();
    throw;
  }
  group.wait();
#endif
}

Scheduler::Scheduler(std::vector<WorkItem> items, Selector selector)
    : items_(std::move(items)), children_(items_.size()), state_(new NodeState[items_.size()]), selector_(selector) {
  const int n = static_cast<int>(items_.size());
  if (n == 0) throw std::invalid_argument("scheduler: no work items");
  for (int i = 0; i < n; ++i) {
    const int p = items_[i].parent;
    if (p == -1) {
      if (root_ != -1) throw std::invalid_argument("scheduler: more than one root");
      root_ = i;
    } else if (p < 0 || p >= n || p == i) {
      throw std::invalid_argument("scheduler: item " + std::to_string(i) + " has an invalid parent");
    } else {
      children_[p].push_back(i);
    }
    if (items_[i].dimension < 1) throw std::invalid_argument("scheduler: item dimension must be >= 1");
  }
  if (root_ == -1) throw std::invalid_argument("scheduler: no root (cycle)");
  // Every item must reach the root within n steps, else there is a cycle.
  for (int i = 0; i < n; ++i) {
    int k = i, steps = 0;
    while (items_[k].parent != -1 && steps <= n) {
      k = items_[k].parent;
      ++steps;
    }
    if (steps > n) throw std::invalid_argument("scheduler: cycle through item " + std::to_string(i));
  }
  for (int i = 0; i < n; ++i)
    if (children_[i].empty()) state_[i].active.store(true, std::memory_order_relaxed);
}

double Scheduler::importance(std::uint64_t vertices, int dimension) {
  return 1.0 / (std::pow(static_cast<double>(vertices), 1.0 / dimension) + 1.0);
}

bool Scheduler::selectable(int node) const {
  if (!isActive(node)) return false;
  if (!isSolved(node)) return true;
  const int p = items_[node].parent;
  if (p < 0) return false;  // a solved root is done
  for (int sibling : children_[p])
    if (!isSolved(sibling)) return false;
  // All siblings solved: the parent is active now, but the node stays selectable (it keeps growing).
  return true;
}

int Scheduler::select(spaces::Rng& rng) const {
  const int n = size();
  if (n == 1) return selectable(0) ? 0 : -1;
  double total = 0.0;
  int count = 0, last_unsolved = -1;
  // Small trees (at most a few dozen nodes): two passes over a stack buffer are cheaper than a heap.
  double weights[64];
  std::vector<double> heap_weights;
  double* w = weights;
  if (n > 64) {
    heap_weights.resize(n);
    w = heap_weights.data();
  }
  for (int i = 0; i < n; ++i) {
    w[i] = 0.0;
    if (!selectable(i)) continue;
    ++count;
    if (!isSolved(i)) last_unsolved = i;
    const double k = static_cast<double>(state_[i].quantum_iterations.load(std::memory_order_relaxed));
    const double share = isSolved(i) ? items_[i].share : items_[i].share * unsolved_share_;
    switch (selector_) {
      case Selector::Exponential: w[i] = share * importance(state_[i].vertices.load(std::memory_order_relaxed), items_[i].dimension) / k; break;
      case Selector::Uniform: w[i] = share / k; break;
      case Selector::LastNode: break;
    }
    total += w[i];
  }
  if (count == 0) return -1;
  if (selector_ == Selector::LastNode) {
    if (last_unsolved >= 0) return last_unsolved;
    for (int i = n - 1; i >= 0; --i)
      if (selectable(i)) return i;
    return -1;
  }
  double r = rng.uniform01() * total;
  int chosen = -1;
  for (int i = 0; i < n; ++i) {
    if (w[i] <= 0.0) continue;
    chosen = i;
    if (r < w[i]) break;
    r -= w[i];
  }
  return chosen;
}

bool Scheduler::markSolved(int node) {
  if (state_[node].solved.exchange(true, std::memory_order_acq_rel)) return false;
  const int p = items_[node].parent;
  if (p < 0) return true;
  for (int sibling : children_[p])
    if (!isSolved(sibling)) return true;
  state_[p].active.store(true, std::memory_order_release);
  return true;
}

void Scheduler::run(int threads, std::uint64_t seed, StopToken& stop, const Quantum& quantum, ArenaChoice where) {
  if (threads < 1) throw std::invalid_argument("scheduler: threads must be >= 1");
  std::exception_ptr error;
  std::mutex error_mutex;  // taken only on the exceptional path
  auto worker = [&](int w) {
    spaces::Rng rng(spaces::streamSeed(seed, 0x5eed, static_cast<std::uint64_t>(w)));
    try {
      while (!stop.stopRequested()) {
        const int node = select(rng);
        if (node < 0) break;
        const std::uint64_t q = state_[node].quanta.fetch_add(1, std::memory_order_relaxed);
        quantum(node, q, w);
      }
    } catch (...) {
      stop.requestStop(StopReason::Error);
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  auto body = [&] {
    if (threads == 1) {
      worker(0);
      return;
    }
    runOnWorkers(threads, worker);
  };
  runInArena(where, threads, body);
  if (error) std::rethrow_exception(error);
}

}  // namespace fibtree::scheduler
