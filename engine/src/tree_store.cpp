#include "fibtree/engine/tree_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace fibtree::engine {

TreeStore::Chunk::Chunk(int state_size)
    : states(new double[kChunkSize * static_cast<std::size_t>(state_size)]),
      parents(new VertexId[kChunkSize]),
      ready(new std::atomic<std::uint8_t>[kChunkSize]) {
  for (std::size_t i = 0; i < kChunkSize; ++i) ready[i].store(0, std::memory_order_relaxed);
}

TreeStore::Chunk::~Chunk() {
  delete[] states;
  delete[] parents;
  delete[] ready;
}

TreeStore::TreeStore(int state_size, std::size_t max_vertices) : state_size_(state_size) {
  if (state_size < 1) throw std::invalid_argument("TreeStore: state size must be >= 1");
  if (max_vertices < 1) throw std::invalid_argument("TreeStore: capacity must be >= 1");
  max_vertices = std::min<std::size_t>(max_vertices, kNoVertex - 1);
  chunk_count_ = (max_vertices + kChunkSize - 1) / kChunkSize;
  capacity_ = max_vertices;
  chunks_.reset(new std::atomic<Chunk*>[chunk_count_]);
  for (std::size_t i = 0; i < chunk_count_; ++i) chunks_[i].store(nullptr, std::memory_order_relaxed);
  chunks_[0].store(new Chunk(state_size_), std::memory_order_release);
}

TreeStore::~TreeStore() {
  for (std::size_t i = 0; i < chunk_count_; ++i) delete chunks_[i].load(std::memory_order_relaxed);
}

TreeStore::Chunk* TreeStore::chunkFor(std::size_t index) {
  Chunk* chunk = chunks_[index].load(std::memory_order_acquire);
  if (chunk) return chunk;
  // Whoever first needs a chunk allocates it; a loser of the race frees its copy.
  auto* fresh = new Chunk(state_size_);
  if (chunks_[index].compare_exchange_strong(chunk, fresh, std::memory_order_acq_rel)) return fresh;
  delete fresh;
  return chunk;
}

VertexId TreeStore::add(const double* state, VertexId parent) {
  const std::size_t id = claimed_.fetch_add(1, std::memory_order_relaxed);
  if (id >= capacity_) {
    claimed_.fetch_sub(1, std::memory_order_relaxed);
    return kNoVertex;
  }
  Chunk* chunk = chunkFor(id >> kChunkBits);
  const std::size_t slot = id & (kChunkSize - 1);
  std::copy(state, state + state_size_, chunk->states + slot * state_size_);
  chunk->parents[slot] = parent;
  // seq_cst on both sides: two writers finishing at once cannot both miss each other's slot.
  chunk->ready[slot].store(1, std::memory_order_seq_cst);
  publish();
  return static_cast<VertexId>(id);
}

void TreeStore::publish() {
  // Advance the published prefix over every ready slot; any writer may do it for the others.
  std::size_t p = published_.load(std::memory_order_acquire);
  while (p < claimed_.load(std::memory_order_acquire)) {
    Chunk* chunk = chunks_[p >> kChunkBits].load(std::memory_order_acquire);
    if (!chunk || !chunk->ready[p & (kChunkSize - 1)].load(std::memory_order_seq_cst)) return;
    if (published_.compare_exchange_weak(p, p + 1, std::memory_order_acq_rel, std::memory_order_acquire)) ++p;
  }
}

std::size_t TreeStore::memoryBytes() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < chunk_count_; ++i)
    if (chunks_[i].load(std::memory_order_relaxed))
      n += kChunkSize * (state_size_ * sizeof(double) + sizeof(VertexId) + 1);
  return n + chunk_count_ * sizeof(void*);
}

}  // namespace fibtree::engine
