#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tp/map/grid_geometry.hpp"
#include "tp/map/layer.hpp"

namespace tp {

// What the integers of a soil-label raster mean (format in docs/map-formats.md):
//
//   labels: {0: pavement, 1: gravel, 3: sand}   # raster value -> class name (required)
//   nodata: 255           # optional: raster value meaning "unknown"
//   origin: [x, y]        # optional, only for rasters without georeference (e.g. a PNG):
//   resolution: 0.1       #   world (x, y) [m] of the lower-left corner and the cell size [m]
//
// Classes are numbered in the order they first appear under `labels`; two raster values may
// name the same class (`{0: gravel, 7: gravel}`).
struct LabelLegend {
  std::filesystem::path file;
  std::vector<std::string> names;                // class index -> name
  std::map<std::int64_t, std::int32_t> classes;  // raster value -> class index
  std::optional<std::int64_t> nodata;
  std::optional<Eigen::Vector2d> origin;
  std::optional<double> resolution;
};

// Throws InputError listing every problem at file:line:column.
LabelLegend readLabelLegend(const std::filesystem::path& file);

// Reads a single-band integer raster (GeoTIFF, PNG, PGM, ... anything GDAL reads), maps each
// value through the legend and resamples it (nearest) onto `target`. Without georeference in
// the file, the legend's origin/resolution place it; without those, it must have exactly the
// target's size. A value not in the legend throws InputError naming the value, its pixel
// (column, row; row 0 = top of the image) and the file. Cells of `target` outside the raster,
// and nodata pixels, are kUnknownLabel. When both the raster and `target_crs_wkt` name a CRS
// they must be the same (nothing is reprojected).
LabelLayer readLabelRaster(const std::filesystem::path& raster, const LabelLegend& legend,
                           const GridGeometry& target, const std::string& target_crs_wkt = "");

}  // namespace tp
