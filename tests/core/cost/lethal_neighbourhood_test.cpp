#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tp/cost/lethal_neighbourhood.hpp"

namespace tp {
namespace {

// The reference: count the square around each cell directly.
std::uint32_t bruteCount(const FloatLayer& lethal, int ix, int iy, int reach) {
  std::uint32_t n = 0;
  for (int y = iy - reach; y <= iy + reach; ++y)
    for (int x = ix - reach; x <= ix + reach; ++x)
      if (x >= 0 && y >= 0 && x < lethal.nx() && y < lethal.ny() && !(lethal(x, y) < 0.5f)) ++n;
  return n;
}

void expectMatchesBruteForce(const LethalNeighbourhood& n, const FloatLayer& lethal, int reach) {
  for (int iy = 0; iy < lethal.ny(); ++iy)
    for (int ix = 0; ix < lethal.nx(); ++ix)
      ASSERT_EQ(n.count(std::size_t(iy) * lethal.nx() + ix), bruteCount(lethal, ix, iy, reach))
          << "cell " << ix << "," << iy;
}

TEST(LethalNeighbourhood, MatchesADirectCountAfterRandomRegionUpdates) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> coord(0, 36);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int reach : {0, 1, 3, 6}) {
    FloatLayer lethal(37, 29, 0.0f);
    LethalNeighbourhood n(37, 29, reach);
    for (int round = 0; round < 30; ++round) {
      CellRegion r{coord(rng), coord(rng) % 29, 0, 0};
      r.ix1 = std::min(37, r.ix0 + 1 + coord(rng) / 4);
      r.iy1 = std::min(29, r.iy0 + 1 + coord(rng) / 4);
      for (int iy = r.iy0; iy < r.iy1; ++iy)
        for (int ix = r.ix0; ix < r.ix1; ++ix) {
          const double v = u(rng);
          lethal(ix, iy) = v < 0.1 ? NAN : v < 0.3 ? 1.0f : 0.0f;  // NaN counts as lethal
        }
      n.update(lethal, r);
      expectMatchesBruteForce(n, lethal, reach);
    }
  }
}

TEST(LethalNeighbourhood, ARegionPartlyOffTheGridUpdatesTheCellsOnIt) {
  FloatLayer lethal(10, 10, 0.0f);
  LethalNeighbourhood n(10, 10, 2);
  lethal(0, 0) = 1.0f;
  n.update(lethal, {-5, -5, 1, 1});
  expectMatchesBruteForce(n, lethal, 2);
  EXPECT_FALSE(n.noneNear(2 * 10 + 2));
  EXPECT_TRUE(n.noneNear(3 * 10 + 3));
}

}  // namespace
}  // namespace tp
