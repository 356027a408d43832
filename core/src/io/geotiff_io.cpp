#include "tp/io/geotiff_io.hpp"

#include <cmath>
#include <limits>

#include "gdal_support.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/atomic_file.hpp"
#include "tp/io/crs.hpp"
#include "tp/io/map_source.hpp"

namespace tp {
namespace fs = std::filesystem;

namespace {

void checkOptions(const DemReadOptions& o, const fs::path& file) {
  if (!std::isfinite(o.z_scale) || o.z_scale == 0.0)
    throw InputError(file.string() + ": z_scale must be finite and non-zero, got " +
                     std::to_string(o.z_scale));
  if (!std::isfinite(o.resolution) || o.resolution < 0.0)
    throw InputError(file.string() + ": resolution must be >= 0 m (0 = native), got " +
                     std::to_string(o.resolution));
  if (o.layer.empty()) throw InputError(file.string() + ": empty layer name");
}

// The grid at the requested cell size: same lower-left corner, whole cells inside the file.
GridGeometry resampledGrid(const GridGeometry& native, double resolution, const fs::path& file) {
  const Eigen::Vector2d extent = native.size();
  // The epsilon keeps 30 m / 10 m = 2.9999999 from losing a whole row.
  const double fx = std::floor(extent.x() / resolution + 1e-9);
  const double fy = std::floor(extent.y() / resolution + 1e-9);
  // Checked in double: a tiny resolution over a large raster must not overflow an int.
  if (fx * fy > double(kMaxMapCells))
    throw InputError(file.string() + ": resolution_m " + std::to_string(resolution) +
                     " m over the raster's " + std::to_string(extent.x()) + " x " +
                     std::to_string(extent.y()) + " m gives " + std::to_string(fx) + " x " +
                     std::to_string(fy) + " cells; allowed [1, " + std::to_string(kMaxMapCells) +
                     "] cells");
  const int nx = int(fx), ny = int(fy);
  if (nx < 1 || ny < 1)
    throw InputError(file.string() + ": requested resolution " + std::to_string(resolution) +
                     " m is larger than the raster (" + std::to_string(extent.x()) + " x " +
                     std::to_string(extent.y()) + " m)");
  return GridGeometry(native.origin(), resolution, nx, ny);
}

bool sameResolution(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

// Nodata as declared, also after the Float32 -> double widening that GDAL's metadata string
// (e.g. -3.4028234663852886e+38) does not round-trip through exactly.
void maskNoData(std::vector<double>& values, std::optional<double> nodata, bool float32) {
  if (!nodata || std::isnan(*nodata)) return;  // NaN already is NaN
  const double nd = *nodata;
  const float ndf = float(nd);
  for (double& v : values)
    if (v == nd || (float32 && float(v) == ndf)) v = gdal::kNoData;
}

// A GDAL sidecar (.aux.xml) written next to the temporary must follow it or go with it.
void moveSidecar(const fs::path& temp, const fs::path& target) {
  const fs::path aux = temp.string() + ".aux.xml";
  std::error_code ec;
  if (fs::exists(aux, ec)) fs::rename(aux, target.string() + ".aux.xml", ec);
}

void removeSidecar(const fs::path& temp) {
  std::error_code ec;
  fs::remove(temp.string() + ".aux.xml", ec);
}

}  // namespace

TerrainMap readDemRaster(const fs::path& file, const DemReadOptions& options) {
  checkOptions(options, file);
  gdal::QuietErrors quiet;
  gdal::DatasetPtr ds = gdal::openRaster(file);
  if (ds->GetRasterCount() != 1)
    throw InputError(file.string() + ": has " + std::to_string(ds->GetRasterCount()) +
                     " bands; a DEM has exactly one");
  const std::optional<gdal::GeoTransform> gt = gdal::geoTransformOf(*ds);
  if (!gt)
    throw InputError(file.string() +
                     ": has no georeference (geotransform); a DEM needs one for its cell size");
  const GridGeometry native = gdal::gridOf(*gt, ds->GetRasterXSize(), ds->GetRasterYSize(), file);
  std::string crs = gdal::crsWktOf(*ds);
  if (isGeographicCrs(crs))
    throw InputError(file.string() +
                     ": CRS is geographic (degrees); reproject it to a metric CRS first "
                     "(e.g. gdalwarp -t_srs EPSG:326xx)");

  GDALRasterBand& band = *ds->GetRasterBand(1);
  const std::optional<double> nodata = gdal::noDataOf(band);
  const bool resample =
      options.resolution > 0.0 && !sameResolution(options.resolution, native.resolution());
  const GridGeometry grid = resample ? resampledGrid(native, options.resolution, file) : native;

  std::vector<double> values;
  if (resample) {
    values = gdal::warpBand(*ds, 1, *gt, nodata, grid, options.resampling, file);
  } else {
    values = gdal::readBand(band, file);
    maskNoData(values, nodata, band.GetRasterDataType() == GDT_Float32);
  }

  // Band scale/offset first (they define the stored units), then the caller's z_scale.
  int has_scale = 0, has_offset = 0;
  const double scale = band.GetScale(&has_scale), offset = band.GetOffset(&has_offset);
  const double a = (has_scale ? scale : 1.0) * options.z_scale;
  const double b = (has_offset ? offset : 0.0) * options.z_scale;
  for (double& v : values) v = v * a + b;  // NaN stays NaN

  TerrainMap map(grid);
  map.setCrsWkt(std::move(crs));
  FloatLayer& layer = map.addFloatLayer(options.layer);
  gdal::flipRowsInto(values, grid.nx(), grid.ny(), layer.data().data());
  return map;
}

void writeGeoTiff(const TerrainMap& map, const std::string& layer_name, const fs::path& file) {
  const FloatLayer& layer = map.floatLayer(layer_name);
  const GridGeometry& g = map.geometry();
  gdal::QuietErrors quiet;
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) throw std::logic_error("GDAL has no GTiff driver");

