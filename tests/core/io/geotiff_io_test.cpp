#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "io_test_util.hpp"
#include "test_support.hpp"
#include "tp/io/crs.hpp"
#include "tp/io/geotiff_io.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using test::expectInputError;

fs::path demDir() {
  const fs::path data = test::sharedDataDir();
  return data.empty() ? fs::path{} : data / "dem";
}

#define REQUIRE_DEM_DATA()                       \
  if (demDir().empty() || !fs::exists(demDir())) \
  GTEST_SKIP() << "shared data not found (set TP_SHARED_DATA or check out ../shared/data)"

// Values with a pattern that shows any flip or shift, and a few unknown cells.
TerrainMap patternMap(const GridGeometry& g, const std::string& crs) {
  TerrainMap map(g);
  map.setCrsWkt(crs);
  FloatLayer& h = map.addFloatLayer(layers::kElevation);
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) h(ix, iy) = float(100.0 + ix + 1000.0 * iy + 0.25);
  h(1, 2) = kUnknown;
  h(0, g.ny() - 1) = kUnknown;
  return map;
}

bool sameFloats(const FloatLayer& a, const FloatLayer& b) {
  return a.nx() == b.nx() && a.ny() == b.ny() &&
         std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)) == 0;
}

// A GeoTIFF written with GDAL itself, for georeferences our writer never produces.
fs::path writeRawGeoTiff(const fs::path& file, const double gt[6]) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDataset* ds = driver->Create(file.c_str(), 4, 3, 1, GDT_Float32, nullptr);
  ds->SetGeoTransform(const_cast<double*>(gt));
  ds->GetRasterBand(1)->Fill(1.0);
  GDALClose(ds);
  return file;
}

TEST(GeoTiff, RoundTripKeepsGeoreferenceValuesAndCrs) {
  test::TempDir dir;
  // Binary fractions, so that origin y + ny * resolution is exact both ways.
  const GridGeometry g({376313.5, 3788627.75}, 0.5, 37, 23);
  const TerrainMap map = patternMap(g, crsWktFromUserInput("EPSG:32611"));
  writeGeoTiff(map, layers::kElevation, dir / "dem.tif");
  EXPECT_EQ(test::listDir(dir.path()), std::vector<std::string>{"dem.tif"});  // no temporaries

  const TerrainMap back = readDemRaster(dir / "dem.tif");
  EXPECT_EQ(back.geometry(), g);
  EXPECT_TRUE(sameFloats(back.floatLayer(layers::kElevation), map.floatLayer(layers::kElevation)));
  EXPECT_TRUE(sameCrs(back.crsWkt(), map.crsWkt()));
  EXPECT_NE(back.crsWkt().find("UTM zone 11N"), std::string::npos);
  EXPECT_FALSE(sameCrs(back.crsWkt(), crsWktFromUserInput("EPSG:32615")));
}

TEST(GeoTiff, FileRowZeroIsNorth) {
  test::TempDir dir;
  const GridGeometry g({10.0, 20.0}, 2.0, 5, 4);
  const TerrainMap map = patternMap(g, "");
  writeGeoTiff(map, layers::kElevation, dir / "dem.tif");

  GDALAllRegister();
  GDALDataset* ds = GDALDataset::Open((dir / "dem.tif").c_str(), GDAL_OF_RASTER);
  ASSERT_NE(ds, nullptr);
  double gt[6];
  ds->GetGeoTransform(gt);
  EXPECT_DOUBLE_EQ(gt[0], 10.0);
  EXPECT_DOUBLE_EQ(gt[3], 28.0);  // the top edge: 20 + 4 * 2
  float top_left = 0, bottom_left = 0;
  ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, 1, 0, 1, 1, &top_left, 1, 1, GDT_Float32, 0, 0),
            CE_None);
  ASSERT_EQ(
      ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 3, 1, 1, &bottom_left, 1, 1, GDT_Float32, 0, 0),
      CE_None);
  GDALClose(ds);
  EXPECT_EQ(top_left, map.floatLayer(layers::kElevation)(1, 3));
  EXPECT_EQ(bottom_left, map.floatLayer(layers::kElevation)(0, 0));
}

