// Microbenchmarks of the hot path: sampling, distance, nearest queries (L-infinity vs L2, 4-D and
// 16-D, 1k/10k/100k vertices), one state check, one motion check, one RRT iteration.
// Heap allocations are counted by replacing operator new in this binary only.
#include <benchmark/benchmark.h>

// The counting operator new below pairs malloc with free on purpose.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "../engine/src/node_planner.hpp"
#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "fibtree/scenarios/loader.hpp"

namespace {
std::atomic<std::uint64_t> g_allocations{0};  // benchmark-binary instrumentation only
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace fibtree;

namespace {

spaces::Space diskSpace(int robots, spaces::Metric metric) {
  const double lo[] = {-10, -10}, hi[] = {10, 10};
  spaces::Space s;
  for (int r = 0; r < robots; ++r) s.addReal(lo, hi, r);
  return s.setMetric(metric);
}

void BM_SampleUniform(benchmark::State& state) {
  const auto space = diskSpace(static_cast<int>(state.range(0)) / 2, spaces::Metric::LInfinity);
  spaces::Rng rng(1);
  std::vector<double> q(space.storageSize());
  for (auto _ : state) {
    space.sampleUniform(rng, q.data());
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_SampleUniform)->Arg(4)->Arg(16);

void BM_Distance(benchmark::State& state) {
  const auto metric = state.range(1) ? spaces::Metric::L2 : spaces::Metric::LInfinity;
  const auto space = diskSpace(static_cast<int>(state.range(0)) / 2, metric);
  spaces::Rng rng(1);
  std::vector<double> a(space.storageSize()), b(space.storageSize());
  space.sampleUniform(rng, a.data());
  space.sampleUniform(rng, b.data());
  for (auto _ : state) benchmark::DoNotOptimize(space.distance(a.data(), b.data()));
  state.SetLabel(state.range(1) ? "L2" : "Linf");
}
BENCHMARK(BM_Distance)->Args({4, 0})->Args({4, 1})->Args({16, 0})->Args({16, 1});

// Nearest query on a tree that grew like an RRT (half the points near earlier ones).
void BM_Nearest(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const auto points = static_cast<std::size_t>(state.range(1));
  const auto metric = state.range(2) ? spaces::Metric::L2 : spaces::Metric::LInfinity;
  const auto space = diskSpace(dim / 2, metric);
  engine::TreeStore store(space.storageSize(), points + 1);
  engine::NearestIndex index(space, store);
  spaces::Rng rng(7);
  std::vector<double> q(space.storageSize());
  for (std::size_t i = 0; i < points; ++i) {
    if (i && rng.uniform01() < 0.5)
      space.sampleUniformNear(rng, store.state(static_cast<engine::VertexId>(rng.below(store.size()))), 0.5, q.data());
    else
      space.sampleUniform(rng, q.data());
    store.add(q.data(), 0);
    index.update();
  }
  for (auto _ : state) {
    space.sampleUniform(rng, q.data());
    benchmark::DoNotOptimize(index.nearest(q.data()));
  }
  state.SetLabel(state.range(2) ? "L2" : "Linf");
}
BENCHMARK(BM_Nearest)
    ->ArgsProduct({{4, 16}, {1000, 10000, 100000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Concurrent insert + query on one shared tree: each thread alternates an insert and a query.
void BM_ConcurrentInsertQuery(benchmark::State& state) {
  static engine::TreeStore* store = nullptr;
  static engine::NearestIndex* index = nullptr;
  static const spaces::Space space = diskSpace(2, spaces::Metric::LInfinity);
  if (state.thread_index() == 0) {
    store = new engine::TreeStore(space.storageSize(), std::size_t{1} << 23);
    index = new engine::NearestIndex(space, *store);
    const double origin[4] = {0, 0, 0, 0};
    store->add(origin, engine::kNoVertex);
  }
  spaces::Rng rng(static_cast<std::uint64_t>(state.thread_index()) + 11);
  std::vector<double> q(4);
  for (auto _ : state) {
    space.sampleUniform(rng, q.data());
    const engine::VertexId near = index->nearest(q.data());
    store->add(q.data(), near);
    index->update();
  }
  state.SetItemsProcessed(state.iterations());
  if (state.thread_index() == 0) {
    state.counters["vertices"] = static_cast<double>(store->size());
    delete index;
    delete store;
  }
}
BENCHMARK(BM_ConcurrentInsertQuery)->Threads(1)->Threads(2)->Iterations(100000)->UseRealTime();

engine::Problem loadScenario(const std::string& name) {
  return scenarios::loadFile(std::string(FIBTREE_SOURCE_DIR) + "/scenarios/data/" + name + ".yaml");
}

void BM_StateCheck(benchmark::State& state) {
  const engine::Problem problem = loadScenario("disks-in-crossing");
  const auto checker = problem.makeChecker();
  collision::CollisionContext ctx;
  spaces::Rng rng(3);
  std::vector<std::vector<double>> samples(1024, std::vector<double>(problem.space.storageSize()));
  for (auto& s : samples) problem.space.sampleUniform(rng, s.data());
  std::size_t k = 0, valid = 0;
  checker->isValid(samples[0].data(), ctx);  // sizes the context's scratch
  const std::uint64_t allocations_before = g_allocations.load();
  for (auto _ : state) valid += checker->isValid(samples[k++ & 1023].data(), ctx);
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
  state.counters["allocs_per_check"] = static_cast<double>(g_allocations.load() - allocations_before) / state.iterations();
}
BENCHMARK(BM_StateCheck);

void BM_MotionCheck(benchmark::State& state) {
  const engine::Problem problem = loadScenario("disks-in-crossing");
  const collision::MotionValidator motion(problem.makeChecker());
  collision::CollisionContext ctx;
  // A free segment of the default range (0.2 x extent) inside the west corridor.
  const std::vector<double> a = problem.space.fromConfig(std::vector<double>{-10, 0, 0, 10});
  const std::vector<double> b = problem.space.fromConfig(std::vector<double>{-5, 0, 0, 5});
  for (auto _ : state) benchmark::DoNotOptimize(motion.checkMotion(a.data(), b.data(), ctx));
  state.counters["states_per_motion"] = static_cast<double>(ctx.state_checks) / state.iterations();
}
BENCHMARK(BM_MotionCheck)->Unit(benchmark::kMicrosecond);

// One RRT iteration on Disks in Crossing with the paper's defaults (tree grows during the run).
void BM_RrtIteration(benchmark::State& state) {
  const engine::Problem problem = loadScenario("disks-in-crossing");
  auto motion = std::make_shared<collision::MotionValidator>(problem.makeChecker());
  // An unreachable goal keeps the tree growing for the whole benchmark.
  engine::NodeSetup setup;
  setup.motion = motion;
  setup.start = problem.start;
  setup.goal = std::make_shared<engine::BallGoal>(motion->checker().space(), problem.goal, 0.0);
  setup.range = 0.2 * problem.space.maxExtent();
  setup.goal_bias = 0.0;
  engine::NodePlanner node(std::move(setup));
  spaces::Rng rng(5);
  collision::CollisionContext ctx;
  engine::ExtendScratch scratch;
  scratch.fit(problem.space.storageSize());
  scheduler::StopToken stop;
  node.expand(2000, rng, ctx, scratch, stop);  // warm-up
  const std::uint64_t allocations_before = g_allocations.load();
  const std::uint64_t iterations_before = node.iterations();
  for (auto _ : state) node.expand(1, rng, ctx, scratch, stop);
  const double iterations = static_cast<double>(node.iterations() - iterations_before);
  state.counters["allocs_per_iter"] = static_cast<double>(g_allocations.load() - allocations_before) / iterations;
  state.counters["vertices"] = static_cast<double>(node.vertices());
}
BENCHMARK(BM_RrtIteration)->Unit(benchmark::kMicrosecond)->Iterations(20000);

}  // namespace

BENCHMARK_MAIN();
