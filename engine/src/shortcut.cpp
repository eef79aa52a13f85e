#include "fibtree/engine/shortcut.hpp"

#include <algorithm>
#include <chrono>

#include "fibtree/spaces/rng.hpp"
#include "shortcut_step.hpp"

namespace fibtree::engine {
namespace {

using Clock = std::chrono::steady_clock;
using Path = std::vector<std::vector<double>>;

// Cumulative lengths: out[i] = length from path[0] to path[i].
std::vector<double> cumulativeLengths(const spaces::Space& space, const Path& path) {
  std::vector<double> out(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    out[i] = out[i - 1] + space.distance(path[i - 1].data(), path[i].data());
  return out;
}

// The point at arc length s: segment index i (s lies on path[i] -> path[i + 1]) and the state.
std::size_t pointAt(const spaces::Space& space, const Path& path, const std::vector<double>& cum, double s,
                    std::vector<double>& out) {
  const auto it = std::upper_bound(cum.begin(), cum.end(), s);
  std::size_t i = it == cum.begin() ? 0 : static_cast<std::size_t>(it - cum.begin()) - 1;
  i = std::min(i, path.size() - 2);
  const double seg = cum[i + 1] - cum[i];
  const double t = seg > 0.0 ? std::clamp((s - cum[i]) / seg, 0.0, 1.0) : 0.0;
  out.resize(path[i].size());
  space.interpolate(path[i].data(), path[i + 1].data(), t, out.data());
  return i;
}

class Shortcutter {
 public:
  Shortcutter(const collision::MotionValidator& motion, const ShortcutSettings& settings,
              const scheduler::StopToken* stop)
      : motion_(motion), space_(motion.checker().space()), settings_(settings), stop_(stop),
        rng_(spaces::streamSeed(settings.seed, 0x5c07)),
        deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(std::min(settings.time_limit_s, 1e6)))) {
    // Long segments (a path's whole length) end inside the check once the budget is spent.
    ctx_.interrupt = {[](const void* self) { return static_cast<const Shortcutter*>(self)->mustStop(); }, this};
    for (int g = 0; g < space_.groupCount(); ++g) {
      std::vector<int> axes;
      for (const auto& c : space_.components())
        if (c.group == g)
          for (int a = 0; a < c.size; ++a) axes.push_back(c.offset + a);
      if (!axes.empty()) group_axes_.push_back(std::move(axes));
    }
  }
  Shortcutter(const Shortcutter&) = delete;  // the interrupt points at this object
  Shortcutter& operator=(const Shortcutter&) = delete;

  void run(Path& path, ShortcutResult& result) {
    length_ = pathLength(space_, path);
    // Big moves first: whole-team shortcuts remove the detours, per-robot ones then straighten
    // each robot between the waits, and a last root phase joins what those left.
    const bool team = group_axes_.size() > 1;
    for (const bool partial : {false, true, false}) {
      if (partial && !team) continue;
      if (!runPhase(path, partial, result)) break;
    }
    result.state_checks = ctx_.state_checks;
    result.link_checks = ctx_.link_checks;
  }

 private:
  // Runs one phase until its gains flatten; false when the whole run must end.
  bool runPhase(Path& path, bool partial, ShortcutResult& result) {
    int failures = 0, in_window = 0;
    double window_start = length_;
    while (true) {
      if (path.size() < 3 || result.attempts >= settings_.max_attempts || mustStop()) return false;
      ++result.attempts;
      const bool gained = partial ? robotShortcut(path) : rootShortcut(path);
      if (gained) {
        ++result.accepted;
        failures = 0;
      } else if (++failures >= settings_.max_failures) {
        return true;
      }
      if (settings_.flatten_window > 0 && ++in_window >= settings_.flatten_window) {
        if (window_start - length_ < settings_.flatten_gain * window_start) return true;
        window_start = length_;
        in_window = 0;
      }
    }
  }

  bool overBudget() const { return settings_.max_link_checks > 0 && ctx_.link_checks >= settings_.max_link_checks; }
  bool mustStop() const { return overBudget() || (stop_ && stop_->stopRequested()) || Clock::now() >= deadline_; }

