// Thread scaling of one scenario, robust to a busy machine: `fibtree bench` reports wall-clock
// iterations/s, which other processes on the same cores distort; this also reports iterations per
// CPU-second of the process, which contention inside the engine (shared cache lines, waiting)
// lowers and time slices given to other processes do not. Thread counts are interleaved run by run.
//
//   build/bin/fibtree_scaling disks-in-maze --tree none --runs 20 --threads 1,2
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"

using namespace fibtree;

namespace {

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int usage() {
  std::fprintf(stderr,
               "usage: fibtree_scaling SCENARIO [--tree scenario|none|decomposition|prioritization] [--runs N]\n"
               "                       [--threads 1,2] [--time-limit S] [--deterministic] [--fixed-quantum]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string scenario = argv[1];
  engine::TreeChoice tree = engine::TreeChoice::Scenario;
  int runs = 10;
  double time_limit_s = 30;
  bool deterministic = false, fixed_quantum = false;
  std::vector<int> threads = {1, 2};
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--tree" && has_value) {
      const auto t = engine::parseTreeChoice(argv[++i]);
      if (!t) return usage();
      tree = *t;
    } else if (a == "--runs" && has_value) {
      runs = std::atoi(argv[++i]);
    } else if (a == "--time-limit" && has_value) {
      time_limit_s = std::atof(argv[++i]);
    } else if (a == "--threads" && has_value) {
      threads.clear();
      for (char* tok = std::strtok(argv[++i], ","); tok; tok = std::strtok(nullptr, ",")) threads.push_back(std::atoi(tok));
    } else if (a == "--deterministic") {
      deterministic = true;
    } else if (a == "--fixed-quantum") {
      fixed_quantum = true;
    } else {
      return usage();
    }
  }
  if (runs < 1 || threads.empty()) return usage();
  for (int t : threads)
    if (t < 1) return usage();
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve(scenario));
  struct Sample {
    std::vector<double> wall_rate, cpu_rate, time_s, cpu_per_wall;
    int solved = 0;
  };
  std::map<int, Sample> samples;
  for (int k = 0; k < runs; ++k)
    for (int t : threads) {
      engine::PlannerSettings settings;
      settings.tree = tree;
      settings.seed = static_cast<std::uint64_t>(k + 1);
      settings.threads = t;
      settings.time_limit_s = time_limit_s;
      settings.deterministic = deterministic;
      settings.adaptive_quantum = !fixed_quantum;
      settings.use_scenario_overrides = false;
      const double cpu0 = cpuSeconds();
      const engine::Result r = engine::solve(problem, settings);
      const double cpu = cpuSeconds() - cpu0;
      Sample& s = samples[t];
      s.solved += r.solved();
      if (r.solved()) s.time_s.push_back(r.time_s);
      if (r.time_s > 0) s.wall_rate.push_back(static_cast<double>(r.iterations) / r.time_s);
      if (cpu > 0) s.cpu_rate.push_back(static_cast<double>(r.iterations) / cpu);
      if (r.time_s > 0) s.cpu_per_wall.push_back(cpu / r.time_s);
    }
  std::printf("%s, tree %s, %d runs%s%s (medians)\n", scenario.c_str(), engine::toString(tree), runs,
              deterministic ? ", deterministic" : "", fixed_quantum ? ", fixed quantum" : "");
  std::printf("  %7s %8s %12s %14s %16s %12s\n", "threads", "solved", "median s", "iterations/s", "iterations/CPU-s",
              "CPU s/wall s");
  for (const auto& [t, s] : samples)
    std::printf("  %7d %5d/%-2d %12.4g %14.0f %16.0f %12.2f\n", t, s.solved, runs, median(s.time_s),
                median(s.wall_rate), median(s.cpu_rate), median(s.cpu_per_wall));
  if (samples.size() >= 2) {
    const Sample& one = samples.begin()->second;
    for (auto it = std::next(samples.begin()); it != samples.end(); ++it)
      std::printf("  %d vs %d threads: iterations/s x%.2f, iterations/CPU-s x%.2f, median time x%.2f\n", it->first,
                  samples.begin()->first, median(it->second.wall_rate) / median(one.wall_rate),
                  median(it->second.cpu_rate) / median(one.cpu_rate), median(it->second.time_s) / median(one.time_s));
  }
  return 0;
}
