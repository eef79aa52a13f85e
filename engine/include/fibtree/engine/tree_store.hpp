#pragma once
// Append-only storage of tree vertices (state + parent), safe to read while it grows.
//
// Threading: add() may be called by several threads at once (a slot is claimed with one
// fetch_add); readers never lock: size() is the published prefix, and every vertex below it is
// fully written and never changes again. Vertices live in fixed-size chunks that never move.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "fibtree/spaces/assert.hpp"

namespace fibtree::engine {

using VertexId = std::uint32_t;
inline constexpr VertexId kNoVertex = UINT32_MAX;

class TreeStore {
  struct Chunk {
    explicit Chunk(int state_size);
    ~Chunk();
    double* states;
    VertexId* parents;
    std::atomic<std::uint8_t>* ready;
  };

 public:
  static constexpr int kChunkBits = 12;  ///< 4096 vertices per chunk
  static constexpr std::size_t kChunkSize = std::size_t{1} << kChunkBits;

  /// `state_size` doubles per vertex; at most `max_vertices` vertices (memory is claimed a chunk
  /// at a time, but the bound is exact: it is the planners' max_vertices).
  explicit TreeStore(int state_size, std::size_t max_vertices = std::size_t{1} << 24);
  ~TreeStore();
  TreeStore(const TreeStore&) = delete;
  TreeStore& operator=(const TreeStore&) = delete;

  /// Appends a vertex and returns its id, or kNoVertex when the store is full.
  /// Visible to readers (size() covers it) once every earlier claimed slot is written as well.
  VertexId add(const double* state, VertexId parent);

  /// Number of published vertices: ids [0, size()) are complete and immutable.
  std::size_t size() const { return published_.load(std::memory_order_acquire); }
  std::size_t capacity() const { return capacity_; }
  int stateSize() const { return state_size_; }

  /// Requires id < size() (or that the caller added `id` itself); Debug builds check id < capacity().
  const double* state(VertexId id) const {
    FIBTREE_ASSERT(id < capacity_, "TreeStore::state: no such vertex");
    return chunks_[id >> kChunkBits].load(std::memory_order_acquire)->states + (id & (kChunkSize - 1)) * state_size_;
  }
  VertexId parent(VertexId id) const {
    FIBTREE_ASSERT(id < capacity_, "TreeStore::parent: no such vertex");
    return chunks_[id >> kChunkBits].load(std::memory_order_acquire)->parents[id & (kChunkSize - 1)];
  }

  /// Bytes held by the store.
  std::size_t memoryBytes() const;

 private:
  Chunk* chunkFor(std::size_t chunk_index);
  void publish();

  int state_size_;
  std::size_t capacity_;
  std::size_t chunk_count_;
  std::unique_ptr<std::atomic<Chunk*>[]> chunks_;
  alignas(64) std::atomic<std::size_t> claimed_{0};
  alignas(64) std::atomic<std::size_t> published_{0};
};

}  // namespace fibtree::engine
