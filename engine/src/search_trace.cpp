#include "search_trace.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace fibtree::engine::detail {

SearchTrace::SearchTrace(const std::string& path, double interval_s, const FibrationTree& tree,
                         const std::vector<std::unique_ptr<NodePlanner>>& planners)
    : tree_(tree),
      planners_(planners),
      t0_(std::chrono::steady_clock::now()),
      interval_s_(interval_s),
      root_(planners[0].get()) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("trace: cannot open " + path + " for writing");
  const std::size_t n = planners.size();
  quanta_.assign(n, 0);
  last_quanta_.assign(n, 0);
  last_iterations_.assign(n, 0);
  last_vertices_.assign(n, 0);
  const std::size_t children = tree.node(0).children.size();
  child_best_goal_.assign(children, 1e300);
  child_best_progress_.assign(children, 0.0);
  std::fprintf(file_, "{\"event\":\"nodes\",\"nodes\":[");
  for (int i = 0; i < tree.size(); ++i)
    std::fprintf(file_, "%s{\"id\":%d,\"name\":\"%s\",\"parent\":%d,\"dim\":%d}", i ? "," : "", i,
                 tree.node(i).name.c_str(), tree.node(i).parent, tree.node(i).space.dof());
  std::fprintf(file_, "]}\n");
}

SearchTrace::~SearchTrace() {
  if (file_) std::fclose(file_);
}

double SearchTrace::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void SearchTrace::quantumDone(int node) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++quanta_[static_cast<std::size_t>(node)];
  const double t = now();
  if (t < next_sample_s_) return;
  sampleLocked(t);
  next_sample_s_ = t + interval_s_;
}

void SearchTrace::sectionSearch(int node, bool reached, std::size_t vertices_before, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(file_, "{\"event\":\"section\",\"t\":%.4f,\"node\":%d,\"reached\":%s,\"added\":%zu,\"seconds\":%.4f}\n",
               now(), node, reached ? "true" : "false", (node == 0 ? *root_ : *planners_[node]).vertices() - vertices_before, seconds);
}

void SearchTrace::rootRestarted(const NodePlanner& fresh, int restart, std::uint64_t iterations, std::size_t vertices) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(file_, "{\"event\":\"restart\",\"t\":%.4f,\"restart\":%d,\"iterations\":%llu,\"vertices\":%zu}\n", now(),
               restart, static_cast<unsigned long long>(iterations), vertices);
  // Interval counters continue from the fresh root; the frontier is the fresh root's.
  last_iterations_[0] = 0;
  last_vertices_[0] = 0;
  root_ = &fresh;
  root_scanned_ = 0;
  root_best_goal_ = 1e300;
  root_best_vertex_ = 0;
  std::fill(child_best_goal_.begin(), child_best_goal_.end(), 1e300);
  std::fill(child_best_progress_.begin(), child_best_progress_.end(), 0.0);
}

void SearchTrace::event(const std::string& kind, const std::string& json_fields) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(file_, "{\"event\":\"%s\",\"t\":%.4f%s%s}\n", kind.c_str(), now(), json_fields.empty() ? "" : ",",
               json_fields.c_str());
}

void SearchTrace::finish(const std::string& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = now();
  sampleLocked(t);
  std::fprintf(file_, "{\"event\":\"end\",\"t\":%.4f,\"status\":\"%s\"}\n", t, status.c_str());
  std::fflush(file_);
}

