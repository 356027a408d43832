#include "cell_hits.hpp"

#include <gtest/gtest.h>

namespace tp::perception {
namespace {

TEST(CellHits, AVoxelIsNewOnlyOnce) {
  CellHits h(0.1, 40, 20);
  EXPECT_TRUE(h.insert({1.23f, 0.45f, 0.61f}));
  EXPECT_FALSE(h.insert({1.21f, 0.41f, 0.69f}));  // the same 0.1 m voxel
  EXPECT_TRUE(h.insert({1.23f, 0.45f, 0.71f}));   // the one above
  EXPECT_EQ(h.voxelCount(), 2u);
}

// Cell (12, 4) spans [1.2, 1.3) x [0.4, 0.5); voxel 6 in z spans [0.6, 0.7), centre 0.65.
TEST(CellHits, AHitCountsWhereItsVoxelCentreLiesInTheBand) {
  CellHits h(0.1, 40, 20);
  h.insert({1.23f, 0.45f, 0.61f});
  EXPECT_TRUE(h.any({12, 4}, 0.64, 0.66));
  EXPECT_TRUE(h.any({12, 4}, 0.3, 1.5));
  EXPECT_FALSE(h.any({12, 4}, 0.66, 1.5));  // the centre is below
  EXPECT_FALSE(h.any({12, 4}, 0.0, 0.64));
  EXPECT_FALSE(h.any({13, 4}, 0.0, 2.0));  // the neighbouring cell returned nothing
  EXPECT_FALSE(h.any({12, 5}, 0.0, 2.0));
  EXPECT_EQ(h.bandLow(0.25), 2);  // centre 0.25
  EXPECT_EQ(h.bandHigh(0.24), 1);
  EXPECT_EQ(h.bandLow(-0.31), -3);  // centre -0.25
}

}  // namespace
}  // namespace tp::perception
