#include "gdal_support.hpp"

#include <gdal_alg.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <limits>
#include <mutex>

#include "tp/diagnostics.hpp"
#include "tp/io/map_source.hpp"

namespace tp::gdal {
namespace fs = std::filesystem;

namespace {

// Owns what GDALWarpOperation borrows, so that an exception cannot leak it.
struct WarpSetup {
  GDALWarpOptions* options = GDALCreateWarpOptions();
  ~WarpSetup() {
    if (options->pTransformerArg) GDALDestroyGenImgProjTransformer(options->pTransformerArg);
    GDALDestroyWarpOptions(options);
  }
};

double* oneDouble(double v) {
  auto* p = static_cast<double*>(CPLMalloc(sizeof(double)));
  *p = v;
  return p;
}

int* oneInt(int v) {
  auto* p = static_cast<int*>(CPLMalloc(sizeof(int)));
  *p = v;
  return p;
}

}  // namespace

QuietErrors::QuietErrors() {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
}

QuietErrors::~QuietErrors() { CPLPopErrorHandler(); }

std::string lastError(const std::string& fallback) {
  const char* msg = CPLGetLastErrorMsg();
  return (msg && *msg) ? std::string(msg) : fallback;
}

DatasetPtr openRaster(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(file.string() + ": no such file");
  if (fs::is_directory(file, ec)) throw InputError(file.string() + ": is a directory");
  CPLErrorReset();
  DatasetPtr ds(
      GDALDataset::Open(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
  if (!ds) throw InputError(file.string() + ": cannot read raster: " + lastError());
  if (ds->GetRasterCount() < 1) throw InputError(file.string() + ": raster has no band");
  // Refused from the header, before a pixel is read: a bogus size must not become bad_alloc.
  if (std::int64_t(ds->GetRasterXSize()) * ds->GetRasterYSize() > kMaxMapCells)
    throw InputError(file.string() + ": raster too large (" + std::to_string(ds->GetRasterXSize()) +
                     " x " + std::to_string(ds->GetRasterYSize()) + " pixels); allowed [1, " +
                     std::to_string(kMaxMapCells) + "] cells");
  return ds;
}

DatasetPtr memoryDataset(const GridGeometry& geometry, int bands, GDALDataType type) {
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  if (!mem) throw std::logic_error("GDAL has no MEM driver");
  DatasetPtr ds(mem->Create("", geometry.nx(), geometry.ny(), bands, type, nullptr));
  if (!ds) throw InputError("cannot allocate an in-memory raster: " + lastError());
  GeoTransform gt = geoTransformOf(geometry);
  ds->SetGeoTransform(gt.data());
  for (int b = 1; b <= bands; ++b) {
    ds->GetRasterBand(b)->SetNoDataValue(kNoData);
    ds->GetRasterBand(b)->Fill(kNoData);
  }
  return ds;
}

std::optional<GeoTransform> geoTransformOf(GDALDataset& ds) {
  GeoTransform gt{};
  if (ds.GetGeoTransform(gt.data()) != CE_None) return std::nullopt;
  return gt;
}

GeoTransform geoTransformOf(const GridGeometry& g) {
  const double top = g.origin().y() + g.ny() * g.resolution();
  return {g.origin().x(), g.resolution(), 0.0, top, 0.0, -g.resolution()};
}

GridGeometry gridOf(const GeoTransform& gt, int width, int height, const fs::path& file) {
  const std::string where = file.string() + ": ";
  if (gt[2] != 0.0 || gt[4] != 0.0)
    throw InputError(where + "rotated or sheared geotransform (rotation terms " +
                     std::to_string(gt[2]) + ", " + std::to_string(gt[4]) +
                     "); only north-up rasters are supported, warp it first (gdalwarp)");
  if (gt[1] <= 0.0 || gt[5] >= 0.0)
    throw InputError(where + "pixel size (" + std::to_string(gt[1]) + ", " + std::to_string(gt[5]) +
                     ") is not north-up (needs width > 0 and height < 0)");
  // Square to 0.1 %: what rounding in a writer can explain; anything more is a different grid.
  if (std::abs(gt[1] + gt[5]) > 1e-3 * gt[1])
    throw InputError(where + "non-square pixels (" + std::to_string(gt[1]) + " x " +
                     std::to_string(-gt[5]) + "); resample to square cells first");
  const double bottom = gt[3] + height * gt[5];
  try {
    return GridGeometry({gt[0], bottom}, gt[1], width, height);
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  }
}

std::string crsWktOf(GDALDataset& ds) {
  const OGRSpatialReference* srs = ds.GetSpatialRef();
  if (!srs || srs->IsEmpty()) return "";
  char* wkt = nullptr;
  const char* const options[] = {"FORMAT=WKT2_2019", nullptr};
  if (srs->exportToWkt(&wkt, options) != OGRERR_NONE) {
    CPLFree(wkt);
    return "";
  }
  std::string out = wkt ? wkt : "";
  CPLFree(wkt);
  return out;
}

std::optional<double> noDataOf(GDALRasterBand& band) {
  int has = 0;
  const double v = band.GetNoDataValue(&has);
  if (!has) return std::nullopt;
  return v;
}

std::vector<double> readBand(GDALRasterBand& band, const fs::path& file) {
  const int w = band.GetXSize(), h = band.GetYSize();
  std::vector<double> data(std::size_t(w) * h);
  CPLErrorReset();
  if (band.RasterIO(GF_Read, 0, 0, w, h, data.data(), w, h, GDT_Float64, 0, 0, nullptr) != CE_None)
    throw InputError(file.string() + ": cannot read pixels: " + lastError());
  return data;
}

GDALResampleAlg toGdal(Resampling how) {
  switch (how) {
    case Resampling::nearest:
      return GRA_NearestNeighbour;
    case Resampling::bilinear:
      return GRA_Bilinear;
    case Resampling::cubic:
      return GRA_Cubic;
    case Resampling::average:
      return GRA_Average;
  }
  return GRA_NearestNeighbour;
}

std::vector<double> warpBand(GDALDataset& src, int band, const GeoTransform& src_gt,
                             std::optional<double> src_nodata, const GridGeometry& dst,
                             Resampling how, const fs::path& file) {
  DatasetPtr out = memoryDataset(dst, 1, GDT_Float64);
  GeoTransform dst_gt = geoTransformOf(dst);

  WarpSetup setup;
  GDALWarpOptions* wo = setup.options;
  wo->hSrcDS = GDALDataset::ToHandle(&src);
  wo->hDstDS = GDALDataset::ToHandle(out.get());
  wo->nBandCount = 1;
  wo->panSrcBands = oneInt(band);
  wo->panDstBands = oneInt(1);
  wo->eResampleAlg = toGdal(how);
  wo->eWorkingDataType = GDT_Float64;
  // Declaring the nodata value is what keeps it out of every weighted mean.
  if (src_nodata) wo->padfSrcNoDataReal = oneDouble(*src_nodata);
  wo->padfDstNoDataReal = oneDouble(kNoData);
  wo->papszWarpOptions = CSLSetNameValue(wo->papszWarpOptions, "INIT_DEST", "NO_DATA");
  // Both grids share one frame (no CRS given), so the transform is the two affine maps.
  wo->pTransformerArg =
      GDALCreateGenImgProjTransformer3(nullptr, src_gt.data(), nullptr, dst_gt.data());
  wo->pfnTransformer = GDALGenImgProjTransform;
  if (!wo->pTransformerArg)
    throw InputError(file.string() + ": cannot set up resampling: " + lastError());

  CPLErrorReset();
  GDALWarpOperation op;
  if (op.Initialize(wo) != CE_None || op.ChunkAndWarpImage(0, 0, dst.nx(), dst.ny()) != CE_None)
    throw InputError(file.string() + ": resampling failed: " + lastError());
  return readBand(*out->GetRasterBand(1), file);
}

}  // namespace tp::gdal
