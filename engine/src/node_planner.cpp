#include "node_planner.hpp"

#include "fibtree/engine/problem.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "fibtree/engine/shortcut.hpp"
#include "shortcut_step.hpp"

namespace fibtree::engine {

ProblemGoal::ProblemGoal(const Problem& problem) : problem_(problem) {}
bool ProblemGoal::satisfied(const double* q) const { return problem_.inGoal(q); }
void ProblemGoal::sampleGoal(spaces::Rng& rng, double* out) const {
  std::copy(problem_.goal.begin(), problem_.goal.end(), out);
  // A task goal is a TCP region: each goal sample is another IK solution of its targets (one
  // lifted state would pull every arm towards one joint configuration out of a continuum).
  if (problem_.goal_map && !problem_.goal_map->lift(problem_.goal_task.data(), rng, out))
    std::copy(problem_.goal.begin(), problem_.goal.end(), out);
  // A time goal: the goal configuration at a time uniform in the window (spec A.7.4).
  if (problem_.goal_time_axis >= 0)
    out[problem_.goal_time_axis] =
        problem_.goal_time_min + rng.uniform01() * (problem_.goal_time_max - problem_.goal_time_min);
}
double ProblemGoal::distance(const double* q) const {
  return std::max(0.0, problem_.goalDistance(q) - problem_.goal_threshold);
}

void PathSnapshot::at(const spaces::Space& space, double s, double* out) const {
  const double total = cumulative.back();
  if (states.size() == 1 || total <= 0.0) {
    std::copy(states.front().begin(), states.front().end(), out);
    return;
  }
  const double target = std::clamp(s, 0.0, 1.0) * total;
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()), states.size() - 1);
  const std::size_t a = i == 0 ? 0 : i - 1;
  const double seg = cumulative[i] - cumulative[a];
  const double t = seg > 0.0 ? (target - cumulative[a]) / seg : 0.0;
  space.interpolate(states[a].data(), states[i].data(), t, out);
}

void PathSnapshot::sampleUniform(const spaces::Space& space, spaces::Rng& rng, double* out) const {
  at(space, rng.uniform01(), out);
}

namespace {

int keySize(const NodeSetup& setup) { return setup.nearest_key ? setup.nearest_key->childSize() : 0; }

spaces::Space keySpace(const NodeSetup& setup, const spaces::Space& space) {
  if (!setup.nearest_key) return space;
  const std::vector<double> lo(static_cast<std::size_t>(keySize(setup)), -1e9), hi(lo.size(), 1e9);
  spaces::Space key = spaces::Space::realVector(lo, hi);
  key.setMetric(spaces::Metric::LInfinity);
  return key;
}

// Room on the stack for a state and its key; larger nodes use the heap.
constexpr std::size_t kStackState = 128;

}  // namespace

NodePlanner::NodePlanner(NodeSetup setup)
    : setup_(std::move(setup)), space_(setup_.motion->checker().space()), key_size_(keySize(setup_)),
      key_space_(keySpace(setup_, space_)), store_(space_.storageSize() + key_size_, setup_.max_vertices),
      index_(key_space_, store_, key_size_ > 0 ? space_.storageSize() : 0) {
  if (static_cast<int>(setup_.start.size()) != space_.storageSize())
    throw std::invalid_argument("node planner: the start has the wrong size");
  if (!setup_.goal) throw std::invalid_argument("node planner: no goal region");
  bytes_per_vertex_ = static_cast<std::size_t>(space_.storageSize() + key_size_) * sizeof(double) + sizeof(VertexId) +
                      1 + NearestIndex::bytesPerVertex(key_space_.storageSize());
  // Before the first vertex, so that the store's start chunk counts once as fixed memory.
  fixed_bytes_ = store_.memoryBytes();
  if (setup_.budget) setup_.budget->chargeFixed(fixed_bytes_ + bytes_per_vertex_);
  if (addVertex(setup_.start.data(), kNoVertex) == kNoVertex)
    throw std::invalid_argument("node planner: the start has no key (outside the joint limits)");
  index_.update();
  if (setup_.goal->satisfied(setup_.start.data())) publishSolution(0);
}

NodePlanner::~NodePlanner() {
  const std::size_t n = path_count_.load();
  for (std::size_t i = 0; i < n; ++i) delete paths_[i].load();
}

std::uint64_t NodePlanner::subtreeSearchWork() const {
  std::uint64_t work = search_link_checks_.load(std::memory_order_relaxed);
  for (const NodePlanner* child : setup_.work_children) work += child->subtreeSearchWork();
  return work;
}

