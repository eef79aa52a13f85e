// The nearest-neighbour index against a brute-force scan, in every space type, both metrics.
#include <gtest/gtest.h>

#include <limits>
#include <thread>

#include "fibtree/engine/nearest.hpp"
#include "fibtree/engine/tree_store.hpp"
#include "test_seed.hpp"

using fibtree::engine::kNoVertex;
using fibtree::engine::NearestIndex;
using fibtree::engine::TreeStore;
using fibtree::engine::VertexId;
using fibtree::spaces::Metric;
using fibtree::spaces::Rng;
using fibtree::spaces::Space;

namespace {

VertexId bruteForce(const Space& space, const TreeStore& store, const double* q, double* best_d) {
  VertexId best = kNoVertex;
  double d_best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < store.size(); ++i) {
    const double d = space.distance(q, store.state(static_cast<VertexId>(i)));
    if (d < d_best) {  // strict: ties keep the smaller id, as the index does
      d_best = d;
      best = static_cast<VertexId>(i);
    }
  }
  *best_d = d_best;
  return best;
}

Space makeSpace(const std::string& kind, Metric metric) {
  const double lo2[] = {-10, -10}, hi2[] = {10, 10};
  const double lo3[] = {-2, -2, -1}, hi3[] = {2, 2, 11};
  Space s;
  if (kind == "R4") {
    s.addReal(lo2, hi2, 0).addReal(lo2, hi2, 1);
  } else if (kind == "R16") {
    for (int r = 0; r < 8; ++r) s.addReal(lo2, hi2, r);
  } else if (kind == "SO2") {
    s.addSO2();
  } else if (kind == "SE2x3") {
    for (int r = 0; r < 3; ++r) s.addReal(lo2, hi2, r).addSO2(r);
  } else if (kind == "SE3") {
    s.addReal(lo3, hi3).addSO3();
  }
  return s.setMetric(metric);
}

struct Case {
  std::string space;
  Metric metric;
  std::size_t points;
};

class NearestMatchesBruteForce : public ::testing::TestWithParam<Case> {};

TEST_P(NearestMatchesBruteForce, OnRandomData) {
  const Case c = GetParam();
  const Space space = makeSpace(c.space, c.metric);
  Rng rng(fibtree::testing::testSeed(c.points * 7 + c.space.size()));
  TreeStore store(space.storageSize(), c.points + 16);
  NearestIndex index(space, store);
  std::vector<double> q(space.storageSize());
  const int queries = c.points >= 100000 ? 200 : 1000;
  const std::size_t check_every = std::max<std::size_t>(1, c.points / 8);
  for (std::size_t i = 0; i < c.points; ++i) {
    // Clustered and uniform points mixed, like a growing RRT.
    if (i > 0 && rng.uniform01() < 0.5)
      space.sampleUniformNear(rng, store.state(static_cast<VertexId>(rng.below(store.size()))), 0.2, q.data());
    else
      space.sampleUniform(rng, q.data());
    store.add(q.data(), i ? 0 : kNoVertex);
    index.update();
    if ((i + 1) % check_every == 0 || i + 1 == c.points) {
      for (int k = 0; k < queries / 8; ++k) {
        space.sampleUniform(rng, q.data());
        double d_index = 0, d_brute = 0;
        const VertexId got = index.nearest(q.data(), &d_index);
        const VertexId want = bruteForce(space, store, q.data(), &d_brute);
        ASSERT_EQ(got, want) << "after " << i + 1 << " points";
        ASSERT_EQ(d_index, d_brute);
      }
    }
  }
  EXPECT_GT(index.sealedCount(), 0u);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* s : {"R4", "R16", "SO2", "SE2x3", "SE3"})
    for (Metric m : {Metric::LInfinity, Metric::L2}) out.push_back({s, m, 1000});
  for (const char* s : {"R4", "R16"})
    for (Metric m : {Metric::LInfinity, Metric::L2}) out.push_back({s, m, 10000});
  out.push_back({"R4", Metric::LInfinity, 100000});
  out.push_back({"R16", Metric::LInfinity, 100000});
  return out;
}

