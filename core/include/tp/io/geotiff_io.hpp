#pragma once

#include <filesystem>
#include <string>

#include "tp/io/raster_resample.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp {

// Options for reading a digital elevation model.
struct DemReadOptions {
  std::string layer = layers::kElevation;  // name of the layer created
  double z_scale = 1.0;     // multiplies every value (e.g. 0.01 for a DEM in centimetres)
  double resolution = 0.0;  // requested cell size [m]; 0 keeps the file's own
  Resampling resampling = Resampling::bilinear;  // used only when resolution != native
};

// Reads band 1 of a single-band raster GDAL understands (GeoTIFF, ESRI ASCII grid .asc, ...)
// into a one-layer TerrainMap. The geotransform must be north-up with square pixels and the
// CRS must be metric (or absent); the file's rows (north first) are flipped into ours (south
// first). The nodata value, and NaN, become NaN; band scale/offset are applied, then z_scale.
// When resampling, the grid keeps the lower-left corner and shrinks to whole cells inside the
// file's extent. Throws InputError naming the file and the reason (GDAL's, when it has one).
TerrainMap readDemRaster(const std::filesystem::path& file, const DemReadOptions& options = {});

// Writes one float layer as a single-band Float32 GeoTIFF with the map's geotransform and CRS,
// nodata = NaN, band description = the layer name. Atomic: a failed write leaves no file and
// keeps any previous one. Throws InputError.
void writeGeoTiff(const TerrainMap& map, const std::string& layer,
                  const std::filesystem::path& file);

}  // namespace tp