PathSnapshot* NodePlanner::snapshotTo(VertexId goal_vertex, const scheduler::StopToken* stop) const {
  auto* snapshot = new PathSnapshot;
  snapshot->states = pathTo(goal_vertex);
  if (setup_.shortcut_published && snapshot->states.size() > 2) {
    ShortcutSettings shortcut;
    shortcut.time_limit_s = 1e9;  // bounded by attempts and work: the same for every run of a seed
    shortcut.max_failures = 60;
    shortcut.max_attempts = 600;
    if (setup_.shortcut_within_budget)
      shortcut.max_link_checks = detail::childShortcutBudget(subtreeSearchWork(),
                                                              setup_.motion->checker().linkCount());
    shortcut.seed = spaces::streamSeed(setup_.shortcut_seed, path_count_.load(std::memory_order_relaxed));
    snapshot->states = shortcutPath(*setup_.motion, std::move(snapshot->states), shortcut, stop).path;
  }
  snapshot->cumulative.push_back(0.0);
  for (std::size_t i = 1; i < snapshot->states.size(); ++i)
    snapshot->cumulative.push_back(snapshot->cumulative.back() +
                                   space_.distance(snapshot->states[i - 1].data(), snapshot->states[i].data()));
  return snapshot;
}

void NodePlanner::publishSolution(VertexId goal_vertex, const scheduler::StopToken* stop) {
  VertexId none = kNoVertex;
  if (!goal_vertex_.compare_exchange_strong(none, goal_vertex, std::memory_order_acq_rel)) return;
  // Only the thread that won the race builds and publishes the snapshot; it is path 0.
  while (publishing_.exchange(true, std::memory_order_acquire)) {
  }
  const PathSnapshot* snapshot = snapshotTo(goal_vertex, stop);
  paths_[0].store(snapshot, std::memory_order_release);
  path_count_.store(1, std::memory_order_release);
  next_alternative_at_.store(static_cast<std::size_t>(static_cast<double>(store_.size()) * setup_.alternative_growth) + 1,
                             std::memory_order_relaxed);
  solution_.store(snapshot, std::memory_order_release);
  publishing_.store(false, std::memory_order_release);
}

void NodePlanner::maybePublishAlternative(VertexId goal_vertex, const scheduler::StopToken* stop) {
  if (!setup_.publish_alternatives || !solved()) return;
  const std::size_t size = store_.size();
  if (size < next_alternative_at_.load(std::memory_order_relaxed)) return;
  if (publishing_.exchange(true, std::memory_order_acquire)) return;  // another thread publishes
  const std::size_t count = path_count_.load(std::memory_order_relaxed);
  if (count >= 1 && count < kMaxPaths && size >= next_alternative_at_.load(std::memory_order_relaxed)) {
    paths_[count].store(snapshotTo(goal_vertex, stop), std::memory_order_release);
    path_count_.store(count + 1, std::memory_order_release);
    next_alternative_at_.store(static_cast<std::size_t>(static_cast<double>(size) * setup_.alternative_growth) + 1,
                               std::memory_order_relaxed);
  }
  publishing_.store(false, std::memory_order_release);
}

bool NodePlanner::drawSample(spaces::Rng& rng, double* sample, ExtendScratch& scratch) const {
  if (rng.uniform01() < setup_.goal_bias)
    setup_.goal->sampleGoal(rng, sample);
  else if (setup_.sampler)
    return setup_.sampler->sampleOrReject(rng, sample, scratch.child.data());
  else
    space_.sampleUniform(rng, sample);
  return true;
}

