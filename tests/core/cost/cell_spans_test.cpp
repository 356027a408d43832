#include "tp/cost/cell_spans.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tp/geometry/arc_motion.hpp"

namespace tp {
namespace {

// 0.1 m cells from an origin that no binary fraction represents: world coordinates of cell
// corners carry rounding, as on a real DEM.
const GridGeometry kGrid({-20.3, -7.1}, 0.1, 400, 400);

std::vector<CellSpan> spansOf(const Pose2& start, double kappa, double length) {
  std::vector<double> cuts;
  std::vector<CellSpan> spans;
  const char type = kappa == 0.0 ? 'S' : kappa > 0.0 ? 'L' : 'R';
  cellSpans(start, {type, kappa, length}, kGrid, cuts, spans);
  return spans;
}

// The spans tile [0, |length|] in order, and neighbours lie in different cells.
void expectTiling(const std::vector<CellSpan>& spans, double length) {
  ASSERT_FALSE(spans.empty());
  EXPECT_EQ(spans.front().a, 0.0);
  EXPECT_EQ(spans.back().b, std::abs(length));
  for (std::size_t i = 0; i < spans.size(); ++i) {
    EXPECT_LT(spans[i].a, spans[i].b);
    if (i == 0) continue;
    EXPECT_EQ(spans[i].a, spans[i - 1].b);
    EXPECT_NE(spans[i].cell, spans[i - 1].cell);
  }
}

void expectSamePartition(const std::vector<CellSpan>& got, const std::vector<CellSpan>& want,
                         const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].cell, want[i].cell) << what << ", span " << i;
    EXPECT_NEAR(got[i].a, want[i].a, 1e-9) << what << ", span " << i;
    EXPECT_NEAR(got[i].b, want[i].b, 1e-9) << what << ", span " << i;
  }
}

// A lattice corner of the grid: origin + (200, 100) cells, in world coordinates with the
// rounding of the sum, nudged by `dx`, `dy` metres.
Pose2 corner(double yaw, double dx = 0.0, double dy = 0.0) {
  return {-20.3 + 200 * 0.1 + dx, -7.1 + 100 * 0.1 + dy, yaw};
}

TEST(CellSpans, AStraightPathAlongAGridLineIsInTheCellsAboveOrRightOfItWhateverTheRounding) {
  for (int axis = 0; axis < 4; ++axis) {
    const double yaw = axis * M_PI_2;
    const auto reference = spansOf(corner(yaw), 0.0, 2.0);
    expectTiling(reference, 2.0);
    // 2 m over 0.1 m cells: 20 spans, each in the row (or column) above (right of) the line.
    ASSERT_EQ(reference.size(), 20u) << "heading " << yaw;
    for (const CellSpan& s : reference) {
      if (axis % 2 == 0)
        EXPECT_EQ(s.cell.iy, 100) << "heading " << yaw;
      else
        EXPECT_EQ(s.cell.ix, 200) << "heading " << yaw;
    }
    for (double e : {-3e-13, -1e-14, 1e-14, 3e-13}) {
      expectSamePartition(spansOf(corner(yaw, e, e), 0.0, 2.0), reference, "nudged start");
      expectSamePartition(spansOf(corner(yaw + e, 0, 0), 0.0, 2.0), reference, "nudged yaw");
    }
  }
}

TEST(CellSpans, AnArcLeavingACornerTangentToAGridLineHasTheSamePartitionWhateverTheRounding) {
  for (int axis = 0; axis < 4; ++axis)
    for (double kappa : {-1.0, -0.25, 0.25, 1.0}) {
      const double yaw = axis * M_PI_2;
      const auto reference = spansOf(corner(yaw), kappa, 1.5);
      expectTiling(reference, 1.5);
      for (double e : {-3e-13, 3e-13})
        for (double sign : {-1.0, 1.0})
          expectSamePartition(spansOf(corner(yaw, e, sign * e), kappa, 1.5), reference,
                              "nudged start");
      // Reversing along the same arc: the same cells, walked from the other end.
      const Pose2 end = advanceAlongArc(corner(yaw), kappa, 1.5);
      const auto back = spansOf(end, kappa, -1.5);
      ASSERT_EQ(back.size(), reference.size());
      for (std::size_t i = 0; i < back.size(); ++i)
        EXPECT_EQ(back[i].cell, reference[reference.size() - 1 - i].cell);
    }
}

TEST(CellSpans, EverySpanIsTheCellItsSamplesLieInOnGenericArcs) {
  // An independent reference: dense samples of the motion, each binned by floor().
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(5.0, 30.0), yaw(-M_PI, M_PI), k(-1.5, 1.5),
      len(0.05, 3.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Pose2 start{pos(rng) - 20.3, pos(rng) - 7.1, yaw(rng)};
    const double kappa = trial % 5 == 0 ? 0.0 : k(rng), length = len(rng);
    const auto spans = spansOf(start, kappa, length);
    expectTiling(spans, length);
    const ArcMotion arc(start, kappa);
    for (const CellSpan& s : spans)
      for (int i = 1; i < 20; ++i) {
        const double u = s.a + (s.b - s.a) * i / 20.0;
        // Samples closer than kGrazeLength to a span's ends may be in a neighbouring cell.
        if (u - s.a < kGrazeLength || s.b - u < kGrazeLength) continue;
        const Eigen::Vector2d d =
            (arc.at(u).position() - kGrid.origin()) * kGrid.inverseResolution();
        const CellIndex c{int(std::floor(d.x())), int(std::floor(d.y()))};
        ASSERT_EQ(c, s.cell) << "trial " << trial << " at s = " << u;
      }
  }
}

TEST(CellSpans, ShortAndZeroLengthSegments) {
  EXPECT_TRUE(spansOf(corner(0.3), 0.0, 0.0).empty());
  EXPECT_TRUE(spansOf(corner(0.3), 0.5, 1e-13).empty());
  // Shorter than a graze across a corner: one span, the cell of its midpoint.
  const auto one = spansOf(corner(M_PI / 4, -2e-6, -2e-6), 0.0, 6e-6);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].cell, (CellIndex{200, 100}));
  EXPECT_EQ(one[0].b, 6e-6);
}

TEST(CellSpans, APointOnAGridLineBelongsToTheCellAboveOrRightOfIt) {
  EXPECT_EQ(cellOnGrid(kGrid, corner(0).position()), (CellIndex{200, 100}));
  EXPECT_EQ(cellOnGrid(kGrid, corner(0, -1e-12, -1e-12).position()), (CellIndex{200, 100}));
  EXPECT_EQ(cellOnGrid(kGrid, corner(0, -1e-9, -1e-9).position()), (CellIndex{199, 99}));
  EXPECT_EQ(cellOnGrid(kGrid, corner(0, 0.05, 0.05).position()), (CellIndex{200, 100}));
}

}  // namespace
}  // namespace tp
