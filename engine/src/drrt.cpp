#include "drrt.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "fibration_rrt.hpp"
#include "fibtree/collision/world.hpp"
#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "fibtree/engine/planner.hpp"
#include "node_planner.hpp"
#include "outcome.hpp"

namespace fibtree::engine::detail {

double drrtPseudoAngle(double d_vu, double d_vr, double d_ur) {
  if (d_vr < 1e-9) return 0.0;
  if (d_vu < 1e-9) return std::numbers::pi;
  const double c = (d_vu + d_vr - d_ur) / (2.0 * std::min(d_vu, d_vr));
  return std::numbers::pi * (1.0 - std::clamp(c, 0.0, 1.0));
}

std::uint32_t drrtOracle(const spaces::Space& space, const Roadmap& roadmap, std::uint32_t at, const double* target) {
  const double* v = roadmap.state(at);
  const double d_vr = space.distance(v, target);
  std::uint32_t best = at;
  double best_angle = HUGE_VAL;
  for (std::uint32_t u : roadmap.neighbours[at]) {
    const double* q = roadmap.state(u);
    const double angle = drrtPseudoAngle(space.distance(v, q), d_vr, space.distance(q, target));
    if (angle < best_angle) best_angle = angle, best = u;  // ties: the first neighbour, as the authors'
  }
  return best;
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint64_t kDrrtStream = 0x64525254ULL;      // "dRRT": composite samples
constexpr std::uint64_t kRoadmapStream = 0x64524d50ULL;   // "dRMP": one PRM seed per robot

// The tree a decomposition benchmark gives dRRT: a root whose children are leaves, one robot group
// each, together covering every root coordinate (the roadmaps' tensor product is the root space).
FibrationTree decompositionTree(const Problem& problem, TreeChoice choice) {
  const FibrationTree tree =
      buildTree(problem, choice == TreeChoice::Scenario && problem.tree.size() <= 1 ? TreeChoice::Decomposition : choice);
  if (tree.size() < 2 || tree.kindBelow(0) != FibrationKind::Parallel)
    throw std::invalid_argument("drrt needs a decomposition tree (a parallel fibration of the root onto the robots); "
                                "this tree has " + std::string(tree.size() < 2 ? "no fibration" : "a sequential one") +
                                " below its root");
  for (int child : tree.node(0).children)
    if (!tree.isLeaf(child))
      throw std::invalid_argument("drrt needs a decomposition tree whose children are leaves; node '" +
                                  tree.node(child).name + "' has children");
  if (!tree.fiberAxes(0).empty())
    throw std::invalid_argument("drrt needs a decomposition tree whose children cover every root coordinate");
  return tree;
}

// Vertex tuples of the composite tree, deduplicated by hash. Threading: one thread.
class TupleSet {
 public:
  explicit TupleSet(std::size_t robots) : m_(robots) {}
  const std::uint32_t* tuple(VertexId id) const { return flat_.data() + static_cast<std::size_t>(id) * m_; }
  bool contains(const std::vector<std::uint32_t>& t) const {
    const auto it = buckets_.find(hash(t.data()));
    if (it == buckets_.end()) return false;
    for (VertexId id : it->second)
      if (std::equal(t.begin(), t.end(), tuple(id))) return true;
    return false;
  }
  /// Ids must be added in order 0, 1, 2, ... (the TreeStore's).
  void add(const std::vector<std::uint32_t>& t) {
    const auto id = static_cast<VertexId>(flat_.size() / m_);
    flat_.insert(flat_.end(), t.begin(), t.end());
    buckets_[hash(t.data())].push_back(id);
  }

 private:
  std::uint64_t hash(const std::uint32_t* t) const {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the indices
    for (std::size_t j = 0; j < m_; ++j) h = (h ^ t[j]) * 1099511628211ULL;
    return h;
  }
  std::size_t m_;
  std::vector<std::uint32_t> flat_;
  std::unordered_map<std::uint64_t, std::vector<VertexId>> buckets_;
};

}  // namespace

void runDrrt(const Problem& problem, const PlannerSettings& settings, const ResolvedSettings& resolved,
             scheduler::StopToken& stop, Result& result) {
  const auto t0 = Clock::now();
  FibrationTree tree;
  try {
    if (!(settings.drrt_roadmap_time_s > 0.0) || !std::isfinite(settings.drrt_roadmap_time_s))
      throw std::invalid_argument("drrt_roadmap_time_s must be a finite number > 0");
    if (settings.max_memory_mb) throw std::invalid_argument("max_memory_mb is not supported by drrt");
    tree = decompositionTree(problem, settings.tree);
  } catch (const std::exception& e) {
    result.status = Status::InvalidInput;
    result.message = std::string("drrt: ") + e.what();
    return;
  }
  const std::vector<int>& robots = tree.node(0).children;
  const std::size_t m = robots.size();
  const spaces::Space& space = problem.space;
  const int n = space.storageSize();

  // 1. Roadmaps, one robot after the other, each against the static world only.
  std::vector<Roadmap> roadmaps;
  roadmaps.reserve(m);
  for (std::size_t j = 0; j < m; ++j) {
    const FibrationNode& node = tree.node(robots[j]);
    auto motion = std::make_shared<collision::MotionValidator>(nodeChecker(problem, node, settings, resolved.margin_scale),
                                                               settings.motion_resolution_fraction);
    const auto until = std::min(stop.deadline(), Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                                     std::chrono::duration<double>(settings.drrt_roadmap_time_s)));
    roadmaps.push_back(buildPrmRoadmap(node.space, motion, tree.projectFromRoot(robots[j], problem.start.data()),
                                       tree.projectFromRoot(robots[j], problem.goal.data()),
                                       spaces::streamSeed(settings.seed, kRoadmapStream, j), until, stop));
    const Roadmap& roadmap = roadmaps.back();
    result.collision_checks += roadmap.collision_checks;
    NodeStats stats;
    stats.name = node.name;
    stats.dimension = node.space.dof();
    stats.vertices = roadmap.size();
    result.nodes.push_back(stats);
    if (stop.stopRequested()) {
      const double d = space.distance(problem.start.data(), problem.goal.data());
      finishUnsolved(stop.reason(), {}, d, d, result);
      return;
    }
    if (!roadmap.connects(0, 1)) {
      result.status = Status::Timeout;
      result.message = "roadmap-failure: the roadmap of '" + node.name + "' (" + std::to_string(roadmap.size()) +
                       " vertices, " + std::to_string(roadmap.edges) + " edges after " +
                       std::to_string(settings.drrt_roadmap_time_s) + " s) does not join its start and goal";
      return;
    }
  }

