#include "parallel_section.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <set>

namespace fibtree::engine::detail {

ParallelSection::ParallelSection(const FibrationTree& tree, int node, std::vector<const NodePlanner*> children,
                                 int max_orders, std::uint64_t seed)
    : tree_(tree), node_(node), children_(std::move(children)), max_orders_(std::max(1, max_orders)), rng_(seed) {}

std::size_t ParallelSection::publishedPaths() const {
  std::size_t n = 0;
  for (const NodePlanner* c : children_) n += c->publishedPaths();
  return n;
}

// (Re)starts on the children's latest paths: the synchronised pass first.
void ParallelSection::begin(const NodePlanner& planner) {
  paths_.clear();
  for (const NodePlanner* c : children_) paths_.push_back(c->publishedPath(c->publishedPaths() - 1));
  paths_seen_ = publishedPaths();
  start_ = planner.setup().start;
  goal_.assign(planner.space().storageSize(), 0.0);
  spaces::Rng fixed(0);
  planner.setup().goal->sampleGoal(fixed, goal_.data());  // the region's sample: the projected goal for a ball
  const FibrationNode& n = tree_.node(node_);
  std::set<double> params;
  for (const PathSnapshot* p : paths_) {
    const double total = p->cumulative.back();
    for (double s : p->cumulative) params.insert(total > 0 ? s / total : 1.0);
  }
  params.erase(0.0);
  sync_.clear();
  std::vector<double> child_state;
  for (double s : params) {
    std::vector<double> q = start_;
    for (std::size_t j = 0; j < paths_.size(); ++j) {
      child_state.resize(children_[j]->space().storageSize());
      paths_[j]->at(children_[j]->space(), s, child_state.data());
      tree_.insert(n.children[j], child_state.data(), q.data());
    }
    sync_.push_back(std::move(q));
  }
  sync_.push_back(goal_);
  sync_next_ = 0;
  at_ = 0;
  q_ = start_;
  order_.resize(children_.size());
  std::iota(order_.begin(), order_.end(), 0);
  phase_ = Phase::Sync;
  ++passes_;
}

void ParallelSection::beginGreedyPass() {
  if (passes_ > 1) {  // the first greedy pass keeps the children's order, later ones shuffle it
    for (std::size_t i = order_.size() - 1; i > 0; --i)
      std::swap(order_[i], order_[rng_.below(static_cast<std::uint64_t>(i) + 1)]);
  }
  remaining_ = order_;
  candidate_ = 0;
  next_waypoint_ = 1;
  base_ = at_ = 0;
  base_q_ = q_ = start_;
  phase_ = Phase::Greedy;
  ++passes_;
}

bool ParallelSection::nextPass() {
  if (passes_ > max_orders_) {
    state_ = State::Spent;
    return false;
  }
  beginGreedyPass();
  if (passes_ % 2 == 1) {  // passes 3, 5, ...: interleaved
    waypoint_.assign(children_.size(), 1);
    blocked_at_.assign(children_.size(), 0);
    progress_ = 1;
    mover_ = 0;
    phase_ = Phase::Interleaved;
  }
  return true;
}

bool ParallelSection::advance(NodePlanner& planner, const std::vector<double>& to, const scheduler::StopToken* stop) {
  bool reached = false;
  const VertexId id = planner.addCheckedState(at_, to.data(), stop, &reached);
  if (id == kNoVertex) return false;
  at_ = id;
  q_ = to;
  ++added_;
  if (reached) state_ = State::Solved;
  return true;
}

bool ParallelSection::step(NodePlanner& planner, collision::CollisionContext& ctx, const scheduler::StopToken* stop) {
  const collision::MotionValidator& motion = planner.motion();
  switch (phase_) {
    case Phase::Start:
      begin(planner);
      return true;
    case Phase::Sync: {
      // Every robot moves: the whole team is checked.
      if (sync_next_ < sync_.size() && motion.checkMotion(q_.data(), sync_[sync_next_].data(), ctx)) {
        if (!advance(planner, sync_[sync_next_], stop)) return false;
        ++sync_next_;
        return state_ == State::Running;
      }
      if (stop && stop->stopRequested()) return false;  // interrupted: redo this segment later
      return nextPass();
    }
    case Phase::Interleaved: {
      // The robot moving now keeps moving; when it is blocked or done, the first robot in the
      // order that is neither done nor blocked since the last advance takes over.
      const std::size_t k = order_.size();
      auto movable = [&](std::size_t i) {
        const int r = order_[i];
        return waypoint_[r] < paths_[static_cast<std::size_t>(r)]->states.size() && blocked_at_[r] < progress_;
      };
      if (!movable(mover_)) {
        std::size_t i = 0;
        while (i < k && !movable(i)) ++i;
        if (i == k) {
          bool all_done = true;
          for (std::size_t r = 0; r < k; ++r) all_done = all_done && waypoint_[r] >= paths_[r]->states.size();
          if (all_done) {
            phase_ = Phase::Final;
            return true;
          }
          return nextPass();  // every robot left is blocked by the others where they stand
        }
        mover_ = i;
      }
      const int j = order_[mover_];
      next_ = q_;
      tree_.insert(tree_.node(node_).children[static_cast<std::size_t>(j)],
                   paths_[static_cast<std::size_t>(j)]->states[waypoint_[j]].data(), next_.data());
      if (motion.checkChangedMotion(q_.data(), next_.data(), ctx)) {
        if (!advance(planner, next_, stop)) return false;
        ++waypoint_[j];
        ++progress_;
        return state_ == State::Running;
      }
      if (stop && stop->stopRequested()) return false;
      blocked_at_[j] = progress_;
      return true;
    }
    case Phase::Greedy: {
      if (remaining_.empty()) {
        phase_ = Phase::Final;
        return true;
      }
      if (candidate_ >= remaining_.size()) {  // every remaining robot is blocked: next pass
        return nextPass();
      }
      const int j = remaining_[candidate_];
      const PathSnapshot& path = *paths_[static_cast<std::size_t>(j)];
      if (next_waypoint_ >= path.states.size()) {  // robot j is at its goal: the team's new base
        base_ = at_;
        base_q_ = q_;
        remaining_.erase(remaining_.begin() + static_cast<std::ptrdiff_t>(candidate_));
        candidate_ = 0;  // robots blocked before may pass now
        next_waypoint_ = 1;
        return true;
      }
      next_ = q_;
      tree_.insert(tree_.node(node_).children[static_cast<std::size_t>(j)], path.states[next_waypoint_].data(),
                   next_.data());
      if (motion.checkChangedMotion(q_.data(), next_.data(), ctx)) {
        if (!advance(planner, next_, stop)) return false;
        ++next_waypoint_;
        return state_ == State::Running;
      }
      if (stop && stop->stopRequested()) return false;
      // Robot j is blocked from here: back to the base, the next robot tries.
      ++candidate_;
      next_waypoint_ = 1;
      at_ = base_;
      q_ = base_q_;
      return true;
    }
    case Phase::Final: {
      // Every robot is at the end of its path: join the node's goal state.
      if (motion.checkChangedMotion(q_.data(), goal_.data(), ctx)) {
        if (!advance(planner, goal_, stop)) return false;
        if (state_ == State::Solved) return false;
      } else if (stop && stop->stopRequested()) {
        return false;
      }
      if (state_ == State::Running) {
        // At the paths' ends but not in the goal region: other orders end in the same place.
        state_ = State::Spent;
      }
      return false;
    }
  }
  return false;
}

ParallelSection::State ParallelSection::resume(NodePlanner& planner, collision::CollisionContext& ctx,
                                               std::uint64_t budget, const scheduler::StopToken* stop) {
  if (planner.solved()) state_ = State::Solved;
  if (state_ == State::Spent && publishedPaths() > paths_seen_) {
    // The children found other paths since: follow those.
    state_ = State::Running;
    phase_ = Phase::Start;
    passes_ = 0;
    ++restarts_;
  }
  if (state_ != State::Running) return state_;
  for (const NodePlanner* c : children_)
    if (c->publishedPaths() == 0) return state_;  // a child has no path yet
  const std::uint64_t before = ctx.link_checks;
  while (ctx.link_checks - before < budget && !(stop && stop->stopRequested())) {
    if (!step(planner, ctx, stop)) break;
  }
  spent_ += ctx.link_checks - before;
  return state_;
}

ParallelSections::ParallelSections(const FibrationTree& tree, const std::vector<std::unique_ptr<NodePlanner>>& planners,
                                   int max_orders, std::uint64_t floor_team_checks, std::uint64_t seed)
    : tree_(tree), planners_(planners), max_orders_(max_orders), seed_(seed) {
  slots_.resize(static_cast<std::size_t>(tree.size()));
  for (int i = 0; i < tree.size(); ++i) {
    // Timed spaces keep Alg. 6: a robot waiting for another would have to move in time as well.
    if (tree.kindBelow(i) != FibrationKind::Parallel || tree.node(i).space.isTimed()) continue;
    auto slot = std::make_unique<Slot>();
    slot->floor = floor_team_checks * planners[static_cast<std::size_t>(i)]->motion().checker().linkCount();
    slots_[static_cast<std::size_t>(i)] = std::move(slot);
  }
}

bool ParallelSections::run(int id, NodePlanner& planner, collision::CollisionContext& ctx,
                           const scheduler::StopToken* stop, Ended* ended) {
  if (!covers(id) || planner.solved()) return planner.solved();
  Slot& slot = *slots_[static_cast<std::size_t>(id)];
  // Its share: the floor, then as much as the node's own RRT has spent.
  const std::uint64_t allowed = slot.floor + planner.ownSearchWork();
  if (slot.spent.load(std::memory_order_relaxed) >= allowed) return false;
  if (slot.busy.exchange(true, std::memory_order_acquire)) return false;  // another worker runs it
  if (slot.planner != &planner) {
    std::vector<const NodePlanner*> children;
    for (int c : tree_.node(id).children) children.push_back(planners_[static_cast<std::size_t>(c)].get());
    slot.search = std::make_unique<ParallelSection>(tree_, id, std::move(children), max_orders_,
                                                    spaces::streamSeed(seed_, static_cast<std::uint64_t>(id) + 1, 0x5ec7));
    slot.planner = &planner;
    slot.spent.store(0, std::memory_order_relaxed);  // a fresh root's share starts from its own work
  }
  const std::uint64_t spent = slot.spent.load(std::memory_order_relaxed);
  if (spent >= allowed) {
    slot.busy.store(false, std::memory_order_release);
    return false;
  }
  const std::uint64_t before = slot.search->linkChecks();
  const auto started_at = std::chrono::steady_clock::now();
  const ParallelSection::State was = slot.search->state();
  const ParallelSection::State state = slot.search->resume(planner, ctx, allowed - spent, stop);
  slot.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at).count();
  slot.spent.fetch_add(slot.search->linkChecks() - before, std::memory_order_relaxed);
  const bool solved = state == ParallelSection::State::Solved;
  if (ended && state != ParallelSection::State::Running && (was == ParallelSection::State::Running || solved))
    *ended = {true, solved, slot.search->added(), slot.seconds};
  slot.busy.store(false, std::memory_order_release);
  return solved;
}

std::uint64_t ParallelSections::linkChecks(int id) const {
  return covers(id) ? slots_[static_cast<std::size_t>(id)]->spent.load(std::memory_order_relaxed) : 0;
}

}  // namespace fibtree::engine::detail
