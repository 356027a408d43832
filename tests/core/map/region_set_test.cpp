#include "tp/map/region_set.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace tp {
namespace {

// Brute force: the distinct cells of `rects` inside [0, n)^2.
std::int64_t distinctCells(const std::vector<CellRegion>& rects, int n) {
  std::vector<char> seen(std::size_t(n) * n, 0);
  std::int64_t count = 0;
  for (const CellRegion& r : rects)
    for (int iy = r.iy0; iy < r.iy1; ++iy)
      for (int ix = r.ix0; ix < r.ix1; ++ix) count += !std::exchange(seen[iy * n + ix], 1);
  return count;
}

TEST(RegionSet, AddsOnlyTheCellsNotCoveredYet) {
  RegionSet s;
  s.add({0, 0, 2, 2});
  s.add({10, 10, 12, 12});
  EXPECT_EQ(s.regions().size(), 2u);
  EXPECT_EQ(s.cellCount(), 8);
  s.add({1, 1, 3, 3});  // overlaps the first: its three new cells come as two pieces
  EXPECT_EQ(s.regions().size(), 4u);
  EXPECT_EQ(s.cellCount(), 11);
  EXPECT_EQ(s.bounds(), (CellRegion{0, 0, 12, 12}));
  EXPECT_TRUE(s.contains({2, 2}));
  EXPECT_FALSE(s.contains({5, 5}));
  const std::size_t before = s.regions().size();
  s.add({0, 0, 2, 2});  // already covered: nothing changes
  s.add(CellRegion{});  // empty adds nothing
  EXPECT_EQ(s.regions().size(), before);
  s.add({0, 0, 12, 12});
  EXPECT_EQ(s.cellCount(), 144);
  EXPECT_EQ(s.regions().size(), 1u);  // it covers them all: merged into it
}

TEST(RegionSet, MergesOverlappingRectanglesWhoseBoxWastesLittle) {
  RegionSet s;
  s.add({0, 0, 100, 100});
  s.add({10, 5, 110, 100});  // the same view shifted: the box holds 1.06x their cells
  ASSERT_EQ(s.regions().size(), 1u);
  EXPECT_EQ(s.regions()[0], (CellRegion{0, 0, 110, 100}));
  s.add({100, 90, 200, 190});  // a corner overlap: its box would hold 2x, so it is pieced
  EXPECT_GT(s.regions().size(), 1u);
  EXPECT_EQ(s.cellCount(), 110 * 100 + 100 * 100 - 10 * 10);
}

TEST(RegionSet, NeighbouringTilesStayTight) {
  // Tiles of a scan grown by a footprint overlap their neighbours; the set must still cover
  // only their cells, not the bounding box (the chain merge this replaces made one 30 m box).
  RegionSet s;
  std::vector<CellRegion> added;
  for (int k = 0; k < 12; ++k) {  // 12 tiles and their pieces stay under the cap
    const CellRegion r = CellRegion{10 * k + 5, 10 * k + 5, 10 * k + 15, 10 * k + 15}.grown(3);
    s.add(r);
    added.push_back(r);
  }
  EXPECT_LE(s.regions().size(), RegionSet::kMaxRegions);
  EXPECT_EQ(s.cellCount(), distinctCells(added, 300));
  EXPECT_LT(s.cellCount(), s.bounds().cellCount() / 4);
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
  // Merged past the cap, so it covers more than was added, but counts no cell twice.
  std::vector<CellRegion> kept = s.regions();
  EXPECT_EQ(s.cellCount(), distinctCells(kept, 2100));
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
