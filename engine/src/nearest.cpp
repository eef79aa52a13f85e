#include "fibtree/engine/nearest.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fibtree::engine {
namespace {

constexpr int kMaxAxes = 256;

// nanoflann dataset view of one sealed block: point i is vertex begin + i, seen on the Euclidean axes.
struct BlockView {
  const TreeStore* store;
  std::size_t begin, count;
  const int* axes;
  int key_offset;
  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return store->state(static_cast<VertexId>(begin + i))[key_offset + axes[dim]];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

// The metric type only matters to nanoflann's own search, which we never call; we use its build.
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, BlockView>, BlockView, -1,
                                                   std::uint32_t>;
using KdNode = KdTree::Node;

}  // namespace

struct NearestIndex::Level {
  BlockView view;
  std::unique_ptr<KdTree> tree;  // null when the space has no Euclidean axis (scanned linearly)
  // The block's states copied in leaf order, so a leaf scan reads memory sequentially instead of
  // chasing vertex ids through the store (a 3x difference at 100k vertices in 16-D).
  std::vector<double> states;
  std::vector<VertexId> ids;
};

struct NearestIndex::LevelSet {
  std::vector<std::shared_ptr<const Level>> levels;  // oldest (largest) first
  std::size_t sealed = 0;                             // levels cover ids [0, sealed)
};

NearestIndex::NearestIndex(spaces::Space space, const TreeStore& store, NearestIndexSettings settings)
    : NearestIndex(std::move(space), store, 0, settings) {
  if (space_.storageSize() != store_.stateSize())
    throw std::invalid_argument("NearestIndex: space and tree store disagree on the state size");
}

NearestIndex::NearestIndex(spaces::Space space, const TreeStore& store, int key_offset, NearestIndexSettings settings)
    : space_(std::move(space)), store_(store), settings_(settings), axes_(space_.euclideanAxes()),
      key_offset_(key_offset), current_(new LevelSet) {
  if (key_offset_ < 0 || key_offset_ + space_.storageSize() > store_.stateSize())
    throw std::invalid_argument("NearestIndex: the key lies outside the tree store's states");
  if (static_cast<int>(axes_.size()) > kMaxAxes) throw std::invalid_argument("NearestIndex: too many axes");
  if (settings_.tail_capacity < 1 || settings_.leaf_size < 1)
    throw std::invalid_argument("NearestIndex: tail capacity and leaf size must be >= 1");
}

NearestIndex::~NearestIndex() {
  for (const LevelSet* s : retired_) delete s;
  delete current_.load();
}

unsigned NearestIndex::readerSlot() {
  // One process-wide counter hands out slot numbers, once per thread: no solve state lives here.
  static std::atomic<unsigned> next_slot{0};
  thread_local const unsigned slot = next_slot.fetch_add(1, std::memory_order_relaxed) % kReaderSlots;
  return slot;
}

const NearestIndex::LevelSet* NearestIndex::enter(std::atomic<int>*& slot) const {
  slot = &readers_[readerSlot()].inside;
  // seq_cst with the builder's exchange and its scan of the slots: either the builder sees this
  // reader inside, or this reader sees the new set.
  slot->fetch_add(1, std::memory_order_seq_cst);
  return current_.load(std::memory_order_seq_cst);
}

bool NearestIndex::noReaderInside() const {
  for (const ReaderSlot& r : readers_)
    if (r.inside.load(std::memory_order_seq_cst) != 0) return false;
  return true;
}

std::size_t NearestIndex::sealedCount() const { return sealed_.load(std::memory_order_acquire); }

std::size_t NearestIndex::levelCount() const {
  std::atomic<int>* slot = nullptr;
  const std::size_t n = enter(slot)->levels.size();
  leave(slot);
  return n;
}

void NearestIndex::update() {
  for (;;) {
    // Only the builder replaces current_, and the builder is us or someone who will re-check.
    if (store_.size() < sealedCount() + settings_.tail_capacity) return;
    bool expected = false;
    if (!building_.compare_exchange_strong(expected, true, std::memory_order_acq_rel)) return;
    while (store_.size() >= current_.load(std::memory_order_relaxed)->sealed + settings_.tail_capacity) buildOne();
    building_.store(false, std::memory_order_release);
  }
}

void NearestIndex::buildOne() {
  const LevelSet* old = current_.load(std::memory_order_relaxed);
  auto next = std::make_unique<LevelSet>();
  next->levels = old->levels;
  next->sealed = old->sealed + settings_.tail_capacity;
  // Binary counter: absorb every newer level not larger than the block being built.
  std::size_t begin = old->sealed, count = settings_.tail_capacity;
  while (!next->levels.empty() && next->levels.back()->view.count <= count) {
    begin = next->levels.back()->view.begin;
    count += next->levels.back()->view.count;
    next->levels.pop_back();
  }
  auto level = std::make_shared<Level>();
  level->view = BlockView{&store_, begin, count, axes_.data(), key_offset_};
  if (!axes_.empty()) {
    level->tree = std::make_unique<KdTree>(static_cast<int>(axes_.size()), level->view,
                                           nanoflann::KDTreeSingleIndexAdaptorParams(settings_.leaf_size));
  }
  const std::size_t n = static_cast<std::size_t>(space_.storageSize());
  level->states.resize(count * n);
  level->ids.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto id = static_cast<VertexId>(begin + (level->tree ? level->tree->vAcc[i] : i));
    level->ids[i] = id;
    const double* src = store_.state(id) + key_offset_;
    std::copy(src, src + n, level->states.begin() + static_cast<std::ptrdiff_t>(i * n));
  }
  next->levels.push_back(std::move(level));
  const std::size_t sealed = next->sealed;
  current_.exchange(next.release(), std::memory_order_seq_cst);
  sealed_.store(sealed, std::memory_order_release);
  retired_.push_back(old);
  if (noReaderInside()) {
    for (const LevelSet* s : retired_) delete s;
    retired_.clear();
  }
}