std::uint64_t NodePlanner::expand(std::uint64_t iterations, spaces::Rng& rng, collision::CollisionContext& ctx,
                         ExtendScratch& scratch, scheduler::StopToken& stop) {
  double* sample = scratch.sample.data();
  double* extended = scratch.extended.data();
  std::uint64_t counted = ctx.link_checks;
  auto countWork = [&] {  // before a publish too: a path's shortcut budget follows the work so far
    search_link_checks_.fetch_add(ctx.link_checks - counted, std::memory_order_relaxed);
    counted = ctx.link_checks;
  };
  std::uint64_t done = 0;
  for (; done < iterations; ++done) {
    if ((setup_.stop_when_solved && solved()) || stop.stopRequested()) break;
    if (!drawSample(rng, sample, scratch)) continue;
    double d = 0.0;
    const VertexId near = nearestTo(sample, &d, &scratch.distance_evaluations);
    if (near == kNoVertex || !(d > 0.0)) continue;  // no vertex reaches it, or it is already in the tree
    const double* near_state = store_.state(near);
    if (!moveOneBlockOnly(rng, near_state, sample, d)) continue;
    if (setup_.steering) {
      scratch.chain.clear();
      setup_.steering->steer(near_state, sample, ctx, scratch.chain);
      const std::size_t n = static_cast<std::size_t>(space_.storageSize());
      VertexId last = near;
      bool halt = false;
      for (std::size_t k = 0; k * n < scratch.chain.size(); ++k) {
        const double* q = scratch.chain.data() + k * n;
        if (!chargeVertex()) {
          stop.requestStop(scheduler::StopReason::MemoryLimit);
          halt = true;
          break;
        }
        last = addVertex(q, last);
        if (last == kNoVertex) {
          refundVertex();
          stop.requestStop(scheduler::StopReason::VertexLimit);
          halt = true;
          break;
        }
        index_.update();
        if ((!solved() || setup_.publish_alternatives) && setup_.goal->satisfied(q)) {
          countWork();
          if (solved()) {
            maybePublishAlternative(last, &stop);
          } else {
            publishSolution(last, &stop);
            halt = setup_.stop_when_solved;
            break;
          }
        }
      }
      if (halt) {
        ++done;
        break;
      }
      continue;
    }
    const double* target = sample;
    if (d > setup_.range) {
      space_.interpolate(near_state, sample, setup_.range / d, extended);
      target = extended;
    }
    if (!setup_.motion->checkMotion(near_state, target, ctx)) continue;
    if (!chargeVertex()) {
      stop.requestStop(scheduler::StopReason::MemoryLimit);
      break;
    }
    const VertexId id = addVertex(target, near);
    if (id == kNoVertex) {
      refundVertex();
      stop.requestStop(scheduler::StopReason::VertexLimit);
      break;
    }
    index_.update();
    if (setup_.goal->satisfied(target)) {
      countWork();
      if (solved()) {
        maybePublishAlternative(id, &stop);
      } else {
        publishSolution(id, &stop);
        if (setup_.stop_when_solved) {
          ++done;
          break;
        }
      }
    }
  }
  iterations_.fetch_add(done, std::memory_order_relaxed);
  countWork();
  return done;
}

bool NodePlanner::moveOneBlockOnly(spaces::Rng& rng, const double* near_state, double* sample, double& d) const {
  if (setup_.move_blocks.empty() || !(rng.uniform01() < setup_.block_move_probability)) return true;
  const auto moving = static_cast<std::size_t>(rng.below(setup_.move_blocks.size()));
  for (std::size_t b = 0; b < setup_.move_blocks.size(); ++b)
    if (b != moving)
      for (int a : setup_.move_blocks[b]) sample[a] = near_state[a];
  d = space_.distance(near_state, sample);
  return d > 0.0;
}

