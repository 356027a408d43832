// A DEM raster (GeoTIFF, ESRI ASCII grid, ...) through readDemRaster. The first byte picks
// the file name's extension (GDAL's drivers look at it) and whether the DEM is resampled; the
// rest is the file.
#include <cpl_conv.h>

#include <cstdint>

#include "fuzz_support.hpp"
#include "tp/io/geotiff_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // No .aux.xml sidecars beside the scratch file.
  CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".tif", ".asc", ".png", ".pgm"};
  const std::uint8_t mode = data[0];
  const auto file = tp::fuzz::scratchDir() / (std::string("dem") + kExtensions[mode & 3]);
  tp::fuzz::writeBytes(file, tp::fuzz::asText(data + 1, size - 1));
  tp::DemReadOptions options;
  if (mode & 4) options.resolution = (mode & 8) ? 0.7 : 5.0;
  if (mode & 16) options.resampling = tp::Resampling::nearest;
  tp::fuzz::expectOnlyInputError([&] { (void)tp::readDemRaster(file, options); });
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return 0;
}