TEST(GeoTiff, ReadsBigTujunga) {
  REQUIRE_DEM_DATA();
  const TerrainMap map = readDemRaster(demDir() / "bigtujunga.tif");
  const GridGeometry& g = map.geometry();
  EXPECT_EQ(g.nx(), 1197);
  EXPECT_EQ(g.ny(), 643);
  EXPECT_DOUBLE_EQ(g.resolution(), 30.0);
  EXPECT_DOUBLE_EQ(g.origin().x(), 376313.655454263498541);
  EXPECT_NEAR(g.origin().y(), 3807917.827628375496715 - 643 * 30.0, 1e-6);
  EXPECT_NE(map.crsWkt().find("UTM zone 11N"), std::string::npos);
  const auto& h = map.floatLayer(layers::kElevation).data();
  EXPECT_EQ(std::count_if(h.begin(), h.end(), [](float v) { return std::isnan(v); }), 0);
  const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
  EXPECT_GT(*lo, 200.0f);  // San Gabriel Mountains: hundreds to ~2300 m
  EXPECT_LT(*hi, 2500.0f);
  EXPECT_GT(*hi - *lo, 1000.0f);
}

TEST(GeoTiff, IowaNoDataBecomesNanAndZScaleGivesMetres) {
  REQUIRE_DEM_DATA();
  DemReadOptions o;
  o.z_scale = 0.01;  // the file is in centimetres
  const TerrainMap map = readDemRaster(demDir() / "small_dem_3m_merged.tif", o);
  EXPECT_EQ(map.geometry().nx(), 574);
  EXPECT_EQ(map.geometry().ny(), 245);
  const auto& h = map.floatLayer(layers::kElevation).data();
  std::size_t unknown = 0;
  float lo = INFINITY, hi = -INFINITY;
  for (float v : h) {
    if (std::isnan(v)) {
      ++unknown;
      continue;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_NEAR(double(unknown) / double(h.size()), 0.37, 0.02);
  EXPECT_GE(lo, 293.0f);
  EXPECT_LE(hi, 310.0f);
}

TEST(GeoTiff, ResamplingNeverBlendsNoDataIntoValues) {
  REQUIRE_DEM_DATA();
  const fs::path file = demDir() / "small_dem_3m_merged.tif";
  DemReadOptions o;
  o.z_scale = 0.01;
  const TerrainMap native_map = readDemRaster(file, o);
  const auto& native = native_map.floatLayer(layers::kElevation).data();
  float lo = INFINITY, hi = -INFINITY;
  for (float v : native)
    if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);

  for (Resampling how : {Resampling::bilinear, Resampling::average, Resampling::nearest}) {
    for (double res : {7.0, 2.0}) {
      SCOPED_TRACE(std::string(toString(how)) + " at " + std::to_string(res) + " m");
      o.resolution = res;
      o.resampling = how;
      const TerrainMap map = readDemRaster(file, o);
      EXPECT_DOUBLE_EQ(map.geometry().resolution(), res);
      EXPECT_EQ(map.geometry().nx(), int(574 * 3.0 / res));
      std::size_t known = 0, outside = 0;
      for (float v : map.floatLayer(layers::kElevation).data()) {
        if (std::isnan(v)) continue;
        ++known;
        if (v < lo - 1e-3f || v > hi + 1e-3f) ++outside;
      }
      EXPECT_EQ(outside, 0u);
      EXPECT_NEAR(double(known) / double(map.geometry().cellCount()), 0.63, 0.05);
    }
  }
}

TEST(GeoTiff, ReadsEsriAsciiGrid) {
  REQUIRE_DEM_DATA();
  const TerrainMap map = readDemRaster(demDir() / "west_bijou_gully.asc");
  const GridGeometry& g = map.geometry();
  EXPECT_EQ(g.nx(), 43);
  EXPECT_EQ(g.ny(), 89);
  EXPECT_DOUBLE_EQ(g.resolution(), 3.0);
  EXPECT_DOUBLE_EQ(g.origin().x(), 559705.0);   // xllcorner
  EXPECT_DOUBLE_EQ(g.origin().y(), 4380220.0);  // yllcorner
  const auto& h = map.floatLayer(layers::kElevation).data();
  const auto known = std::count_if(h.begin(), h.end(), [](float v) { return !std::isnan(v); });
  EXPECT_GT(known, 1000);
  EXPECT_LT(std::size_t(known), h.size());  // the nodata=0 border is unknown
  const auto stray = std::count_if(h.begin(), h.end(), [](float v) { return v < 1000.0f; });
  EXPECT_EQ(stray, 0);  // Colorado plains, 1000+ m: no nodata zero slipped through
}

TEST(GeoTiff, MissingAndCorruptFilesNameTheFile) {
  test::TempDir dir;
  expectInputError([&] { readDemRaster(dir / "nope.tif"); }, {"nope.tif", "no such file"});
  const fs::path junk = dir.write("junk.tif", "this is not a TIFF at all\n");
  expectInputError([&] { readDemRaster(junk); }, {"junk.tif"});
  const fs::path text_grid = dir.write("broken.asc", "ncols 3\nnrows 2\nxllcorner 0\n");
  expectInputError([&] { readDemRaster(text_grid); }, {"broken.asc"});
}

TEST(GeoTiff, TruncatedGeoTiffIsAnInputError) {
  test::TempDir dir;
  const GridGeometry g({0.0, 0.0}, 1.0, 300, 300);
  TerrainMap map(g);
  FloatLayer& h = map.addFloatLayer(layers::kElevation);
  for (std::size_t i = 0; i < h.data().size(); ++i) h.data()[i] = float(std::sin(i * 0.37) * 50);
  writeGeoTiff(map, layers::kElevation, dir / "full.tif");
  const std::string bytes = test::readBytes(dir / "full.tif");
  test::writeBytes(dir / "cut.tif", bytes.substr(0, bytes.size() / 2));
  expectInputError([&] { readDemRaster(dir / "cut.tif"); }, {"cut.tif"});
}

TEST(GeoTiff, RejectsRotatedAndNonSquareRasters) {
  test::TempDir dir;
  const double rotated[6] = {100.0, 1.0, 0.2, 200.0, 0.1, -1.0};
  expectInputError([&] { readDemRaster(writeRawGeoTiff(dir / "rot.tif", rotated)); },
                   {"rot.tif", "north-up"});
  const double oblong[6] = {100.0, 1.0, 0.0, 200.0, 0.0, -2.0};
  expectInputError([&] { readDemRaster(writeRawGeoTiff(dir / "oblong.tif", oblong)); },
                   {"oblong.tif", "non-square"});
}

TEST(GeoTiff, RejectsBadOptionsAndUnwritableTargets) {
  test::TempDir dir;
  const TerrainMap map = patternMap(GridGeometry({0.0, 0.0}, 1.0, 4, 5), "");
  writeGeoTiff(map, layers::kElevation, dir / "dem.tif");
  DemReadOptions o;
  o.resolution = 1e6;
  expectInputError([&] { readDemRaster(dir / "dem.tif", o); }, {"dem.tif", "larger"});
  expectInputError([&] { writeGeoTiff(map, layers::kElevation, dir / "no" / "dir" / "x.tif"); },
                   {"x.tif"});
  expectInputError([&] { writeGeoTiff(map, "missing_layer", dir / "y.tif"); }, {"missing_layer"});
  EXPECT_EQ(test::listDir(dir.path()), std::vector<std::string>{"dem.tif"});
}

TEST(GeoTiff, ResampleNamesRoundTrip) {
  for (const std::string& name : resamplingNames())
    EXPECT_EQ(toString(parseResampling(name)), name);
  expectInputError([] { parseResampling("lanczos"); }, {"lanczos", "bilinear"});
}

}  // namespace
}  // namespace tp