std::uint64_t NodePlanner::expandBuffered(std::uint64_t iterations, spaces::Rng& rng, collision::CollisionContext& ctx,
                                 ExtendScratch& scratch, scheduler::StopToken& stop, ExpandBuffer& out) {
  double* sample = scratch.sample.data();
  double* extended = scratch.extended.data();
  const std::size_t n = static_cast<std::size_t>(space_.storageSize());
  const std::size_t keys = static_cast<std::size_t>(key_size_);
  std::vector<double> sample_key(keys), state_key(keys);  // keyed nodes: buffered vertices keep their keys
  auto buffer = [&](const double* q, std::int64_t parent) {
    out.states.insert(out.states.end(), q, q + n);
    out.parents.push_back(parent);
    if (keys == 0) return;
    if (!keyOf(q, state_key.data())) std::fill(state_key.begin(), state_key.end(), std::numeric_limits<double>::quiet_NaN());
    out.keys.insert(out.keys.end(), state_key.begin(), state_key.end());
  };
  const std::uint64_t link_checks_before = ctx.link_checks;
  std::uint64_t done = 0;
  for (; done < iterations; ++done) {
    if (stop.stopRequested()) break;
    if (!drawSample(rng, sample, scratch)) continue;
    double d = 0.0;
    const VertexId nearest = nearestTo(sample, &d, &scratch.distance_evaluations);
    std::int64_t parent = nearest;  // unused while near_state is null
    if (keys > 0 && !keyOf(sample, sample_key.data())) continue;
    scratch.distance_evaluations += out.size();
    const double* near_state = nearest == kNoVertex ? nullptr : store_.state(nearest);
    for (std::size_t k = 0; k < out.size(); ++k) {  // the quantum's own new vertices (a few dozen)
      const double dk = keys == 0 ? space_.distance(sample, out.states.data() + k * n)
                                  : key_space_.distance(sample_key.data(), out.keys.data() + k * keys);
      if (dk < d && mayReach(out.states.data() + k * n, sample)) {
        d = dk;
        parent = -static_cast<std::int64_t>(k) - 1;
        near_state = out.states.data() + k * n;
      }
    }
    if (!near_state || !(d > 0.0)) continue;  // no vertex reaches it, or it is already in the tree
    if (!moveOneBlockOnly(rng, near_state, sample, d)) continue;
    if (setup_.steering) {
      scratch.chain.clear();
      setup_.steering->steer(near_state, sample, ctx, scratch.chain);
      bool reached = false;
      for (std::size_t k = 0; k * n < scratch.chain.size() && !reached; ++k) {
        const double* q = scratch.chain.data() + k * n;
        buffer(q, parent);
        parent = -static_cast<std::int64_t>(out.size());  // the state just buffered
        reached = setup_.stop_when_solved && setup_.goal->satisfied(q);
      }
      if (reached) {
        ++done;
        break;
      }
      continue;
    }
    const double* target = sample;
    if (d > setup_.range) {
      space_.interpolate(near_state, sample, setup_.range / d, extended);
      target = extended;
    }
    if (!setup_.motion->checkMotion(near_state, target, ctx)) continue;
    buffer(target, parent);
    if (setup_.stop_when_solved && setup_.goal->satisfied(target)) {
      ++done;
      break;
    }
  }
  iterations_.fetch_add(done, std::memory_order_relaxed);
  search_link_checks_.fetch_add(ctx.link_checks - link_checks_before, std::memory_order_relaxed);
  return done;
}

void NodePlanner::merge(ExpandBuffer& buffer, scheduler::StopToken& stop) {
  const std::size_t n = static_cast<std::size_t>(space_.storageSize());
  buffer.merged_ids.clear();
  for (std::size_t k = 0; k < buffer.size(); ++k) {
    const std::int64_t p = buffer.parents[k];
    const VertexId parent = p >= 0 ? static_cast<VertexId>(p) : buffer.merged_ids[static_cast<std::size_t>(-p - 1)];
    const double* state = buffer.states.data() + k * n;
    if (!chargeVertex()) {
      stop.requestStop(scheduler::StopReason::MemoryLimit);
      return;
    }
    const VertexId id = addVertex(state, parent);
    if (id == kNoVertex) {
      refundVertex();
      stop.requestStop(scheduler::StopReason::VertexLimit);
      return;
    }
    index_.update();
    buffer.merged_ids.push_back(id);
    if (setup_.goal->satisfied(state)) {
      if (solved()) {
        maybePublishAlternative(id, &stop);
      } else {
        publishSolution(id, &stop);
        if (setup_.stop_when_solved) return;
      }
    }
  }
}

VertexId NodePlanner::addChain(VertexId from, const std::vector<std::vector<double>>& states,
                               collision::CollisionContext& ctx, bool* reached_goal, std::size_t* valid_count,
                               const scheduler::StopToken* stop) {
  if (reached_goal) *reached_goal = false;
  std::size_t added = 0;
  VertexId last = from;
  std::vector<double> partial;
  for (const auto& q : states) {
    if (stop && stop->stopRequested()) break;
    if (!setup_.motion->checkMotion(store_.state(last), q.data(), ctx)) {
      // Keep the segment's valid part: the section stops at its first invalid state.
      const double f = setup_.motion->validFraction(store_.state(last), q.data(), ctx);
      if (f > 0.0 && chargeVertex()) {
        partial.resize(q.size());
        space_.interpolate(store_.state(last), q.data(), f, partial.data());
        const VertexId id = addVertex(partial.data(), last);
        if (id != kNoVertex) {
          index_.update();
          last = id;
          // The valid part of a segment into the goal region may end inside it (the paper's code
          // never looked, and such a root could sit in its goal region unsolved for minutes).
          if (setup_.goal_check_partial && setup_.goal->satisfied(partial.data())) {
            publishSolution(id, stop);
            if (reached_goal) *reached_goal = true;
          }
        } else {
          refundVertex();
        }
      }
      break;
    }
    // A full tree or a spent budget ends the chain; the next expand() trips the stop.
    if (!chargeVertex()) break;
    const VertexId id = addVertex(q.data(), last);
    if (id == kNoVertex) {
      refundVertex();
      break;
    }
    index_.update();
    last = id;
    ++added;
    if (setup_.goal->satisfied(q.data())) {
      publishSolution(id, stop);
      if (reached_goal) *reached_goal = true;
      break;
    }
  }
  if (valid_count) *valid_count = added;
  return last;
}