namespace {

bool accepted(const VertexFilter* filter, VertexId id) { return !filter || filter->accept(filter->context, id); }

struct Search {
  const spaces::Space& space;
  const double* states;
  const VertexId* ids;
  std::size_t state_size;
  const int* axes;
  const double* query;
  const VertexFilter* filter;
  bool linf;
  double& best;
  VertexId& best_id;
  std::size_t evaluations = 0;
  double gaps[kMaxAxes];

  // `bound` is the lower bound in metric units (L-inf) or squared units (L2).
  bool worthVisiting(double bound) const {
    return linf ? bound <= best : bound <= best * best * (1.0 + 1e-12);
  }

  void visit(const KdNode* node, double bound) {
    if (!node->child1 && !node->child2) {
      evaluations += node->node_type.lr.right - node->node_type.lr.left;
      for (auto i = node->node_type.lr.left; i < node->node_type.lr.right; ++i) {
        const VertexId id = ids[i];
        const double d = space.distanceWithin(query, states + i * state_size, best);
        if ((d < best || (d == best && id < best_id)) && accepted(filter, id)) {
          best = d;
          best_id = id;
        }
      }
      return;
    }
    const int a = node->node_type.sub.divfeat;
    const double value = query[axes[a]];
    const double below = value - node->node_type.sub.divlow;   // > 0: right of the left cell
    const double above = node->node_type.sub.divhigh - value;  // > 0: left of the right cell
    const KdNode* nearer;
    const KdNode* farther;
    double cut;
    if (below + (-above) < 0) {  // closer to the left cell
      nearer = node->child1;
      farther = node->child2;
      cut = above;
    } else {
      nearer = node->child2;
      farther = node->child1;
      cut = below;
    }
    visit(nearer, bound);
    const double old_gap = gaps[a];
    const double gap = std::max(old_gap, cut);
    const double far_bound = linf ? std::max(bound, gap) : bound - old_gap * old_gap + gap * gap;
    if (!worthVisiting(far_bound)) return;
    gaps[a] = gap;
    visit(farther, far_bound);
    gaps[a] = old_gap;
  }
};

}  // namespace

std::size_t NearestIndex::searchLevel(const Level& level, const double* query, const VertexFilter* filter, double& best,
                                      VertexId& best_id) const {
  const std::size_t n = static_cast<std::size_t>(space_.storageSize());
  if (!level.tree || !level.tree->root_node) {
    for (std::size_t i = 0; i < level.view.count; ++i) {
      const VertexId id = level.ids[i];
      const double d = space_.distanceWithin(query, level.states.data() + i * n, best);
      if ((d < best || (d == best && id < best_id)) && accepted(filter, id)) {
        best = d;
        best_id = id;
      }
    }
    return level.view.count;
  }
  Search s{space_, level.states.data(), level.ids.data(), n, axes_.data(), query, filter,
           space_.metric() == spaces::Metric::LInfinity, best, best_id, 0, {}};
  double bound = 0.0;
  const auto& box = level.tree->root_bbox;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    const double v = query[axes_[a]];
    const double g = std::max({0.0, box[a].low - v, v - box[a].high});
    s.gaps[a] = g;
    bound = s.linf ? std::max(bound, g) : bound + g * g;
  }
  if (!s.worthVisiting(bound)) return 0;
  s.visit(level.tree->root_node, bound);
  return s.evaluations;
}

VertexId NearestIndex::nearest(const double* query, double* distance, std::uint64_t* evaluations) const {
  return search(query, nullptr, distance, evaluations);
}

VertexId NearestIndex::nearest(const double* query, const VertexFilter& filter, double* distance,
                               std::uint64_t* evaluations) const {
  return search(query, filter.accept ? &filter : nullptr, distance, evaluations);
}

VertexId NearestIndex::search(const double* query, const VertexFilter* filter, double* distance,
                              std::uint64_t* evaluations) const {
  double best = std::numeric_limits<double>::infinity();
  VertexId best_id = kNoVertex;
  std::atomic<int>* slot = nullptr;
  const LevelSet* set = enter(slot);
  std::size_t evaluated = 0;
  for (const auto& level : set->levels) evaluated += searchLevel(*level, query, filter, best, best_id);
  const std::size_t published = store_.size();
  evaluated += published - std::min(published, set->sealed);
  for (std::size_t i = set->sealed; i < published; ++i) {
    const auto id = static_cast<VertexId>(i);
    const double d = space_.distanceWithin(query, store_.state(id) + key_offset_, best);
    if ((d < best || (d == best && id < best_id)) && accepted(filter, id)) {
      best = d;
      best_id = id;
    }
  }
  leave(slot);
  if (distance) *distance = best;
  if (evaluations) *evaluations += evaluated;
  return best_id;
}

}  // namespace fibtree::engine
