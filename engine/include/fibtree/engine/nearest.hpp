#pragma once
// Exact nearest-neighbour index over a TreeStore, under the space's own metric (L-infinity or L2).
//
// Structure (Bentley-Saxe): the published vertices are cut into sealed blocks indexed by immutable
// kd-trees built with nanoflann, merged like a binary counter, plus a short tail scanned linearly.
// nanoflann builds the trees; the search is ours, because nanoflann's pruning sums per-axis gaps,
// which is wrong for the max metric. Our lower bound on the distance to a kd-cell is the max (L-inf)
// or the root of the sum of squares (L2) of the per-axis gaps over the space's Euclidean axes;
// rotation axes contribute 0. Both are true lower bounds, so the result is exact, and ties are
// broken by the smaller vertex id, so it equals a brute-force scan bit for bit.
//
// Threading: nearest() may run on any number of threads while other threads call update(); it
// never takes a lock (it reads an immutable level set through an atomic pointer; retired level
// sets are freed only when no reader is inside). Readers announce themselves on one of several
// counters, one cache line each, chosen per thread, so that two threads querying the same index
// never write the same line. update() may be called by any writer after TreeStore::add; one of
// them at a time builds, the others return at once.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "fibtree/engine/tree_store.hpp"
#include "fibtree/spaces/space.hpp"

namespace fibtree::engine {

struct NearestIndexSettings {
  std::size_t tail_capacity = 128;  ///< vertices scanned linearly before they are sealed into a kd-tree
  std::size_t leaf_size = 12;       ///< kd-tree leaf size
};

/// A predicate on vertices for filtered queries (a plain function and its context, so that the
/// unfiltered search pays nothing). Called only for vertices nearer than the best accepted one.
struct VertexFilter {
  bool (*accept)(const void* context, VertexId id) = nullptr;
  const void* context = nullptr;
};

class NearestIndex {
 public:
  NearestIndex(spaces::Space space, const TreeStore& store, NearestIndexSettings settings = {});
  /// An index over a key stored after each vertex's state: `space` is the key's space, and the
  /// key of vertex id is store.state(id) + key_offset (task-space nodes index their TCPs).
  NearestIndex(spaces::Space space, const TreeStore& store, int key_offset, NearestIndexSettings settings = {});
  ~NearestIndex();
  NearestIndex(const NearestIndex&) = delete;
  NearestIndex& operator=(const NearestIndex&) = delete;

  /// Seals full tail blocks into kd-trees; call after adding vertices to the store.
  void update();

  /// Exact nearest published vertex to `query`; kNoVertex when the store is empty. Adds the
  /// number of distances it evaluated to `*evaluations` when given (a deterministic work count).
  VertexId nearest(const double* query, double* distance = nullptr, std::uint64_t* evaluations = nullptr) const;
  /// The nearest published vertex that `filter` accepts (exact, ties by the smaller id, as a scan
  /// over the accepted vertices); kNoVertex, distance infinity, when it accepts none.
  VertexId nearest(const double* query, const VertexFilter& filter, double* distance = nullptr,
                   std::uint64_t* evaluations = nullptr) const;

  std::size_t sealedCount() const;
  /// Estimated bytes the index holds per vertex: its leaf-order copy of the state, id, kd-tree
  /// permutation and nodes (steady state; a merge briefly holds the merged levels twice).
  static std::size_t bytesPerVertex(int state_size) { return 8 * static_cast<std::size_t>(state_size) + 16; }
  std::size_t levelCount() const;

 private:
  struct Level;
  struct LevelSet;
  void buildOne();
  /// Returns the number of distances evaluated.
  std::size_t searchLevel(const Level& level, const double* query, const VertexFilter* filter, double& best,
                          VertexId& best_id) const;
  VertexId search(const double* query, const VertexFilter* filter, double* distance, std::uint64_t* evaluations) const;

  spaces::Space space_;
  const TreeStore& store_;
  NearestIndexSettings settings_;
  std::vector<int> axes_;
  int key_offset_ = 0;
  struct alignas(64) ReaderSlot {
    std::atomic<int> inside{0};
  };
  static constexpr unsigned kReaderSlots = 16;
  /// The calling thread's slot; threads get distinct slots until more than kReaderSlots exist.
  static unsigned readerSlot();
  /// Marks the calling thread as reading and returns the current level set (and its slot).
  const LevelSet* enter(std::atomic<int>*& slot) const;
  static void leave(std::atomic<int>* slot) { slot->fetch_sub(1, std::memory_order_release); }
  bool noReaderInside() const;

  alignas(64) std::atomic<const LevelSet*> current_;
  std::atomic<std::size_t> sealed_{0};  ///< current_->sealed, readable without entering
  std::atomic<bool> building_{false};
  mutable ReaderSlot readers_[kReaderSlots];
  std::vector<const LevelSet*> retired_;  // touched only by the thread holding building_
};

}  // namespace fibtree::engine
