#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "tp/map/terrain_map.hpp"

namespace tp {

// How image pixels become occupancy, as in ROS map_server.
enum class OccupancyMode {
  trinary,  // occupied 1, free 0, anything between the thresholds unknown (NaN)
  scale,    // as trinary, but between the thresholds (p - free) / (occupied - free)
  raw,      // the pixel value v itself: v / 100 for v <= 100, unknown above
};

// The map_server YAML (docs/map-formats.md). Keys: image, resolution, origin [x, y, yaw]
// (required); negate (0), occupied_thresh (0.65), free_thresh (0.196), mode (trinary).
struct OccupancyMapInfo {
  std::filesystem::path yaml_file;
  std::filesystem::path image;       // resolved against the YAML file's directory
  double resolution = 0.05;          // [m]
  Eigen::Vector2d origin{0.0, 0.0};  // world (x, y) [m] of the image's lower-left corner
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  OccupancyMode mode = OccupancyMode::trinary;
};

// Throws InputError listing every problem at file:line:column; a non-zero yaw is refused
// (rotated maps are not supported).
OccupancyMapInfo readOccupancyMapInfo(const std::filesystem::path& yaml_file);

// Reads the YAML and its 8-bit image (PGM P5, PNG, ...; grey, grey+alpha, RGB or RGBA, colour
// channels averaged). With p = (255 - v) / 255, or v / 255 when negate: occupied if
// p > occupied_thresh (1.0), free if p < free_thresh (0.0), else unknown (NaN). Image row 0 is
// north. The map has one float layer named `layer`. Throws InputError naming the file.
TerrainMap readOccupancyMap(const std::filesystem::path& yaml_file,
                            const std::string& layer = layers::kOccupancy);

// Writes `layer` (1 occupied, 0 free, NaN unknown) as a map_server YAML plus a PGM named
// `image_name` (default: the YAML's stem + ".pgm") beside it. Pixel = round(255 (1 - v)),
// unknown = 205, mode trinary with the thresholds 0.65 / 0.196, so map_server and
// readOccupancyMap read it back. Both files are written atomically, the image first.
void writeOccupancyMap(const TerrainMap& map, const std::string& layer,
                       const std::filesystem::path& yaml_file, const std::string& image_name = "");

}  // namespace tp
