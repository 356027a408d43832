#include "cell_set.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

namespace tp::perception {
namespace {

// Against std::set and CellRegion::united over the same random inserts: the answers, the
// first-touch order and the bounding box; clear() empties all three.
TEST(CellSet, KeepsFirstTouchOrderAndTheBoundingBox) {
  CellSet set(70, 40);
  std::mt19937_64 rng(5);
  for (int round = 0; round < 3; ++round) {
    std::set<std::pair<int, int>> reference;
    std::vector<CellIndex> order;
    CellRegion bounds;
    const int n = round == 2 ? 1 : 500;
    for (int i = 0; i < n; ++i) {
      const CellIndex c{int(rng() % 70), int(rng() % 40)};
      const bool fresh = reference.insert({c.ix, c.iy}).second;
      if (fresh) {
        order.push_back(c);
        bounds = bounds.united(CellRegion::cell(c));
      }
      ASSERT_EQ(set.insert(c), fresh);
      ASSERT_TRUE(set.contains(c));
    }
    ASSERT_EQ(set.size(), order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      EXPECT_EQ(set.cells()[i].ix, order[i].ix);
      EXPECT_EQ(set.cells()[i].iy, order[i].iy);
    }
    const CellRegion b = set.bounds();
    EXPECT_EQ(b.ix0, bounds.ix0);
    EXPECT_EQ(b.iy0, bounds.iy0);
    EXPECT_EQ(b.ix1, bounds.ix1);
    EXPECT_EQ(b.iy1, bounds.iy1);
    set.clear();
    EXPECT_TRUE(set.empty());
    EXPECT_TRUE(set.bounds().empty());
    EXPECT_FALSE(set.contains(order.front()));
  }
}

}  // namespace
}  // namespace tp::perception
