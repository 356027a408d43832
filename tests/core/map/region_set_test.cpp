#include "tp/map/region_set.hpp"

#include <gtest/gtest.h>

#include <random>

namespace tp {
namespace {

TEST(RegionSet, KeepsDisjointRectanglesApartAndMergesOverlappingOnes) {
  RegionSet s;
  s.add({0, 0, 2, 2});
  s.add({10, 10, 12, 12});
  EXPECT_EQ(s.regions().size(), 2u);
  EXPECT_EQ(s.cellCount(), 8);
  s.add({1, 1, 3, 3});  // overlaps the first
  ASSERT_EQ(s.regions().size(), 2u);
  EXPECT_EQ(s.bounds(), (CellRegion{0, 0, 12, 12}));
  EXPECT_TRUE(s.contains({2, 2}));
  EXPECT_FALSE(s.contains({5, 5}));
  s.add({1, 1, 11, 11});  // now everything is one
  EXPECT_EQ(s.regions().size(), 1u);
  s.add(CellRegion{});  // empty adds nothing
  EXPECT_EQ(s.regions().size(), 1u);
}

TEST(RegionSet, StaysDisjointAndCoversEveryAddedCell) {
  std::mt19937_64 rng(5);
  RegionSet s;
  std::vector<CellRegion> added;
  for (int i = 0; i < 100; ++i) {
    const int x = int(rng() % 2000), y = int(rng() % 2000);
    const CellRegion r{x, y, x + 1 + int(rng() % 6), y + 1 + int(rng() % 6)};
    s.add(r);
    added.push_back(r);
  }
  EXPECT_LE(s.regions().size(), RegionSet::kMaxRegions);
  for (std::size_t i = 0; i < s.regions().size(); ++i)
    for (std::size_t j = i + 1; j < s.regions().size(); ++j)
      EXPECT_TRUE(s.regions()[i].intersected(s.regions()[j]).empty());
  for (const CellRegion& r : added)
    for (int iy = r.iy0; iy < r.iy1; ++iy)
      for (int ix = r.ix0; ix < r.ix1; ++ix) ASSERT_TRUE(s.contains({ix, iy}));
  // Far fewer cells than the one bounding box the map used to keep.
  EXPECT_LT(s.cellCount(), s.bounds().cellCount());
}

TEST(RegionSet, GrowsAndClipsEachRectangle) {
  RegionSet s;
  s.add({0, 0, 1, 1});
  s.add({50, 50, 51, 51});
  const RegionSet g = s.grown(2, {0, 0, 52, 52});
  ASSERT_EQ(g.regions().size(), 2u);
  EXPECT_EQ(g.regions()[0], (CellRegion{0, 0, 3, 3}));
  EXPECT_EQ(g.regions()[1], (CellRegion{48, 48, 52, 52}));
}

}  // namespace
}  // namespace tp