  // 2. Discrete RRT over the tensor product. Tree edges need robot-link checks only (each
  // robot's motion is a roadmap edge, checked against the world); the straight connections to
  // the goal leave the roadmaps and are checked fully.
  std::vector<collision::RobotPlacement> placements;
  for (std::size_t r = 0; r < tree.node(0).robots.size(); ++r)
    placements.push_back({tree.node(0).robots[r].model, tree.node(0).state_offsets[r]});
  if (resolved.margin_scale > 0.0)
    placements = collision::inflateForResolution(space, placements, settings.motion_resolution_fraction,
                                                 resolved.margin_scale);
  const collision::MotionValidator pairs(
      std::make_shared<collision::ValidityChecker>(space, std::make_shared<collision::World>(), placements, true),
      settings.motion_resolution_fraction);
  const collision::MotionValidator full(nodeChecker(problem, tree.node(0), settings, resolved.margin_scale),
                                        settings.motion_resolution_fraction);
  collision::CollisionContext ctx;
  ctx.interrupt = interruptOn(stop);

  auto compose = [&](const std::vector<std::uint32_t>& tuple, double* out) {
    for (std::size_t j = 0; j < m; ++j) tree.insert(robots[j], roadmaps[j].state(tuple[j]), out);
  };
  TreeStore store(n, settings.max_vertices);
  NearestIndex index(space, store);
  TupleSet tuples(m);
  std::vector<std::uint32_t> tuple(m, 0);
  std::vector<double> q(static_cast<std::size_t>(n)), sample(q.size()), goal(q.size());
  compose(tuple, q.data());
  store.add(q.data(), kNoVertex);
  tuples.add(tuple);
  index.update();
  compose(std::vector<std::uint32_t>(m, 1), goal.data());
  std::vector<std::vector<double>> projected(m);
  for (std::size_t j = 0; j < m; ++j) projected[j].resize(static_cast<std::size_t>(tree.node(robots[j]).space.storageSize()));

