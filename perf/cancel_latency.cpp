// Cancel latency: another thread trips the solve's StopToken while a multi-threaded solve runs,
// and we time trip -> solve() returning (the issue asks for at most 10 ms). Trips land at random
// times in [min, max] ms after the solve starts (seeded), so they hit every phase: quanta, section
// searches, rounds. A solve that ends before its trip is not a sample (counted apart).
//
//   build/bin/fibtree_cancel_latency reeds-shepp-decomposition --trips 50 --threads 2
//   build/bin/fibtree_cancel_latency reeds-shepp --planner ompl-est --threads 1   (any planner)
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "perf_options.hpp"

using namespace fibtree;
using Clock = std::chrono::steady_clock;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: fibtree_cancel_latency SCENARIO [--planner NAME] [--tree scenario|none|decomposition|prioritization]\n"
               "                              [--trips N] [--threads N] [--min-ms A] [--max-ms B] [--deterministic]\n");
  return 2;
}

/// The 1-minute load average: latencies on a machine with more runnable threads than cores
/// measure the kernel's time slices (4 ms ticks), not the engine.
std::string loadAverage() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f) return "?";
  char buf[64] = {};
  const bool ok = std::fgets(buf, sizeof buf, f) != nullptr;
  std::fclose(f);
  if (!ok) return "?";
  std::string s(buf);
  return s.substr(0, s.find(' '));
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  return i + 1 < v.size() ? v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]) : v[i];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string scenario = argv[1];
  engine::TreeChoice tree = engine::TreeChoice::Scenario;
  int trips = 50, threads = 2;
  double min_ms = 20, max_ms = 300;
  bool deterministic = false;
  std::string planner_name = "fibration-rrt";
  double drrt_roadmap_s = 1.0;
  const perf::Options options{{{"--tree", perf::treeInto(tree)},
                                {"--planner", [&](const char* v) { planner_name = v; return engine::parsePlanner(v).has_value(); }},
                                {"--drrt-roadmap-time", perf::doubleInto(drrt_roadmap_s)},
                                {"--trips", perf::intInto(trips)},
                                {"--threads", perf::intInto(threads)},
                                {"--min-ms", perf::doubleInto(min_ms)},
                                {"--max-ms", perf::doubleInto(max_ms)}},
                               {{"--deterministic", &deterministic}}};
  if (!perf::parseOptions(argc, argv, 2, options)) return usage();
  if (trips < 1 || threads < 1 || !(min_ms >= 0 && max_ms >= min_ms)) return usage();
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve(scenario));
  const std::string load_before = loadAverage();
  spaces::Rng rng(2024);
  std::vector<double> latency_ms;
  int finished_first = 0, not_cancelled = 0;
  for (int k = 0; latency_ms.size() < static_cast<std::size_t>(trips) && k < 4 * trips; ++k) {
    engine::PlannerSettings settings;
    settings.planner = *engine::parsePlanner(planner_name);
    settings.drrt_roadmap_time_s = drrt_roadmap_s;
    settings.tree = tree;
    settings.seed = static_cast<std::uint64_t>(k + 1);
    settings.threads = threads;
    settings.time_limit_s = 60;
    settings.deterministic = deterministic;
    settings.use_scenario_overrides = false;
    scheduler::StopToken stop;
    const auto delay = std::chrono::duration<double, std::milli>(rng.uniform(min_ms, max_ms));
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    Clock::time_point tripped{};
    const auto started = Clock::now();
    std::thread canceller([&] {
      std::unique_lock lock(m);
      if (cv.wait_until(lock, started + std::chrono::duration_cast<Clock::duration>(delay), [&] { return done; })) return;
      tripped = Clock::now();
      stop.requestStop(scheduler::StopReason::Cancelled);
    });
    const engine::Result r = engine::solve(problem, settings, &stop);
    const auto returned = Clock::now();
    {
      std::lock_guard lock(m);
      done = true;
    }
    cv.notify_one();
    canceller.join();
    if (tripped == Clock::time_point{}) {
      ++finished_first;
      continue;
    }
    if (r.status != engine::Status::Cancelled) ++not_cancelled;  // solved or timed out in the same instant
    latency_ms.push_back(std::chrono::duration<double, std::milli>(returned - tripped).count());
  }
  if (latency_ms.empty()) {
    std::printf("%s: every solve ended before its trip (%d)\n", scenario.c_str(), finished_first);
    return 1;
  }
  std::printf("%s, %s, tree %s, %d threads%s: %zu trips at %g-%g ms (%d solves ended first, %d ended otherwise)\n",
              scenario.c_str(), planner_name.c_str(), engine::toString(tree), threads, deterministic ? ", deterministic" : "",
              latency_ms.size(), min_ms, max_ms, finished_first, not_cancelled);
  std::printf("  trip -> return: median %.3f ms, p90 %.3f ms, max %.3f ms (load average %s before, %s after)\n",
              quantile(latency_ms, 0.5), quantile(latency_ms, 0.9), quantile(latency_ms, 1.0), load_before.c_str(),
              loadAverage().c_str());
  return 0;
}