INSTANTIATE_TEST_SUITE_P(EverySpace, NearestMatchesBruteForce, ::testing::ValuesIn(cases()), [](const auto& info) {
  return info.param.space + (info.param.metric == Metric::LInfinity ? "_Linf_" : "_L2_") +
         std::to_string(info.param.points);
});

TEST(NearestIndex, EmptyStoreHasNoNearest) {
  const double lo[] = {0}, hi[] = {1};
  const Space space = Space::realVector(lo, hi);
  TreeStore store(1, 10);
  NearestIndex index(space, store);
  const double q[] = {0.5};
  EXPECT_EQ(index.nearest(q), kNoVertex);
}

TEST(NearestIndex, TiesGoToTheSmallerId) {
  const double lo[] = {-1, -1}, hi[] = {1, 1};
  const Space space = Space::realVector(lo, hi);
  TreeStore store(2, 1000);
  NearestIndex index(space, store);
  const double a[] = {0.5, 0.0}, b[] = {-0.5, 0.0}, q[] = {0.0, 0.3};
  for (int i = 0; i < 300; ++i) {
    store.add(i % 2 ? a : b, 0);
    index.update();
  }
  double d = 0;
  EXPECT_EQ(index.nearest(q, &d), 0u);
  EXPECT_EQ(d, 0.5);
}

// The bound is the planners' max_vertices, exact: memory comes a chunk (4096 vertices) at a
// time, and a store of 450 used to take 4096.
TEST(TreeStore, HoldsExactlyItsBoundThenRefuses) {
  for (const std::size_t bound : {std::size_t{1}, std::size_t{450}, TreeStore::kChunkSize + 3}) {
    TreeStore store(2, bound);
    const double q[2] = {0.5, -0.5};
    for (std::size_t i = 0; i < bound; ++i) ASSERT_NE(store.add(q, 0), kNoVertex) << "vertex " << i << " of " << bound;
    EXPECT_EQ(store.add(q, 0), kNoVertex) << "bound " << bound;
    EXPECT_EQ(store.size(), bound);
    EXPECT_EQ(store.capacity(), bound);
  }
}

TEST(TreeStore, ConcurrentWritersLoseNothingAndReadersSeeOnlyCompleteVertices) {
  // Writers store (k, k, ..., k, writer) for their k-th vertex: a torn read would mix values.
  constexpr int kWriters = 2, kPerWriter = 20000, kSize = 6;
  const double lo[kSize] = {0, 0, 0, 0, 0, 0}, hi[kSize] = {1e6, 1e6, 1e6, 1e6, 1e6, 1e6};
  const Space space = Space::realVector(lo, hi);
  TreeStore store(kSize, kWriters * kPerWriter + 8);
  NearestIndex index(space, store);
  std::atomic<bool> done{false};
  std::atomic<long> bad_reads{0};
  std::thread reader([&] {
    std::vector<double> q(kSize, 5.0);
    while (!done.load()) {
      const std::size_t n = store.size();
      for (std::size_t i = n > 64 ? n - 64 : 0; i < n; ++i) {
        const double* s = store.state(static_cast<VertexId>(i));
        for (int k = 1; k < kSize - 1; ++k)
          if (s[k] != s[0]) ++bad_reads;
      }
      const VertexId v = index.nearest(q.data());
      if (n > 0 && v == kNoVertex) ++bad_reads;
    }
  });
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&, w] {
      double s[kSize];
      for (int k = 0; k < kPerWriter; ++k) {
        for (int j = 0; j < kSize - 1; ++j) s[j] = k;
        s[kSize - 1] = w;
        ASSERT_NE(store.add(s, 0), kNoVertex);
        index.update();
      }
    });
  }
  for (auto& t : writers) t.join();
  done = true;
  reader.join();
  EXPECT_EQ(bad_reads.load(), 0);
  ASSERT_EQ(store.size(), static_cast<std::size_t>(kWriters * kPerWriter));
  std::vector<int> seen(kWriters * kPerWriter, 0);
  for (std::size_t i = 0; i < store.size(); ++i) {
    const double* s = store.state(static_cast<VertexId>(i));
    ++seen[static_cast<int>(s[kSize - 1]) * kPerWriter + static_cast<int>(s[0])];
  }
  for (int v : seen) ASSERT_EQ(v, 1);
  // The index still agrees with brute force after concurrent building.
  Rng rng(fibtree::testing::testSeed());
  std::vector<double> q(kSize);
  for (int k = 0; k < 200; ++k) {
    for (double& x : q) x = rng.uniform(0, kPerWriter);
    double d1 = 0, d2 = 0;
    EXPECT_EQ(index.nearest(q.data(), &d1), bruteForce(space, store, q.data(), &d2));
  }
}

