#include "synthetic_soil.hpp"

#include <algorithm>
#include <cmath>

#include "tp/io/raster_resample.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace tp::hosts {

void overlaySyntheticSoil(TerrainMap& map, std::uint64_t seed, int max_side) {
  const GridGeometry& g = map.geometry();
  const Eigen::Vector2d extent = g.size();
  SyntheticTerrainParams p;
  p.seed = seed;
  // Coarser than the map when the map is big: soil patches are smooth, and nearest-neighbour
  // resampling keeps their outlines.
  p.resolution_m = std::max(g.resolution(), extent.maxCoeff() / max_side);
  p.cells_x = std::max(1, int(std::ceil(extent.x() / p.resolution_m - 1e-9)));
  p.cells_y = std::max(1, int(std::ceil(extent.y() / p.resolution_m - 1e-9)));
  p.origin = g.origin();  // the field is a window onto one world at world coordinates
  p.soil_wavelength_m = extent.minCoeff() / 6.0;
  p.octaves = 3;  // the soil field uses at most 3; the synthetic elevation is thrown away
  p.obstacle_density = 0.0;
  const TerrainMap world = generateSyntheticTerrain(p);
  map.removeLayer(layers::kSoilLabel);
  map.addLabelLayer(layers::kSoilLabel) =
      resampleLabels(world.labelLayer(layers::kSoilLabel), world.geometry(), g);
  map.markDirty(layers::kSoilLabel, g.full());
}

}  // namespace tp::hosts
