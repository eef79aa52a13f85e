// Thread scaling of one scenario, robust to a busy machine: `fibtree bench` reports wall-clock
// iterations/s, which other processes on the same cores distort; this also reports iterations per
// CPU-second of the process, which contention inside the engine (shared cache lines, waiting)
// lowers and time slices given to other processes do not. Thread counts are interleaved run by run.
//
// The ceiling: each run also solves its one-thread case twice at once, on two std::threads that
// share nothing (same seed, so the same work as the one-thread run: the rates compare). Their summed iterations/s is what the machine gives two independent
// workers at that moment; a VM whose host is busy gives the second core much less than the first
// (seen: 0.74x), which caps any engine. "vs ceiling" compares the engine's two threads with it.
//
//   build/bin/fibtree_scaling disks-in-maze --tree none --runs 20 --threads 1,2 --with-deterministic
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "perf_options.hpp"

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
               "                       [--threads 1,2] [--time-limit S] [--deterministic | --with-deterministic]\n"
               "                       [--fixed-quantum]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string scenario = argv[1];
  engine::TreeChoice tree = engine::TreeChoice::Scenario;
  int runs = 10;
  double time_limit_s = 30;
  bool deterministic = false, with_deterministic = false, fixed_quantum = false;
  std::vector<int> threads = {1, 2};
  const perf::Options options{{{"--tree", perf::treeInto(tree)},
                                {"--runs", perf::intInto(runs)},
                                {"--time-limit", perf::doubleInto(time_limit_s)},
                                {"--threads", perf::intsInto(threads)}},
                               {{"--deterministic", &deterministic},
                                {"--with-deterministic", &with_deterministic},
                                {"--fixed-quantum", &fixed_quantum}}};
  if (!perf::parseOptions(argc, argv, 2, options)) return usage();
  if (runs < 1 || threads.empty()) return usage();
  for (int t : threads)
    if (t < 1) return usage();
  const engine::Problem problem = scenarios::loadFile(scenarios::resolve(scenario));
  struct Sample {
    std::vector<double> wall_rate, cpu_rate, time_s, censored_time_s, cpu_per_wall;
    int solved = 0;
  };
  // (threads, deterministic) -> samples; --with-deterministic adds a deterministic row per count > 1.
  std::vector<std::pair<int, bool>> configs;
  for (int t : threads) configs.push_back({t, deterministic});
  if (with_deterministic && !deterministic)
    for (int t : threads)
      if (t > 1) configs.push_back({t, true});
  std::map<std::pair<int, bool>, Sample> samples;
  auto settingsFor = [&](std::uint64_t seed, int t, bool det) {
    engine::PlannerSettings settings;
    settings.tree = tree;
    settings.seed = seed;
    settings.threads = t;
    settings.time_limit_s = time_limit_s;
    settings.deterministic = det;
    settings.adaptive_quantum = !fixed_quantum;
    settings.use_scenario_overrides = false;
    return settings;
  };
  std::vector<double> pair_rate;  // two independent one-thread solves at once: summed iterations/s
  for (int k = 0; k < runs; ++k) {
    const auto seed = static_cast<std::uint64_t>(k + 1);
    {
      engine::Result a, b;
      std::thread other([&] { b = engine::solve(problem, settingsFor(seed, 1, deterministic)); });
      a = engine::solve(problem, settingsFor(seed, 1, deterministic));
      other.join();
      if (a.time_s > 0 && b.time_s > 0)
        pair_rate.push_back(static_cast<double>(a.iterations) / a.time_s + static_cast<double>(b.iterations) / b.time_s);
    }
    for (const auto& config : configs) {
      const double cpu0 = cpuSeconds();
      const engine::Result r = engine::solve(problem, settingsFor(seed, config.first, config.second));
      const double cpu = cpuSeconds() - cpu0;
      Sample& s = samples[config];
      s.solved += r.solved();
      if (r.solved()) s.time_s.push_back(r.time_s);
      s.censored_time_s.push_back(r.solved() ? r.time_s : time_limit_s);
      if (r.time_s > 0) s.wall_rate.push_back(static_cast<double>(r.iterations) / r.time_s);
      if (cpu > 0) s.cpu_rate.push_back(static_cast<double>(r.iterations) / cpu);
      if (r.time_s > 0) s.cpu_per_wall.push_back(cpu / r.time_s);
    }
  }
  std::printf("%s, tree %s, %d runs%s%s (medians; \"all runs\" counts an unsolved run as the limit)\n",
              scenario.c_str(), engine::toString(tree), runs, deterministic ? ", deterministic" : "",
              fixed_quantum ? ", fixed quantum" : "");
  std::printf("  %-10s %8s %10s %10s %14s %16s %12s\n", "threads", "solved", "median s", "all runs", "iterations/s",
              "iterations/CPU-s", "CPU s/wall s");
  auto label = [](const std::pair<int, bool>& c) { return std::to_string(c.first) + (c.second ? " det" : ""); };
  for (const auto& config : configs) {
    const Sample& s = samples[config];
    std::printf("  %-10s %5d/%-2d %10.4g %10.4g %14.0f %16.0f %12.2f\n", label(config).c_str(), s.solved, runs,
                median(s.time_s), median(s.censored_time_s), median(s.wall_rate), median(s.cpu_rate),
                median(s.cpu_per_wall));
  }
  const Sample& one = samples[configs.front()];
  for (std::size_t c = 1; c < configs.size(); ++c) {
    const Sample& s = samples[configs[c]];
    std::printf("  %s vs %s: iterations/s x%.2f, iterations/CPU-s x%.2f, median time x%.2f (all runs x%.2f)\n",
                label(configs[c]).c_str(), label(configs.front()).c_str(), median(s.wall_rate) / median(one.wall_rate),
                median(s.cpu_rate) / median(one.cpu_rate), median(s.time_s) / median(one.time_s),
                median(s.censored_time_s) / median(one.censored_time_s));
  }
  std::printf("  ceiling, two independent one-thread solves at once: iterations/s x%.2f of one",
              median(pair_rate) / median(one.wall_rate));
  const auto two = samples.find({2, deterministic});
  if (two != samples.end())
    std::printf("; 2 threads reach %.0f %% of it", 100.0 * median(two->second.wall_rate) / median(pair_rate));
  std::printf("\n");
  return 0;
}