VertexId NodePlanner::addCheckedState(VertexId parent, const double* q, const scheduler::StopToken* stop,
                                      bool* reached_goal) {
  if (reached_goal) *reached_goal = false;
  if (!chargeVertex()) return kNoVertex;
  const VertexId id = addVertex(q, parent);
  if (id == kNoVertex) {
    refundVertex();
    return kNoVertex;
  }
  index_.update();
  if (setup_.goal->satisfied(q)) {
    publishSolution(id, stop);
    if (reached_goal) *reached_goal = true;
  }
  return id;
}

bool NodePlanner::keyOf(const double* q, double* key) const {
  if (!setup_.nearest_key) {
    std::copy(q, q + space_.storageSize(), key);
    return true;
  }
  return setup_.nearest_key->project(q, key);
}

VertexId NodePlanner::addVertex(const double* q, VertexId parent) {
  if (key_size_ == 0) return store_.add(q, parent);
  const std::size_t n = static_cast<std::size_t>(space_.storageSize()), size = n + static_cast<std::size_t>(key_size_);
  std::array<double, kStackState> stack;
  std::vector<double> heap(size > kStackState ? size : 0);
  double* row = size > kStackState ? heap.data() : stack.data();
  std::copy(q, q + n, row);
  if (!keyOf(q, row + n)) std::fill(row + n, row + size, std::numeric_limits<double>::quiet_NaN());
  return store_.add(row, parent);
}

VertexId NodePlanner::nearestTo(const double* q, double* distance, std::uint64_t* evaluations) const {
  struct Reach {
    const NodePlanner* self;
    const double* q;
  } reach{this, q};
  VertexFilter filter;
  if (setup_.timed_nearest) {
    filter.accept = [](const void* context, VertexId id) {
      const auto* r = static_cast<const Reach*>(context);
      return r->self->space_.reachableInTime(r->self->store_.state(id), r->q);
    };
    filter.context = &reach;
  }
  if (key_size_ == 0) return index_.nearest(q, filter, distance, evaluations);
  std::array<double, kStackState> stack;
  std::vector<double> heap(static_cast<std::size_t>(key_size_) > kStackState ? static_cast<std::size_t>(key_size_) : 0);
  double* key = heap.empty() ? stack.data() : heap.data();
  if (!keyOf(q, key)) {
    if (distance) *distance = 0.0;  // no image: the caller skips the sample
    return 0;
  }
  return index_.nearest(key, filter, distance, evaluations);
}

VertexId NodePlanner::closestToGoal(double* distance) const {
  const std::size_t n = store_.size();
  VertexId best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = setup_.goal->distance(store_.state(static_cast<VertexId>(i)));
    if (d < best_d) {
      best_d = d;
      best = static_cast<VertexId>(i);
    }
  }
  if (distance) *distance = best_d;
  return best;
}

std::vector<std::vector<double>> NodePlanner::pathTo(VertexId v) const {
  std::vector<std::vector<double>> states;
  for (; v != kNoVertex; v = store_.parent(v)) {
    const double* s = store_.state(v);
    states.emplace_back(s, s + space_.storageSize());
  }
  std::reverse(states.begin(), states.end());
  return states;
}

std::vector<std::vector<double>> NodePlanner::path() const {
  VertexId v = goal_vertex_.load(std::memory_order_acquire);
  if (v == kNoVertex) v = closestToGoal(nullptr);
  return pathTo(v);
}

double NodePlanner::pathGoalDistance() const {
  const VertexId v = goal_vertex_.load(std::memory_order_acquire);
  if (v != kNoVertex) return setup_.goal->distance(store_.state(v));
  double d = 0.0;
  closestToGoal(&d);
  return d;
}

const double* NodePlanner::goalState() const {
  const VertexId v = goal_vertex_.load(std::memory_order_acquire);
  return v == kNoVertex ? nullptr : store_.state(v);
}

}  // namespace fibtree::engine
