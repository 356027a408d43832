#pragma once

#include <filesystem>
#include <string>

#include "plot_parts.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::hosts {

// Where the parts of a layer preview go. Every layer of one map gets the same layout, so the
// previews can be flipped through or stacked.
struct PreviewLayout {
  PixelSize image;   // the whole PNG
  PixelSize raster;  // the map, north up (rasterPixelSize: at most 1024 px a side)
  Box raster_box;
  Box side;    // colour bar or legend, right of the map
  Box footer;  // one line of notes under the map
};
PreviewLayout previewLayout(int nx, int ny);

// A float layer: the layer's name, the raster in viridis, a colour bar labelled with min, max,
// meaning and unit (layerInfo), unknown cells grey, obstacles (+inf) black.
void writeFloatPreview(const TerrainMap& map, const std::string& layer,
                       const std::filesystem::path& file);
// A label layer: each class in its own colour with a legend of the class names.
void writeLabelPreview(const TerrainMap& map, const std::string& layer,
                       const std::filesystem::path& file);

}  // namespace tp::hosts