  spaces::Rng rng(spaces::streamSeed(settings.seed, kDrrtStream, 0));
  auto satisfied = [&](const double* state) { return space.distance(state, problem.goal.data()) <= problem.goal_threshold; };
  VertexId reached = satisfied(q.data()) ? 0 : kNoVertex;
  bool to_goal = false;  // the path ends with a straight connection to the goal
  std::uint64_t expansions = 0;
  for (int round = 1; reached == kNoVertex && !stop.stopRequested(); ++round) {
    const std::uint64_t batch = std::uint64_t{1} << std::min(round, 40);
    for (std::uint64_t e = 0; e < batch && reached == kNoVertex && !stop.stopRequested(); ++e) {
      ++expansions;
      space.sampleUniform(rng, sample.data());
      const VertexId near = index.nearest(sample.data());
      const std::uint32_t* from = tuples.tuple(near);
      for (std::size_t j = 0; j < m; ++j) {
        tree.project(robots[j], sample.data(), projected[j].data());
        tuple[j] = drrtOracle(tree.node(robots[j]).space, roadmaps[j], from[j], projected[j].data());
      }
      if (tuples.contains(tuple)) continue;
      compose(tuple, q.data());
      if (!pairs.checkMotion(store.state(near), q.data(), ctx)) continue;
      if (store.size() >= settings.max_vertices) {
        stop.requestStop(scheduler::StopReason::VertexLimit);
        break;
      }
      const VertexId id = store.add(q.data(), near);
      tuples.add(tuple);
      index.update();
      if (satisfied(q.data())) reached = id;
    }
    if (reached != kNoVertex || stop.stopRequested()) break;
    // Connect to target: the `round` tree vertices nearest the goal, by a straight segment.
    std::vector<std::pair<double, VertexId>> by_distance;
    by_distance.reserve(store.size());
    for (VertexId v = 0; v < store.size(); ++v) by_distance.emplace_back(space.distance(store.state(v), goal.data()), v);
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(round), by_distance.size());
    std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k), by_distance.end());
    for (std::size_t c = 0; c < k && reached == kNoVertex && !stop.stopRequested(); ++c)
      if (full.checkMotion(store.state(by_distance[c].second), goal.data(), ctx)) reached = by_distance[c].second, to_goal = true;
  }

  result.iterations = expansions;
  result.vertices = store.size();
  result.tree_bytes = store.size() * (static_cast<std::size_t>(n) * 8 + m * 4 + NearestIndex::bytesPerVertex(n));
  result.collision_checks += ctx.state_checks;
  const double start_distance = space.distance(problem.start.data(), problem.goal.data());
  if (reached == kNoVertex) {
    finishUnsolved(stop.reason(), {}, start_distance, start_distance, result);
    return;
  }
  for (VertexId v = reached; v != kNoVertex; v = store.parent(v)) result.path.emplace_back(store.state(v), store.state(v) + n);
  std::reverse(result.path.begin(), result.path.end());
  if (to_goal) result.path.push_back(goal);
  result.status = Status::Exact;
  result.goal_distance = space.distance(result.path.back().data(), problem.goal.data());
  const double solved_at = std::chrono::duration<double>(Clock::now() - t0).count();
  for (NodeStats& s : result.nodes) s.first_solution_s = solved_at;
}

}  // namespace fibtree::engine::detail
