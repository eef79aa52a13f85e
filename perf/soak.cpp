// Soak: many short solves in one process. Even solves reload the scenario (a fresh Problem), odd
// ones reuse one Problem object; planners, trees and thread counts rotate. Every path is
// re-checked by engine::checkPath (a fresh checker with the true geometry, 10x finer than the
// planners). Prints the resident memory after the warm-up and at the end.
//
//   fibtree_soak [--solves N] [--warmup W] [--scenario NAME] [--resolution R] [--max-growth PCT]
//
// Exit 0 when every path is valid and resident memory grew at most PCT % (default 5) after the
// warm-up; 1 otherwise; 2 for bad arguments.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"

namespace {

using namespace fibtree;

struct Options {
  int solves = 10000;
  int warmup = 500;
  std::string scenario = "disks-on-square";
  double resolution = 0.0001;
  double max_growth_percent = 5.0;
};

double residentMb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

double peakResidentMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;  // kB
  return 0.0;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return false;
    const char* value = argv[++i];
    char* end = nullptr;
    if (arg == "--solves") o.solves = static_cast<int>(std::strtol(value, &end, 10));
    else if (arg == "--warmup") o.warmup = static_cast<int>(std::strtol(value, &end, 10));
    else if (arg == "--resolution") o.resolution = std::strtod(value, &end);
    else if (arg == "--max-growth") o.max_growth_percent = std::strtod(value, &end);
    else if (arg == "--scenario") o.scenario = value, end = const_cast<char*>(value) + std::string(value).size();
    else return false;
    if (!end || *end != '\0') return false;
  }
  return o.solves >= 1 && o.warmup >= 0 && o.warmup < o.solves && o.resolution > 0 && o.max_growth_percent >= 0;
}

// Solve k's settings: four planner/tree variants, one or two threads, seed k.
engine::PlannerSettings settingsFor(int k) {
  engine::PlannerSettings s;
  s.seed = static_cast<std::uint64_t>(k);
  s.time_limit_s = 10;
  constexpr engine::TreeChoice kTrees[] = {engine::TreeChoice::None, engine::TreeChoice::Decomposition,
                                           engine::TreeChoice::Prioritization};
  if (k % 4 == 3) {
    s.planner = engine::PlannerKind::Rrt;
  } else {
    s.tree = kTrees[k % 4];
    s.threads = 1 + (k / 4) % 2;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: fibtree_soak [--solves N] [--warmup W < N] [--scenario NAME] [--resolution R > 0] "
                 "[--max-growth PCT]\n");
    return 2;
  }
  std::string file;
  engine::Problem reused;
  try {
    file = scenarios::resolve(o.scenario);
    reused = scenarios::loadFile(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fibtree_soak: %s\n", e.what());
    return 2;
  }
  std::printf("soak: %d solves of %s (even: reloaded, odd: one reused Problem), checked at %.2g\n", o.solves,
              o.scenario.c_str(), o.resolution);
  const auto t0 = std::chrono::steady_clock::now();
  int invalid = 0, unsolved = 0;
  double rss_warm = residentMb();
  double solve_s = 0.0;
  for (int k = 0; k < o.solves; ++k) {
    if (k == o.warmup) {
      rss_warm = residentMb();
      std::printf("after warm-up (%d solves): resident %.1f MB\n", k, rss_warm);
    }
    const engine::Problem fresh = k % 2 == 0 ? scenarios::loadFile(file) : engine::Problem{};
    const engine::Problem& problem = k % 2 == 0 ? fresh : reused;
    const engine::PlannerSettings settings = settingsFor(k);
    const engine::Result r = engine::solve(problem, settings);
    solve_s += r.time_s;
    if (!r.solved()) {
      ++unsolved;
      std::printf("  solve %d (seed %d): %s\n", k, k, engine::toString(r.status));
      continue;
    }
    const engine::PathCheck check = engine::checkPath(problem, r.path, o.resolution);
    if (!check.valid) {
      ++invalid;
      std::printf("  solve %d (seed %d, %s, %d threads): INVALID path: %s\n", k, k, r.planner.c_str(), settings.threads,
                  check.reason.c_str());
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rss_end = residentMb();
  const double growth = 100.0 * (rss_end - rss_warm) / rss_warm;
  std::printf("end (%d solves): resident %.1f MB, peak %.1f MB, growth after warm-up %+.2f %%\n", o.solves, rss_end,
              peakResidentMb(), growth);
  std::printf("invalid paths %d, unsolved %d; wall %.1f s (solving %.1f s, %.1f ms per solve)\n", invalid, unsolved,
              wall_s, solve_s, 1e3 * solve_s / o.solves);
  if (invalid > 0) return 1;
  if (growth > o.max_growth_percent) {
    std::printf("resident memory grew more than %.1f %%\n", o.max_growth_percent);
    return 1;
  }
  return 0;
}