  // Only the robots that move along the new segment are checked: the others wait where a valid
  // state has them (most of a coordinated path's robots wait while one or two move).
  bool valid(const double* a, const double* b) { return !overBudget() && motion_.checkChangedMotion(a, b, ctx_); }
  // The per-robot move: only the robots whose coordinates left the old path at a or b are
  // checked; the others move exactly as on the old, checked segment.
  bool validChanged(const std::vector<double>& old_a, const double* a, const std::vector<double>& old_b, const double* b) {
    if (overBudget()) return false;
    motion_.checker().movingRobots(old_a.data(), a, changed_a_);
    motion_.checker().movingRobots(old_b.data(), b, changed_);
    bool any = false;
    for (std::size_t r = 0; r < changed_.size(); ++r) any = (changed_[r] = changed_[r] || changed_a_[r]) || any;
    return !any || motion_.checkMotionOf(a, b, changed_, ctx_);
  }

  // Two random points along the path joined straight; the pieces of the old segments they sit on
  // are re-checked as well (new segments, whatever they lie on).
  bool rootShortcut(Path& path) {
    const std::vector<double> cum = cumulativeLengths(space_, path);
    const double total = cum.back();
    if (!(total > 0.0)) return false;
    double s1 = rng_.uniform(0.0, total), s2 = rng_.uniform(0.0, total);
    if (s1 > s2) std::swap(s1, s2);
    std::vector<double> a, b;
    const std::size_t i = pointAt(space_, path, cum, s1, a);
    const std::size_t j = pointAt(space_, path, cum, s2, b);
    if (j <= i) return false;  // on one segment: already straight
    const double old_length = s2 - s1;
    const double new_length = space_.distance(a.data(), b.data());
    if (!(new_length < old_length * (1.0 - 1e-9))) return false;
    // path[i] -> a -> b -> path[j + 1]; a and b may coincide with path[i] / path[j + 1].
    const bool keep_a = space_.distance(path[i].data(), a.data()) > 0.0;
    const bool keep_b = space_.distance(b.data(), path[j + 1].data()) > 0.0;
    // The long new segment first: it is the one that fails, and it fails fast (coarse states
    // first); the two pieces of old segments are short and nearly always pass.
    if (!valid(keep_a ? a.data() : path[i].data(), b.data())) return false;
    if (keep_a && !valid(path[i].data(), a.data())) return false;
    if (keep_b && !valid(b.data(), path[j + 1].data())) return false;
    Path next(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    if (keep_a) next.push_back(a);
    if (keep_b) next.push_back(b);
    next.insert(next.end(), path.begin() + static_cast<std::ptrdiff_t>(j) + 1, path.end());
    // The replaced stretch s1..s2 became one straight segment: never longer (checked anyway).
    const double next_length = pathLength(space_, next);
    if (next_length > cum.back()) return false;
    path.swap(next);
    length_ = next_length;
    return true;
  }

  // One robot straight between waypoints i and j, the others keeping their states (and so their
  // timing) at every waypoint in between.
  bool robotShortcut(Path& path) {
    const std::size_t n = path.size();
    std::size_t i = static_cast<std::size_t>(rng_.below(n)), j = static_cast<std::size_t>(rng_.below(n));
    if (i > j) std::swap(i, j);
    if (j < i + 2) return false;
    const std::vector<int>& axes = group_axes_[static_cast<std::size_t>(rng_.below(group_axes_.size()))];
    const std::vector<double> cum = cumulativeLengths(space_, path);
    const double span = cum[j] - cum[i];
    std::vector<double> straight(path[i].size());
    Path window;  // new states i+1 .. j-1
    for (std::size_t k = i + 1; k < j; ++k) {
      const double t = span > 0.0 ? (cum[k] - cum[i]) / span : static_cast<double>(k - i) / static_cast<double>(j - i);
      space_.interpolate(path[i].data(), path[j].data(), t, straight.data());
      std::vector<double> q = path[k];
      for (int a : axes) q[static_cast<std::size_t>(a)] = straight[static_cast<std::size_t>(a)];
      window.push_back(std::move(q));
    }
    // Keep it only if the whole path gets shorter in the space's metric.
    double old_length = cum[j] - cum[i], new_length = 0.0;
    const double* prev = path[i].data();
    for (const auto& q : window) {
      new_length += space_.distance(prev, q.data());
      prev = q.data();
    }
    new_length += space_.distance(prev, path[j].data());
    if (!(new_length < old_length * (1.0 - 1e-9))) return false;
    for (std::size_t k = i; k < j; ++k) {
      const double* from = k == i ? path[i].data() : window[k - i - 1].data();
      const double* to = k + 1 == j ? path[j].data() : window[k - i].data();
      if (!validChanged(path[k], from, path[k + 1], to)) return false;
    }
    for (std::size_t k = i + 1; k < j; ++k) path[k] = std::move(window[k - i - 1]);
    length_ -= old_length - new_length;
    return true;
  }

  const collision::MotionValidator& motion_;
  const spaces::Space& space_;
  const ShortcutSettings& settings_;
  const scheduler::StopToken* stop_;
  spaces::Rng rng_;
  Clock::time_point deadline_;
  collision::CollisionContext ctx_;
  std::vector<std::vector<int>> group_axes_;
  double length_ = 0.0;  ///< the path's length now (for the flatten test)
  std::vector<char> changed_, changed_a_;  ///< validChanged's robot flags
};

}  // namespace

double pathLength(const spaces::Space& space, const std::vector<std::vector<double>>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += space.distance(path[i - 1].data(), path[i].data());
  return length;
}

ShortcutResult shortcutPath(const collision::MotionValidator& motion, std::vector<std::vector<double>> path,
                            const ShortcutSettings& settings, const scheduler::StopToken* stop) {
  const auto t0 = Clock::now();
  ShortcutResult result;
  const spaces::Space& space = motion.checker().space();
  result.length_before = pathLength(space, path);
  Shortcutter(motion, settings, stop).run(path, result);
  result.length_after = pathLength(space, path);
  result.path = std::move(path);
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace fibtree::engine

namespace fibtree::engine::detail {

std::uint64_t pathLinkChecks(const collision::MotionValidator& motion, const std::vector<std::vector<double>>& path) {
  const collision::ValidityChecker& checker = motion.checker();
  collision::CollisionContext ctx;
  std::vector<char> moving;
  std::uint64_t checks = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    checker.movingRobots(path[i - 1].data(), path[i].data(), moving);
    std::uint64_t links = 0;
    for (std::size_t r = 0; r < moving.size(); ++r)
      if (moving[r]) links += checker.robots()[r].model->links().size();
    checks += links * static_cast<std::uint64_t>(motion.segmentCount(path[i - 1].data(), path[i].data(), ctx));
  }
  return checks;
}

std::uint64_t resultShortcutBudget(const Result& result, std::size_t links, std::uint64_t path_link_checks) {
  // Planners that do not count link checks check the whole team every time.
  const std::uint64_t search = result.collision_link_checks > 0 ? result.collision_link_checks
                                                                  : result.collision_checks * links;
  const auto share = static_cast<std::uint64_t>(kResultShortcutShare * static_cast<double>(search));
  return std::max({share, kResultShortcutFloorStateChecks * links, path_link_checks});
}

std::uint64_t childShortcutBudget(std::uint64_t node_link_checks, std::size_t links) {
  const auto share = static_cast<std::uint64_t>(kChildShortcutShare * static_cast<double>(node_link_checks));
  return std::clamp<std::uint64_t>(share, kChildShortcutFloorStateChecks * links, kChildShortcutCapStateChecks * links);
}

void shortenSolvedPath(const PlannerSettings& settings, const collision::MotionValidator& motion,
                       std::chrono::steady_clock::time_point /*started*/, std::chrono::steady_clock::time_point deadline,
                       const scheduler::StopToken* caller, Result& result) {
  result.raw_path_length = result.path_length = pathLength(motion.checker().space(), result.path);
  if (!result.solved() || settings.paper_defaults || !settings.simplify) return;
  // Given --simplify-time: that wall-clock bound alone. Else a share of the search's own work
  // (counted in link checks, so the result is a function of the seed).
  const double budget_s = settings.simplify_time_s.value_or(1e9);
  if (budget_s <= 0.0) return;
  // A token of its own (the solve's has tripped: Solved) that follows the caller's (cancel, deadline).
  scheduler::StopToken stop(caller);
  stop.setDeadline(std::min(deadline, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(budget_s))));
  ShortcutSettings shortcut;
  shortcut.time_limit_s = budget_s;
  shortcut.max_attempts = kResultShortcutMaxAttempts;
  shortcut.max_failures = kResultShortcutMaxFailures;
  if (!settings.simplify_time_s)
    shortcut.max_link_checks = resultShortcutBudget(result, motion.checker().linkCount(), pathLinkChecks(motion, result.path));
  shortcut.seed = settings.seed;
  ShortcutResult shortened = shortcutPath(motion, result.path, shortcut, &stop);
  result.simplify_time_s = shortened.seconds;
  if (!(shortened.length_after < shortened.length_before)) return;
  result.raw_path = std::move(result.path);
  result.path = std::move(shortened.path);
  result.path_length = shortened.length_after;
}

}  // namespace fibtree::engine::detail
