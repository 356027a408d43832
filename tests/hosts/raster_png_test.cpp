#include <gtest/gtest.h>

#include <cstdint>

#include "colormap.hpp"
#include "raster_png.hpp"
#include "synthetic_soil.hpp"

namespace tp::hosts {
namespace {

TEST(RasterPixelSize, BigMapsShrinkToFitSmallOnesGrowByWholeFactors) {
  EXPECT_EQ(rasterPixelSize(1024, 1024), (PixelSize{1024, 1024}));  // 1:1
  EXPECT_EQ(rasterPixelSize(1197, 643), (PixelSize{1024, 550}));
  EXPECT_EQ(rasterPixelSize(4096, 100), (PixelSize{1024, 25}));
  EXPECT_EQ(rasterPixelSize(300, 200), (PixelSize{300, 200}));
  EXPECT_EQ(rasterPixelSize(80, 60), (PixelSize{240, 180}));
  EXPECT_EQ(rasterPixelSize(1, 1), (PixelSize{256, 256}));
}

std::uint32_t pixel(cairo_surface_t* s, int x, int y) {
  cairo_surface_flush(s);
  const auto* row =
      cairo_image_surface_get_data(s) + std::size_t(y) * cairo_image_surface_get_stride(s);
  return reinterpret_cast<const std::uint32_t*>(row)[x];
}

TEST(RenderFloatRaster, NorthIsUpUnknownGreyObstacleBlack) {
  FloatLayer layer(2, 2, 0.0f);
  layer(0, 1) = 1.0f;      // north-west cell: the top-left pixel, brightest
  layer(1, 1) = kUnknown;  // north-east
  layer(1, 0) = INFINITY;  // south-east
  SurfacePtr s = renderFloatRaster(layer, {2, 2}, finiteRange(layer));
  EXPECT_EQ(pixel(s.get(), 0, 0), 0xfffde725u);  // viridis(1)
  EXPECT_EQ(pixel(s.get(), 0, 1), 0xff440154u);  // viridis(0)
  EXPECT_EQ(pixel(s.get(), 1, 0), 0xff9e9e9eu);  // unknown
  EXPECT_EQ(pixel(s.get(), 1, 1), 0xff000000u);  // obstacle
}

TEST(FiniteRange, IgnoresUnknownAndInfiniteCells) {
  FloatLayer layer(3, 1, 2.0f);
  layer(0, 0) = kUnknown;
  layer(1, 0) = INFINITY;
  EXPECT_EQ(finiteRange(layer).lo, 2.0);
  EXPECT_EQ(finiteRange(layer).hi, 2.0);
  EXPECT_EQ(finiteRange(FloatLayer(2, 2, kUnknown)).hi, 1.0);
}

TEST(OverlaySyntheticSoil, CoversTheMapWithTheSixSoilsAndDependsOnlyOnTheSeed) {
  auto make = [](std::uint64_t seed) {
    TerrainMap map(GridGeometry({376000.0, 3788000.0}, 30.0, 300, 200));
    overlaySyntheticSoil(map, seed);
    return map.labelLayer(layers::kSoilLabel);
  };
  const LabelLayer a = make(7), b = make(7), c = make(8);
  EXPECT_EQ(a.legend.size(), 6u);
  EXPECT_EQ(a.nx(), 300);
  EXPECT_EQ(std::count(a.data().begin(), a.data().end(), kUnknownLabel), 0);
  for (std::int32_t v = 0; v < 6; ++v)
    EXPECT_GT(std::count(a.data().begin(), a.data().end(), v), 0);
  EXPECT_EQ(a.data(), b.data());
  EXPECT_NE(a.data(), c.data());
}

}  // namespace
}  // namespace tp::hosts
