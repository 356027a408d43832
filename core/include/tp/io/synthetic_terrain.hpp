#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "tp/map/terrain_map.hpp"

namespace tp {

namespace layers {
// Height of the obstacle above the ground [m], 0 where free (the synthetic world's truth).
inline constexpr const char* kObstacleHeight = "obstacle_height";
}  // namespace layers

// The kinds of obstacle the generator places. `disc` is the original model (a flat footprint
// with no height); the others are SPEC §6's posts, boulders and fences, and depressions
// (negative obstacles carved into the elevation).
enum class ObstacleKind { disc, post, boulder, fence, depression };

const char* toString(ObstacleKind kind);

// An inclusive range [min, max] that a size is drawn from uniformly.
struct SizeRange {
  double min = 0.0;
  double max = 0.0;
};

// One placed obstacle, as the generator drew it (before clipping to the map).
struct SyntheticObstacle {
  ObstacleKind kind = ObstacleKind::disc;
  Eigen::Vector2d center{0.0, 0.0};  // world (x, y) [m]; a fence's midpoint
  Eigen::Vector2d end_a{0.0, 0.0};   // a fence's two ends [m]; == center for the round kinds
  Eigen::Vector2d end_b{0.0, 0.0};
  double radius_m = 0.0;  // round kinds: radius; fence: half its thickness
  // Top above the ground [m] (a boulder's peak); a depression's bottom below the surrounding
  // ground as a negative number; NaN for a disc, which has no height.
  double height_m = 0.0;
  std::size_t cells = 0;  // map cells this obstacle occupied that no earlier one had
};

// A procedural world (SPEC §6): octave-summed Perlin elevation, soil patches segmented from a
// second Perlin field, obstacles. Bit-for-bit the same map for the same parameters on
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

  // Obstacles are added until `obstacle_density` of the cells are occupied.
  double obstacle_density = 0.03;
  // Shares of the obstacle cells taken by {post, boulder, fence, depression}, summing to 1.
  // Empty (the default) keeps the original model bit for bit: discs of radius uniform in
  // [obstacle_radius_min_m, obstacle_radius_max_m] and no `obstacle_height` layer.
  std::vector<double> obstacle_mix;
  double obstacle_radius_min_m = 0.1;
  double obstacle_radius_max_m = 0.5;

  // Sizes of the kinds in obstacle_mix, each drawn uniformly from its range [m]. Each kind
  // fills its share with cells no earlier obstacle took (pits first, then fences, boulders,
  // posts), from a random stream of its own.
  SizeRange post_radius_m{0.05, 0.15};  // thin cylinders
  SizeRange post_height_m{1.0, 1.5};
  SizeRange boulder_radius_m{0.2, 0.6};  // domes h * sqrt(1 - (d / r)^2)
  SizeRange boulder_height_m{0.3, 0.8};
  SizeRange fence_length_m{3.0, 15.0};  // straight segments, orientation uniform in [0, pi)
  double fence_thickness_m = 0.1;
  double fence_height_m = 1.2;
  SizeRange depression_radius_m{0.5, 1.5};  // round pits with a flat bottom and steep walls
  SizeRange depression_depth_m{0.3, 0.8};
};

// Throws InputError naming the first bad parameter with its allowed range.
void validateSyntheticTerrainParams(const SyntheticTerrainParams& p);

// Layers: `elevation` (float, m; depressions carved in), `soil_label` (labels, legend =
// soil_labels), `occupancy` (1 obstacle, 0 free; depressions are obstacles too) and, when
// obstacle_mix is given, `obstacle_height` (float, m above the ground; 0 where free and in
// depressions), so that the surface a sensor sees is elevation + obstacle_height. Where
// obstacles overlap, the highest top and the deepest pit win. The map has no CRS.
TerrainMap generateSyntheticTerrain(const SyntheticTerrainParams& p);
// The same map, and every placed obstacle in placement order in `obstacles` (replaced).
TerrainMap generateSyntheticTerrain(const SyntheticTerrainParams& p,
                                    std::vector<SyntheticObstacle>& obstacles);

}  // namespace tp