  AtomicOutput out(file);
  const std::string where = file.string() + ": ";
  try {
    const char* const creation[] = {"COMPRESS=DEFLATE", "PREDICTOR=3", "TILED=YES",
                                    "BIGTIFF=IF_SAFER", nullptr};
    gdal::DatasetPtr ds(driver->Create(out.tempPath().c_str(), g.nx(), g.ny(), 1, GDT_Float32,
                                       const_cast<char**>(creation)));
    if (!ds) throw InputError(where + "cannot create GeoTIFF: " + gdal::lastError());
    gdal::GeoTransform gt = gdal::geoTransformOf(g);
    if (ds->SetGeoTransform(gt.data()) != CE_None ||
        (!map.crsWkt().empty() && ds->SetProjection(map.crsWkt().c_str()) != CE_None))
      throw InputError(where + "cannot set georeference: " + gdal::lastError());
    GDALRasterBand& band = *ds->GetRasterBand(1);
    band.SetNoDataValue(gdal::kNoData);
    band.SetDescription(layer_name.c_str());

    std::vector<float> rows(g.cellCount());
    for (int iy = 0; iy < g.ny(); ++iy)  // ours: south first; GeoTIFF: north first
      std::copy_n(layer.row(g.ny() - 1 - iy), g.nx(), rows.data() + std::size_t(iy) * g.nx());
    if (band.RasterIO(GF_Write, 0, 0, g.nx(), g.ny(), rows.data(), g.nx(), g.ny(), GDT_Float32, 0,
                      0, nullptr) != CE_None)
      throw InputError(where + "cannot write pixels: " + gdal::lastError());

    CPLErrorReset();
    ds.reset();  // closing flushes; a full disk is reported here
    if (CPLGetLastErrorType() == CE_Failure)
      throw InputError(where + "cannot write GeoTIFF: " + gdal::lastError());
  } catch (...) {
    removeSidecar(out.tempPath());
    throw;
  }
  moveSidecar(out.tempPath(), file);
  out.commit();
}

}  // namespace tp
