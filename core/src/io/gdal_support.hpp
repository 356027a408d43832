#pragma once

// GDAL plumbing shared by the raster readers and writers. Private to tp_core: GDAL is linked
// privately, so no public header may include GDAL's.

#include <gdal_priv.h>
#include <gdalwarper.h>

#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tp/io/raster_resample.hpp"
#include "tp/map/grid_geometry.hpp"

namespace tp::gdal {

// What the rasters we write and read mark a cell without data with.
inline constexpr double kNoData = std::numeric_limits<double>::quiet_NaN();

// While alive, GDAL errors on this thread are recorded (for lastError()) but not printed: we
// report them ourselves, once, with the file name. Also registers GDAL's drivers on first use.
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
};

// GDAL's last error message on this thread, or `fallback` when it recorded none.
std::string lastError(const std::string& fallback = "unknown GDAL error");

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

// Opens a raster read-only. Throws InputError "FILE: reason".
DatasetPtr openRaster(const std::filesystem::path& file);

// An in-memory dataset covering `geometry` (north-up), every band filled with NaN.
DatasetPtr memoryDataset(const GridGeometry& geometry, int bands, GDALDataType type);

using GeoTransform = std::array<double, 6>;

// The file's geotransform, or nullopt when it has none (e.g. a plain PNG).
std::optional<GeoTransform> geoTransformOf(GDALDataset& ds);
GeoTransform geoTransformOf(const GridGeometry& geometry);

// The grid a north-up, square-pixel geotransform describes. Throws InputError naming `file`
// for a rotated or sheared transform, non-square pixels or a south-up image.
GridGeometry gridOf(const GeoTransform& gt, int width, int height,
                    const std::filesystem::path& file);

// The CRS of a dataset as WKT2 ("" when it has none).
std::string crsWktOf(GDALDataset& ds);

// A band's nodata value, if it declares one.
std::optional<double> noDataOf(GDALRasterBand& band);

// Band 1.. of the whole file as doubles, GDAL's row order (north first).
std::vector<double> readBand(GDALRasterBand& band, const std::filesystem::path& file);

// Warps band `band` of `src` (whose pixels lie on `src_gt`) onto `dst`; source cells equal to
// `src_nodata` (or NaN) never contribute. Result in GDAL row order, NaN where nothing maps.
std::vector<double> warpBand(GDALDataset& src, int band, const GeoTransform& src_gt,
                             std::optional<double> src_nodata, const GridGeometry& dst,
                             Resampling how, const std::filesystem::path& file);

GDALResampleAlg toGdal(Resampling how);

// Copies GDAL rows (north first) into a layer (south first) and back.
template <class T, class U>
void flipRowsInto(const std::vector<U>& north_first, int nx, int ny, T* south_first) {
  for (int iy = 0; iy < ny; ++iy) {
    const U* src = north_first.data() + std::size_t(ny - 1 - iy) * nx;
    T* dst = south_first + std::size_t(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) dst[ix] = static_cast<T>(src[ix]);
  }
}

}  // namespace tp::gdal