void SearchTrace::sampleLocked(double t) {
  const std::size_t n = planners_.size();
  std::uint64_t quanta_total = 0, iterations_total = 0;
  auto planner = [&](std::size_t i) -> const NodePlanner& { return i == 0 ? *root_ : *planners_[i]; };
  for (std::size_t i = 0; i < n; ++i) {
    quanta_total += quanta_[i] - last_quanta_[i];
    iterations_total += planner(i).iterations() - last_iterations_[i];
  }
  // Root frontier over the vertices added since the last sample.
  const NodePlanner& root = *root_;
  const FibrationNode& root_node = tree_.node(0);
  const std::size_t size = root.vertices();
  std::vector<double> child_state;
  for (; root_scanned_ < size; ++root_scanned_) {
    const double* q = root.store().state(static_cast<VertexId>(root_scanned_));
    const double goal_distance = root.setup().goal->distance(q);
    if (goal_distance < root_best_goal_) {
      root_best_goal_ = goal_distance;
      root_best_vertex_ = root_scanned_;
    }
    for (std::size_t k = 0; k < root_node.children.size(); ++k) {
      const int c = root_node.children[k];
      const NodePlanner& child = *planners_[static_cast<std::size_t>(c)];
      child_state.resize(static_cast<std::size_t>(child.space().storageSize()));
      tree_.project(c, q, child_state.data());
      child_best_goal_[k] = std::min(child_best_goal_[k], child.setup().goal->distance(child_state.data()));
      const PathSnapshot* path = child.solution();
      if (!path || path->cumulative.back() <= 0.0) continue;
      // Progress: arc-length fraction of the path state nearest the projection.
      double best = std::numeric_limits<double>::infinity();
      std::size_t at = 0;
      for (std::size_t w = 0; w < path->states.size(); ++w) {
        const double d = child.space().distance(child_state.data(), path->states[w].data());
        if (d < best) {
          best = d;
          at = w;
        }
      }
      child_best_progress_[k] = std::max(child_best_progress_[k], path->cumulative[at] / path->cumulative.back());
    }
  }
  std::fprintf(file_, "{\"event\":\"sample\",\"t\":%.4f,\"nodes\":[", t);
  for (std::size_t i = 0; i < n; ++i) {
    const NodePlanner& p = planner(i);
    const std::uint64_t dq = quanta_[i] - last_quanta_[i];
    const std::uint64_t di = p.iterations() - last_iterations_[i];
    const std::uint64_t dv = p.vertices() - last_vertices_[i];
    std::fprintf(file_,
                 "%s{\"id\":%zu,\"quanta\":%llu,\"iterations\":%llu,\"vertices\":%zu,\"solved\":%s,"
                 "\"quanta_share\":%.4f,\"iteration_share\":%.4f,\"acceptance\":%.4f,\"paths\":%zu}",
                 i ? "," : "", i, static_cast<unsigned long long>(quanta_[i]),
                 static_cast<unsigned long long>(p.iterations()), p.vertices(), p.solved() ? "true" : "false",
                 quanta_total ? static_cast<double>(dq) / static_cast<double>(quanta_total) : 0.0,
                 iterations_total ? static_cast<double>(di) / static_cast<double>(iterations_total) : 0.0,
                 di ? static_cast<double>(dv) / static_cast<double>(di) : 0.0, p.publishedPaths());
    last_quanta_[i] = quanta_[i];
    last_iterations_[i] = p.iterations();
    last_vertices_[i] = p.vertices();
  }
  std::fprintf(file_, "],\"root\":{\"goal_distance\":%.5g,\"child_goal_distance\":[", root_best_goal_);
  for (std::size_t k = 0; k < child_best_goal_.size(); ++k)
    std::fprintf(file_, "%s%.4g", k ? "," : "", child_best_goal_[k]);
  // The root vertex nearest its goal, per child: how far that child's part is from its goal.
  std::fprintf(file_, "],\"best_vertex_child_goal_distance\":[");
  if (size > 0) {
    const double* q = root.store().state(static_cast<VertexId>(std::min(root_best_vertex_, size - 1)));
    for (std::size_t k = 0; k < root_node.children.size(); ++k) {
      const int c = root_node.children[k];
      const NodePlanner& child = *planners_[static_cast<std::size_t>(c)];
      child_state.resize(static_cast<std::size_t>(child.space().storageSize()));
      tree_.project(c, q, child_state.data());
      std::fprintf(file_, "%s%.4g", k ? "," : "", child.setup().goal->distance(child_state.data()));
    }
  }
  std::fprintf(file_, "],\"child_path_progress\":[");
  for (std::size_t k = 0; k < child_best_progress_.size(); ++k)
    std::fprintf(file_, "%s%.3f", k ? "," : "", child_best_progress_[k]);
  std::fprintf(file_, "]}}\n");
}

}  // namespace fibtree::engine::detail
