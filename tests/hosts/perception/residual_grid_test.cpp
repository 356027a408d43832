#include "residual_grid.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace tp::perception {
namespace {

// Nodes every 10 cells; the prior counts as 4 cells.
ResidualGrid grid() { return ResidualGrid(100, 80, 10, 4.0); }

TEST(ResidualGrid, OneCellOnANodeMovesItByItsShareAndTapersBilinearly) {
  ResidualGrid g = grid();
  CellSet moved(100, 80);
  g.set({50, 40}, 0.25f);  // exactly on node (5, 4): weight 1 there, 0 on the others
  EXPECT_EQ(g.at({50, 40}), 0.0f) << "nothing is told before takeMoved";
  g.takeMoved(0.01, moved);
  const float node = float(0.25 / (1.0 + 4.0));
  EXPECT_FLOAT_EQ(g.at({50, 40}), node);
  EXPECT_FLOAT_EQ(g.at({55, 40}), 0.5f * node);         // halfway to the next node
  EXPECT_FLOAT_EQ(g.at({53, 46}), 0.7f * 0.4f * node);  // bilinear
  EXPECT_EQ(g.at({60, 40}), 0.0f);                      // on the next node: exactly nothing
  EXPECT_EQ(g.at({49, 30}), 0.0f);
  // The cells the node reaches: (2 * 10 - 1)^2 around it.
  EXPECT_EQ(moved.size(), 19u * 19u);
  EXPECT_TRUE(moved.contains({41, 31}));
  EXPECT_TRUE(moved.contains({59, 49}));
  EXPECT_FALSE(moved.contains({40, 40}));
}

TEST(ResidualGrid, ADenseFieldIsShrunkByThePriorWeight) {
  ResidualGrid g = grid();
  CellSet moved(100, 80);
  for (int iy = 0; iy < 80; ++iy)
    for (int ix = 0; ix < 100; ++ix) g.set({ix, iy}, -0.1f);
  g.takeMoved(0.0, moved);
  // An interior node gathers a weight of 10 x 10 (bilinear weights over its support sum to
  // spacing^2), so it holds -0.1 * 100 / (100 + 4) and so does every cell between such nodes.
  const float expected = float(-0.1 * 100.0 / 104.0);
  EXPECT_NEAR(g.at({35, 45}), expected, 1e-6);
  EXPECT_NEAR(g.at({71, 22}), expected, 1e-6);
  EXPECT_EQ(moved.size(), 100u * 80u);
}

TEST(ResidualGrid, WithdrawnContributionsLeaveExactlyZero) {
  ResidualGrid g = grid();
  CellSet moved(100, 80);
  g.set({33, 17}, 0.3f);
  g.set({34, 17}, -0.1f);
  g.set({34, 17}, 0.2f);  // replaces, does not add
  g.takeMoved(0.01, moved);
  // Node (3, 2) sits on cell (30, 20); the cells' bilinear weights there are 0.7 * 0.7 and
  // 0.6 * 0.7.
  const double w1 = 0.7 * 0.7, w2 = 0.6 * 0.7;
  EXPECT_NEAR(g.at({30, 20}), (0.3 * w1 + 0.2 * w2) / (w1 + w2 + 4.0), 1e-6);
  g.set({33, 17}, kUnknown);
  g.set({34, 17}, kUnknown);
  moved.clear();
  g.takeMoved(0.01, moved);
  EXPECT_FALSE(moved.empty());
  for (int iy = 0; iy < 80; ++iy)
    for (int ix = 0; ix < 100; ++ix)
      ASSERT_TRUE(test::sameBits(g.at({ix, iy}), 0.0f)) << ix << "," << iy;
}

TEST(ResidualGrid, ChangesBelowEpsilonAreNotTold) {
  ResidualGrid g = grid();
  CellSet moved(100, 80);
  g.set({50, 40}, 0.5f);
  g.takeMoved(0.01, moved);
  const float told = g.at({50, 40});
  moved.clear();
  g.set({50, 40}, 0.52f);  // the node moves by 0.004
  g.takeMoved(0.01, moved);
  EXPECT_TRUE(moved.empty());
  EXPECT_EQ(g.at({50, 40}), told);
  g.set({50, 40}, 0.6f);  // 0.02 from what was told
  g.takeMoved(0.01, moved);
  EXPECT_FALSE(moved.empty());
  EXPECT_FLOAT_EQ(g.at({50, 40}), 0.6f / 5.0f);
}

}  // namespace
}  // namespace tp::perception
