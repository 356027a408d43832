#include <gdal_priv.h>
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "test_support.hpp"
#include "tp/io/geotiff_io.hpp"
#include "tp/io/label_raster_io.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using test::expectInputError;

TEST(LabelLegend, NumbersClassesInOrderOfFirstAppearance) {
  test::TempDir dir;
  const fs::path file = dir.write("legend.yaml",
                                  "labels: {0: pavement, 1: gravel, 3: sand, 7: gravel}\n"
                                  "nodata: 255\n");
  const LabelLegend l = readLabelLegend(file);
  EXPECT_EQ(l.names, (std::vector<std::string>{"pavement", "gravel", "sand"}));
  EXPECT_EQ(l.classes.at(0), 0);
  EXPECT_EQ(l.classes.at(1), 1);
  EXPECT_EQ(l.classes.at(3), 2);
  EXPECT_EQ(l.classes.at(7), 1);
  EXPECT_EQ(l.nodata, 255);
  EXPECT_FALSE(l.origin);
}

TEST(LabelLegend, ErrorsPointAtFileLineColumn) {
  test::TempDir dir;
  const fs::path bad_key = dir.write("a.yaml", "labels:\n  0: sand\n  x: gravel\n");
  expectInputError([&] { readLabelLegend(bad_key); }, {"a.yaml:3:3", "'x'"});
  const fs::path unknown = dir.write("b.yaml", "labels: {0: sand}\ncolours: 3\n");
  expectInputError([&] { readLabelLegend(unknown); }, {"b.yaml:2:1", "colours"});
  const fs::path none = dir.write("c.yaml", "nodata: 3\n");
  expectInputError([&] { readLabelLegend(none); }, {"c.yaml", "labels"});
  const fs::path half = dir.write("d.yaml", "labels: {0: sand}\norigin: [0, 0]\n");
  expectInputError([&] { readLabelLegend(half); }, {"d.yaml", "resolution"});
  expectInputError([&] { readLabelLegend(dir / "missing.yaml"); }, {"missing.yaml"});
}

TEST(LabelRaster, PgmWithoutGeoreferenceMatchingTheMapIsRemappedAndFlipped) {
  test::TempDir dir;
  const LabelLegend legend =
      readLabelLegend(dir.write("legend.yaml", "labels: {3: sand, 0: pavement}\nnodata: 9\n"));
  // Image rows top first: the top row is our iy = 1.
  test::writeBytes(dir / "soil.pgm", test::pgm(3, 2, {0, 3, 3, 9, 0, 0}));
  const GridGeometry g({5.0, 6.0}, 0.5, 3, 2);
  const LabelLayer l = readLabelRaster(dir / "soil.pgm", legend, g);
  EXPECT_EQ(l.legend, (std::vector<std::string>{"sand", "pavement"}));
  EXPECT_EQ(l(0, 1), 1);
  EXPECT_EQ(l(1, 1), 0);
  EXPECT_EQ(l(2, 1), 0);
  EXPECT_EQ(l(0, 0), kUnknownLabel);  // nodata
  EXPECT_EQ(l(1, 0), 1);
}

