#pragma once

#include <filesystem>
#include <string>

#include "plot_parts.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::hosts {

// The paper's Fig. 5 ("cost map construction"): soil cost and slope cost fuse into C_total.
// Three panels side by side, each with its own colour bar; in the fused panel obstacles are
// black and lethal cells (the cost model's lethal mask) are hatched.
struct FusionFigure {
  std::string soil_layer = layers::kCSoilUcb;
  std::string slope_layer = layers::kCSlope;
  std::string total_layer = layers::kCTotal;
  std::string lethal_layer = kLethalLayer;
  std::string formula;  // e.g. "C_total = 1.5·c_slope + 1·c_soil_ucb; lethal if ≥ C_high = 1"
  std::string note;     // one line under the panels: map, vehicle, soil source
};

PixelSize fusionFigureSize(int nx, int ny);

// A layer the map lacks (no cost term writes it) gets an empty panel that says so.
void writeFusionFigure(const TerrainMap& map, const FusionFigure& figure,
                       const std::filesystem::path& file);

}  // namespace tp::hosts
