#include "height_mipmap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "test_support.hpp"
#include "tp/diagnostics.hpp"
#include "tp/random/portable_draws.hpp"

namespace tp::sim {
namespace {

constexpr float kNegInf = -std::numeric_limits<float>::infinity();

FloatLayer randomField(int nx, int ny, std::mt19937_64& rng) {
  FloatLayer f(nx, ny, 0.0f);
  for (float& h : f.data()) h = unitDraw(rng) < 0.1 ? kUnknown : float(10.0 * unitDraw(rng) - 5.0);
  return f;
}

// Max of the level-0 block a level-k cell covers, computed straight from the layer.
float bruteBlockMax(const FloatLayer& f, int k, int i, int j) {
  float m = kNegInf;
  const int s = 1 << k;
  for (int iy = j * s; iy < std::min((j + 1) * s, f.ny()); ++iy)
    for (int ix = i * s; ix < std::min((i + 1) * s, f.nx()); ++ix)
      if (!std::isnan(f(ix, iy))) m = std::max(m, f(ix, iy));
  return m;
}

TEST(HeightMipmap, EveryLevelHoldsTheMaxOfItsBlockOnRandomFields) {
  std::mt19937_64 rng(7);
  const int sizes[][2] = {{1, 1}, {1, 9}, {13, 1}, {16, 16}, {37, 53}, {64, 17}, {100, 100}};
  for (const auto& size : sizes) {
    const FloatLayer f = randomField(size[0], size[1], rng);
    const HeightMipmap m(GridGeometry({-3.0, 2.0}, 0.25, size[0], size[1]), f);
    const int longest = std::max(size[0], size[1]);
    EXPECT_EQ(m.levelCount(), 1 + int(std::ceil(std::log2(double(longest)))));
    for (int k = 0; k < m.levelCount(); ++k) {
      const HeightMipmap::Level& level = m.level(k);
      ASSERT_EQ(level.nx, (size[0] + (1 << k) - 1) >> k);
      ASSERT_EQ(level.ny, (size[1] + (1 << k) - 1) >> k);
      EXPECT_EQ(level.cells, double(1 << k));
      for (int j = 0; j < level.ny; ++j)
        for (int i = 0; i < level.nx; ++i)
          ASSERT_EQ(level.at(i, j), bruteBlockMax(f, k, i, j))
              << size[0] << "x" << size[1] << " level " << k << " cell " << i << "," << j;
    }
    EXPECT_EQ(m.level(m.levelCount() - 1).nx, 1);
    EXPECT_EQ(m.level(m.levelCount() - 1).ny, 1);
  }
}

TEST(HeightMipmap, UnknownCellsAreMinusInfinityAndAllUnknownBlocksStaySo) {
  FloatLayer f(4, 4, 1.0f);
  for (int iy = 0; iy < 2; ++iy)
    for (int ix = 0; ix < 2; ++ix) f(ix, iy) = kUnknown;
  const HeightMipmap m(GridGeometry({0.0, 0.0}, 1.0, 4, 4), f);
  EXPECT_EQ(m.height(0, 0), kNegInf);
  EXPECT_EQ(m.height(2, 0), 1.0f);
  EXPECT_EQ(m.level(1).at(0, 0), kNegInf);
  EXPECT_EQ(m.level(1).at(1, 0), 1.0f);
  EXPECT_EQ(m.level(2).at(0, 0), 1.0f);
}

TEST(HeightMipmap, RejectsALayerOfAnotherSize) {
  const FloatLayer f(5, 4, 0.0f);
  EXPECT_THROW(HeightMipmap(GridGeometry({0.0, 0.0}, 1.0, 4, 4), f), InputError);
}

}  // namespace
}  // namespace tp::sim
