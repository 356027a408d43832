#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "tp/map/terrain_map.hpp"

namespace tp {

// A procedural world (SPEC §6): octave-summed Perlin elevation, soil patches segmented from a
// second Perlin field, round obstacles. Bit-for-bit the same map for the same parameters on
// every platform we build on (libnoise and std::mt19937_64 are both fully specified; no
// std::*_distribution is used).
struct SyntheticTerrainParams {
  int cells_x = 1024;
  int cells_y = 1024;
  double resolution_m = 0.1;
  Eigen::Vector2d origin{0.0, 0.0};  // world (x, y) of the lower-left corner [m]
  std::uint64_t seed = 1;

  // Elevation = amplitude_m * Perlin(world x, y), features of about wavelength_m; each of the
  // `octaves` halves the wavelength and scales the amplitude by `persistence`.
  int octaves = 6;
  double persistence = 0.5;
  double wavelength_m = 25.0;
  double amplitude_m = 2.0;

  // Soil: the cells are ranked by a second Perlin field (features of soil_wavelength_m) and cut
  // at quantiles, so that label i covers soil_fractions[i] of the map; labels are listed from
  // the lowest field values up. soil_correlation mixes the elevation field in: 0 independent,
  // 1 the soil follows elevation (the first label in the valleys), -1 the reverse.
  std::vector<std::string> soil_labels{"pavement", "gravel", "wood_chips", "loam", "grass", "sand"};
  std::vector<double> soil_fractions{0.1, 0.15, 0.1, 0.25, 0.25, 0.15};
  double soil_wavelength_m = 15.0;
  double soil_correlation = 0.0;

  // Obstacles: discs (posts, boulders) of radius uniform in [min, max] at uniform positions,
  // added until `obstacle_density` of the cells are occupied.
  double obstacle_density = 0.03;
  double obstacle_radius_min_m = 0.1;
  double obstacle_radius_max_m = 0.5;
};

// Throws InputError naming the first bad parameter with its allowed range.
void validateSyntheticTerrainParams(const SyntheticTerrainParams& p);

// Layers: `elevation` (float, m), `soil_label` (labels, legend = soil_labels), `occupancy`
// (1 obstacle, 0 free). The map has no CRS (a local metric frame).
TerrainMap generateSyntheticTerrain(const SyntheticTerrainParams& p);

}  // namespace tp
