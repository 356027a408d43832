#include <gtest/gtest.h>

#include <cmath>

#include "tp/diagnostics.hpp"
#include "tp/map/layer_view.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp {
namespace {

TEST(GridGeometry, CellCentresAndLookupAreInverse) {
  const GridGeometry g({-5.0, 10.0}, 0.5, 40, 20);
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const auto c = g.cellAt(g.cellCenter({ix, iy}));
      ASSERT_TRUE(c.has_value());
      EXPECT_EQ(*c, (CellIndex{ix, iy}));
    }
  EXPECT_DOUBLE_EQ(g.cellCenter({0, 0}).x(), -4.75);
  EXPECT_DOUBLE_EQ(g.cellCenter({0, 0}).y(), 10.25);
}

TEST(GridGeometry, OffMapPointsHaveNoCell) {
  const GridGeometry g({0.0, 0.0}, 1.0, 10, 10);
  EXPECT_FALSE(g.cellAt({-0.001, 5.0}));
  EXPECT_FALSE(g.cellAt({10.0, 5.0}));  // the upper edge belongs to no cell
  EXPECT_FALSE(g.cellAt({5.0, NAN}));
  EXPECT_TRUE(g.cellAt({9.999, 9.999}));
}

TEST(GridGeometry, RejectsBadSizes) {
  EXPECT_THROW(GridGeometry({0, 0}, 0.0, 10, 10), InputError);
  EXPECT_THROW(GridGeometry({0, 0}, 1.0, 0, 10), InputError);
  EXPECT_THROW(GridGeometry({NAN, 0}, 1.0, 10, 10), InputError);
}

TEST(TerrainMap, BilinearIsExactOnAPlane) {
  TerrainMap map(GridGeometry({2.0, 3.0}, 0.25, 50, 40));
  auto& h = map.addFloatLayer("elevation");
  for (int iy = 0; iy < 40; ++iy)
    for (int ix = 0; ix < 50; ++ix) {
      const auto c = map.geometry().cellCenter({ix, iy});
      h(ix, iy) = float(0.3 * c.x() - 0.2 * c.y() + 1.0);
    }
  // Between the first and last cell centres a plane is reproduced to float precision.
  for (double x = 2.2; x < 14.3; x += 0.37)
    for (double y = 3.2; y < 12.8; y += 0.41)
      EXPECT_NEAR(map.sampleBilinear("elevation", {x, y}), 0.3 * x - 0.2 * y + 1.0, 1e-5);
}

TEST(TerrainMap, UnknownStaysUnknown) {
  TerrainMap map(GridGeometry({0, 0}, 1.0, 4, 4));
  auto& h = map.addFloatLayer("elevation", 1.0f);
  h(1, 1) = kUnknown;
  EXPECT_TRUE(std::isnan(map.sampleBilinear("elevation", {1.9, 1.9})));
  EXPECT_DOUBLE_EQ(map.sampleBilinear("elevation", {3.5, 3.5}), 1.0);
  EXPECT_TRUE(std::isnan(map.sampleBilinear("elevation", {4.5, 1.0})));  // off the map
}

TEST(TerrainMap, MissingLayerNamesTheLayersThatExist) {
  TerrainMap map(GridGeometry({0, 0}, 1.0, 4, 4));
  map.addFloatLayer("elevation");
  map.addLabelLayer("soil_label");
  try {
    map.floatLayer("c_slope");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c_slope"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("elevation, soil_label"), std::string::npos);
  }
  EXPECT_THROW(map.addFloatLayer("soil_label"), InputError);
}

TEST(TerrainMap, DirtyRegionsAccumulateClippedAndClear) {
  TerrainMap map(GridGeometry({0, 0}, 1.0, 10, 10));
  map.markDirty("elevation", {2, 2, 4, 4});
  map.markDirty("elevation", {8, 7, 12, 9});
  // Two rectangles apart stay apart (RegionSet), each clipped to the map.
  ASSERT_EQ(map.dirty("elevation").regions().size(), 2u);
  EXPECT_EQ(map.dirty("elevation").regions()[0], (CellRegion{2, 2, 4, 4}));
  EXPECT_EQ(map.dirty("elevation").regions()[1], (CellRegion{8, 7, 10, 9}));
  EXPECT_EQ(map.dirty("elevation").bounds(), (CellRegion{2, 2, 10, 9}));
  EXPECT_TRUE(map.dirty("c_slope").empty());
  map.clearDirty("elevation");
  EXPECT_TRUE(map.dirty("elevation").empty());
}

TEST(LayerView, WritesThroughWithoutCopying) {
  TerrainMap map(GridGeometry({0, 0}, 1.0, 8, 8));
  auto& layer = map.addFloatLayer("c", 0.0f);
  LayerView<float> view(layer, {2, 3, 5, 6});
  EXPECT_EQ(view.width(), 3);
  view.forEach([](CellIndex, float& v) { v = 7.0f; });
  view(0, 0) = 9.0f;
  EXPECT_FLOAT_EQ(layer(2, 3), 9.0f);
  EXPECT_FLOAT_EQ(layer(4, 5), 7.0f);
  EXPECT_FLOAT_EQ(layer(5, 5), 0.0f);
  float sum = 0;
  for (float v : layer.data()) sum += v;
  EXPECT_FLOAT_EQ(sum, 8 * 7.0f + 9.0f);
}

TEST(CellRegion, UnionAndIntersection) {
  const CellRegion a{0, 0, 4, 4}, b{2, 2, 6, 6}, empty{};
  EXPECT_EQ(a.united(b), (CellRegion{0, 0, 6, 6}));
  EXPECT_EQ(a.intersected(b), (CellRegion{2, 2, 4, 4}));
  EXPECT_EQ(a.united(empty), a);
  EXPECT_TRUE(a.intersected({5, 5, 7, 7}).empty());
  EXPECT_EQ(a.grown(1), (CellRegion{-1, -1, 5, 5}));
}

}  // namespace
}  // namespace tp
