#pragma once

#include "cairo_handles.hpp"
#include "tp/map/layer.hpp"

namespace tp::hosts {

// Size in pixels of a raster drawn into a PNG.
struct PixelSize {
  int width = 0;
  int height = 0;
  bool operator==(const PixelSize&) const = default;
};

// How big an nx x ny raster is drawn: rasters larger than `max_side` a side are subsampled to fit
// (aspect kept), rasters smaller than `min_side` are magnified by the largest whole factor that
// keeps them within it (so that a 64-cell map is not a thumbnail); otherwise one pixel per cell.
PixelSize rasterPixelSize(int nx, int ny, int max_side = 1024, int min_side = 256);

struct ValueRange {
  double lo = 0.0;
  double hi = 1.0;
};

// Min and max over the finite cells (NaN = unknown and inf = obstacle are drawn in their own
// colours); {0, 1} when no cell is finite.
ValueRange finiteRange(const FloatLayer& layer);

// Each pixel shows the cell under its centre (nearest neighbour): a preview must show values
// that exist in the map, and averaging would mix obstacles (inf) and unknown cells (NaN) into
// their neighbours. North is up. Values map linearly onto viridis over `range`.
SurfacePtr renderFloatRaster(const FloatLayer& layer, PixelSize size, ValueRange range);
// Soil classes in categoryColour(label), unknown in kUnknownColour.
SurfacePtr renderLabelRaster(const LabelLayer& layer, PixelSize size);
// An A8 mask, opaque where the layer is > 0.5 (a lethal mask), to hatch through.
SurfacePtr renderMask(const FloatLayer& layer, PixelSize size);

}  // namespace tp::hosts