TEST(NearestIndex, ConcurrentQueriesAreExactOverEverythingPublishedBeforeThem) {
  // Two writers insert random states while two readers query: a query must return a published
  // vertex at least as close as every vertex published before it began. A tiny tail seals and
  // merges levels all the time, so level sets are retired and freed under the readers' feet
  // (ASan/TSan see any use after free).
  constexpr int kWriters = 2, kReaders = 2, kPerWriter = 6000, kSize = 4;
  const double lo[kSize] = {0, 0, 0, 0}, hi[kSize] = {1, 1, 1, 1};
  const Space space = Space::realVector(lo, hi);
  TreeStore store(kSize, kWriters * kPerWriter + 8);
  NearestIndex index(space, store, {.tail_capacity = 4, .leaf_size = 3});
  const std::uint64_t seed = fibtree::testing::testSeed(77);
  std::atomic<int> writers_done{0};
  std::atomic<long> queries{0}, wrong{0}, unpublished{0};
  std::vector<std::thread> threads;
  for (int w = 0; w < kWriters; ++w)
    threads.emplace_back([&, w] {
      Rng rng(seed + static_cast<std::uint64_t>(w));
      double s[kSize];
      for (int k = 0; k < kPerWriter; ++k) {
        for (double& x : s) x = rng.uniform01();
        ASSERT_NE(store.add(s, 0), kNoVertex);
        index.update();
      }
      ++writers_done;
    });
  for (int r = 0; r < kReaders; ++r)
    threads.emplace_back([&, r] {
      Rng rng(seed + 100 + static_cast<std::uint64_t>(r));
      double q[kSize];
      while (writers_done.load() < kWriters) {
        const std::size_t before = store.size();
        // Half the queries sit next to one of the newest vertices, in the tail or a fresh level.
        if (before > 0 && rng.uniform01() < 0.5) {
          const auto near = static_cast<VertexId>(before - 1 - rng.below(std::min<std::size_t>(before, 8)));
          for (int k = 0; k < kSize; ++k) q[k] = store.state(near)[k] + rng.uniform(-1e-4, 1e-4);
        } else {
          for (double& x : q) x = rng.uniform01();
        }
        double d = 0;
        const VertexId v = index.nearest(q, &d);
        const std::size_t after = store.size();
        ++queries;
        if (before == 0) continue;
        if (v == kNoVertex || v >= after) {
          ++unpublished;
          continue;
        }
        if (space.distance(q, store.state(v)) != d) ++wrong;
        // Against the newest 64 every time, against the whole prefix every 16th query.
        const std::size_t from = queries % 16 == 0 ? 0 : before - std::min<std::size_t>(before, 64);
        for (std::size_t i = from; i < before; ++i)
          if (space.distance(q, store.state(static_cast<VertexId>(i))) < d) {
            ++wrong;
            break;
          }
      }
    });
  for (auto& t : threads) t.join();
  std::printf("%ld concurrent queries\n", queries.load());
  EXPECT_GT(queries.load(), 0);
  EXPECT_EQ(unpublished.load(), 0);
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_GT(index.levelCount(), 1u);
  ASSERT_EQ(store.size(), static_cast<std::size_t>(kWriters * kPerWriter));
  // Settled: equal to brute force, bit for bit.
  Rng rng(seed + 1000);
  double q[kSize];
  for (int k = 0; k < 300; ++k) {
    for (double& x : q) x = rng.uniform01();
    double d1 = 0, d2 = 0;
    EXPECT_EQ(index.nearest(q, &d1), bruteForce(space, store, q, &d2));
    EXPECT_EQ(d1, d2);
  }
}

}  // namespace