TEST(LabelRaster, PngPlacedByTheLegendIsResampledNearest) {
  test::TempDir dir;
  // A 2 x 2 PNG of 1 m cells at (10, 20); the map has 0.5 m cells and reaches beyond it.
  GDALAllRegister();
  GDALDataset* mem =
      GetGDALDriverManager()->GetDriverByName("MEM")->Create("", 2, 2, 1, GDT_Byte, nullptr);
  unsigned char px[4] = {1, 2, 2, 1};  // top row first
  ASSERT_EQ(mem->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 2, 2, px, 2, 2, GDT_Byte, 0, 0),
            CE_None);
  GDALDataset* png = GetGDALDriverManager()->GetDriverByName("PNG")->CreateCopy(
      (dir / "soil.png").c_str(), mem, FALSE, nullptr, nullptr, nullptr);
  GDALClose(png);
  GDALClose(mem);
  const LabelLegend legend = readLabelLegend(
      dir.write("legend.yaml", "labels: {1: grass, 2: loam}\norigin: [10, 20]\nresolution: 1.0\n"));
  const GridGeometry g({10.0, 20.0}, 0.5, 5, 4);
  const LabelLayer l = readLabelRaster(dir / "soil.png", legend, g);
  for (int iy = 0; iy < 4; ++iy)
    for (int ix = 0; ix < 4; ++ix) {
      // Source cell (col, row from top) under this cell's centre.
      const int col = ix / 2, row = 1 - iy / 2;
      EXPECT_EQ(l(ix, iy), px[row * 2 + col] == 1 ? 0 : 1) << ix << "," << iy;
    }
  for (int iy = 0; iy < 4; ++iy) EXPECT_EQ(l(4, iy), kUnknownLabel);  // beyond the raster
}

// Class names for raster values (built with append: GCC 12 warns falsely on "c" + string).
std::string name(int value) { return std::string("c").append(std::to_string(value)); }

TEST(LabelRaster, GeoTiffLabelsKeepTheirGeoreference) {
  test::TempDir dir;
  TerrainMap src(GridGeometry({100.0, 200.0}, 2.0, 3, 3));
  FloatLayer& v = src.addFloatLayer("labels");
  for (int iy = 0; iy < 3; ++iy)
    for (int ix = 0; ix < 3; ++ix) v(ix, iy) = float(10 * iy + ix);  // 0..22
  writeGeoTiff(src, "labels", dir / "labels.tif");
  std::string yaml = "labels:\n";
  for (int v : {0, 1, 2, 10, 11, 12, 20, 21, 22})
    yaml += "  " + std::to_string(v) + ": " + name(v) + "\n";
  const LabelLegend legend = readLabelLegend(dir.write("legend.yaml", yaml));
  const GridGeometry target({101.0, 201.0}, 1.0, 4, 4);
  const LabelLayer l = readLabelRaster(dir / "labels.tif", legend, target);
  for (int iy = 0; iy < 4; ++iy)
    for (int ix = 0; ix < 4; ++ix) {
      const Eigen::Vector2d c = target.cellCenter({ix, iy});
      const int sx = int((c.x() - 100.0) / 2.0), sy = int((c.y() - 200.0) / 2.0);
      EXPECT_EQ(l.legend[l(ix, iy)], name(10 * sy + sx));
    }
}

TEST(LabelRaster, ValueMissingFromTheLegendNamesValuePixelAndFile) {
  test::TempDir dir;
  const LabelLegend legend = readLabelLegend(dir.write("legend.yaml", "labels: {0: sand}\n"));
  test::writeBytes(dir / "soil.pgm", test::pgm(3, 2, {0, 0, 0, 0, 0, 5}));
  expectInputError(
      [&] {
        readLabelRaster(dir / "soil.pgm", legend, GridGeometry({0, 0}, 1.0, 3, 2));
      },
      {"soil.pgm", "value 5", "pixel (2, 1)", "legend.yaml"});
}

TEST(LabelRaster, UnplaceableRasterAndMissingFileAreInputErrors) {
  test::TempDir dir;
  const LabelLegend legend = readLabelLegend(dir.write("legend.yaml", "labels: {0: sand}\n"));
  test::writeBytes(dir / "soil.pgm", test::pgm(3, 2, {0, 0, 0, 0, 0, 0}));
  expectInputError(
      [&] {
        readLabelRaster(dir / "soil.pgm", legend, GridGeometry({0, 0}, 1.0, 4, 4));
      },
      {"soil.pgm", "no georeference", "legend.yaml"});
  expectInputError(
      [&] {
        readLabelRaster(dir / "gone.png", legend, GridGeometry({0, 0}, 1.0, 4, 4));
      },
      {"gone.png"});
}

}  // namespace
}  // namespace tp
