#include <gtest/gtest.h>

#include <random>

#include "terrain_sampler.hpp"

namespace tp {
namespace {

// A 100 x 70 field of random costs with a few lethal cells (not a multiple of the block size,
// so the edge blocks are partial).
struct Field {
  FloatLayer cost{100, 70, 0.0f}, lethal{100, 70, 0.0f};
  explicit Field(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> c(0.0f, 5.0f), u(0.0f, 1.0f);
    for (auto& v : cost.data()) v = c(rng);
    for (auto& v : lethal.data()) v = u(rng) < 0.05f ? 1.0f : 0.0f;
  }
};

TEST(TerrainSampler, AnIncrementalUpdateDrawsExactlyAsARebuild) {
  Field f(1);
  rrt::TerrainSampler incremental(f.cost, f.lethal);
  // A region turns lethal and another gets cheaper, then the sampler is told about both.
  const CellRegion wall{40, 10, 45, 60}, cheap{70, 50, 100, 70};
  for (int iy = wall.iy0; iy < wall.iy1; ++iy)
    for (int ix = wall.ix0; ix < wall.ix1; ++ix) f.lethal(ix, iy) = 1.0f;
  for (int iy = cheap.iy0; iy < cheap.iy1; ++iy)
    for (int ix = cheap.ix0; ix < cheap.ix1; ++ix) f.cost(ix, iy) = 0.0f;
  incremental.update(f.cost, f.lethal, wall);
  incremental.update(f.cost, f.lethal, {cheap.ix0, cheap.iy0, cheap.ix1 + 50, cheap.iy1 + 9});
  const rrt::TerrainSampler rebuilt(f.cost, f.lethal);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double a = u(rng), b = u(rng), c = u(rng), d = u(rng);
    const CellIndex x = incremental.draw(a, b, c, d);
    ASSERT_EQ(x, rebuilt.draw(a, b, c, d));
    ASSERT_FALSE(wall.contains(x)) << "drew a lethal cell " << x.ix << "," << x.iy;
    ASSERT_LT(f.lethal[x], 0.5f);
  }
}

// Deliveries only mark blocks; the rebuild waits for the next plan. Two changes noted over two
// deliveries, the second undoing part of the first, and one refresh: the same draws as a
// sampler built from scratch on the final layers.
TEST(TerrainSampler, ChangesNotedOverSeveralDeliveriesRefreshToARebuild) {
  Field f(3);
  rrt::TerrainSampler lazy(f.cost, f.lethal);
  const CellRegion first{10, 5, 60, 30}, second{30, 20, 90, 70};
  for (int iy = first.iy0; iy < first.iy1; ++iy)
    for (int ix = first.ix0; ix < first.ix1; ++ix) f.lethal(ix, iy) = 1.0f;
  lazy.markChanged(first);
  for (int iy = second.iy0; iy < second.iy1; ++iy)
    for (int ix = second.ix0; ix < second.ix1; ++ix) f.lethal(ix, iy) = 0.0f, f.cost(ix, iy) = 0.5f;
  lazy.markChanged(second);
  lazy.refresh(f.cost, f.lethal);
  const rrt::TerrainSampler rebuilt(f.cost, f.lethal);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double a = u(rng), b = u(rng), c = u(rng), d = u(rng);
    ASSERT_EQ(lazy.draw(a, b, c, d), rebuilt.draw(a, b, c, d));
  }
}

TEST(TerrainSampler, DrawsCellsInProportionToOneOverOnePlusCost) {
  FloatLayer cost(4, 1, 0.0f), lethal(4, 1, 0.0f);
  cost(1, 0) = 1.0f;    // weight 1/2
  cost(2, 0) = 3.0f;    // weight 1/4
  lethal(3, 0) = 1.0f;  // weight 0
  const rrt::TerrainSampler s(cost, lethal);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int counts[4] = {0, 0, 0, 0};
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[s.draw(u(rng), u(rng), u(rng), u(rng)).ix];
  const double total = 1.0 + 0.5 + 0.25;
  EXPECT_NEAR(counts[0] / double(n), 1.0 / total, 0.01);
  EXPECT_NEAR(counts[1] / double(n), 0.5 / total, 0.01);
  EXPECT_NEAR(counts[2] / double(n), 0.25 / total, 0.01);
  EXPECT_EQ(counts[3], 0);
}

}  // namespace
}  // namespace tp
