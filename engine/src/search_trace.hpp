#pragma once
// Internal: a JSON-lines trace of one Fibration-RRT solve (PlannerSettings::trace_path), to see
// why a run stalls. Every `interval` of wall time it writes one line per solve with, per node:
// quanta and iterations (cumulative and this interval's share), vertices, the share of this
// interval's iterations that added a vertex (for a node with children: the acceptance of its
// restriction samples) and, for the root, what its tree looks like near the frontier: its best
// goal distance and, per child, how close any root vertex's projection came to that child's goal
// and to the end of that child's published path (arc-length progress along it). Section searches
// write one line each (node, outcome, vertices added, seconds).
//
// Threading: quantumDone() and sectionSearch() may be called by any worker; a mutex guards the
// file (the trace is off by default and its cost is a diagnostic's). It only reads the planners,
// so a traced solve runs the same search as an untraced one.
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fibtree/engine/fibration_tree.hpp"
#include "node_planner.hpp"

namespace fibtree::engine::detail {

class SearchTrace {
 public:
  /// Opens `path` for writing; throws std::runtime_error naming it if that fails.
  SearchTrace(const std::string& path, double interval_s, const FibrationTree& tree,
              const std::vector<std::unique_ptr<NodePlanner>>& planners);
  ~SearchTrace();
  SearchTrace(const SearchTrace&) = delete;
  SearchTrace& operator=(const SearchTrace&) = delete;

  /// After a quantum of `node`; writes a sample when the interval has passed.
  void quantumDone(int node);
  void sectionSearch(int node, bool reached, std::size_t vertices_before, double seconds);
  /// The root was replaced by `fresh` (restart number `restart`) after `iterations`, `vertices`.
  void rootRestarted(const NodePlanner& fresh, int restart, std::uint64_t iterations, std::size_t vertices);
  /// A free-form event (e.g. a restart), with the time and a JSON object body.
  void event(const std::string& kind, const std::string& json_fields);
  /// The last sample and a closing line.
  void finish(const std::string& status);

 private:
  void sampleLocked(double t);
  double now() const;

  const FibrationTree& tree_;
  const std::vector<std::unique_ptr<NodePlanner>>& planners_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point t0_;
  double interval_s_, next_sample_s_ = 0.0;
  std::vector<std::uint64_t> quanta_, last_quanta_, last_iterations_, last_vertices_;
  // Root frontier, updated incrementally over the vertices added since the last sample.
  const NodePlanner* root_;
  std::size_t root_scanned_ = 0;
  double root_best_goal_ = 1e300;
  std::size_t root_best_vertex_ = 0;
  std::vector<double> child_best_goal_, child_best_progress_;
};

}  // namespace fibtree::engine::detail
