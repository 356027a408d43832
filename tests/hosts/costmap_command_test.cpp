#include <cairo.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

#include "fusion_figure.hpp"
#include "layer_preview.hpp"
#include "log_heatmap_figure.hpp"
#include "test_support.hpp"
#include "tp/io/geotiff_io.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

// A small synthetic world: every layer the built-in cost terms write, obstacles included.
std::string syntheticConfig() {
  const std::string src = test::sourceDir();
  return "seed: 3\n"
         "vehicle:\n  include: " +
         src +
         "/configs/vehicles/jackal.yaml\n"
         "map:\n  type: synthetic\n  cells_x: 80\n  cells_y: 60\n  resolution_m: 0.25\n"
         "  amplitude_m: 1.0\n  obstacle_density: 0.03\n"
         "cost_terms:\n"
         "  - type: soil_bekker\n    table: " +
         src +
         "/configs/soils/paper.yaml\n"
         "  - type: slope\n";
}

// Reads a PNG back with Cairo; size {0, 0} if it is not a valid PNG.
hosts::PixelSize pngSize(const fs::path& file) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
  hosts::PixelSize size;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS)
    size = {cairo_image_surface_get_width(s), cairo_image_surface_get_height(s)};
  cairo_surface_destroy(s);
  return size;
}

std::set<std::string> filesIn(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// Nothing but `keep` in `dir`: no output, no staging directory left behind.
void expectOnly(const fs::path& dir, const std::set<std::string>& keep) {
  EXPECT_EQ(filesIn(dir), keep);
}

json runCostmap(const std::string& args) {
  const auto r = test::runCommand(test::tplan("costmap " + args));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json{};
}

TEST(CostmapCommand, WritesEveryLayerAsGeoTiffAndPngPlusBothFigures) {
  test::TempDir dir;
  const auto config = dir.write("world.yaml", syntheticConfig());
  const auto out = dir / "maps";
  const json summary = runCostmap(config.string() + " --out " + out.string());
  ASSERT_EQ(summary["outcome"], "success");

  const std::vector<std::string> floats{"elevation",    "occupancy",   "c_soil",
                                        "c_soil_ucb",   "lethal_soil", "c_slope",
                                        "lethal_slope", "c_total",     "lethal"};
  std::set<std::string> expected{"soil_label.png", "fig5_costs.png", "fig2_soil_surface.png"};
  for (const auto& name : floats) expected.insert({name + ".tif", name + ".png"});
  EXPECT_EQ(filesIn(out), expected);
  EXPECT_EQ(std::set<std::string>(summary["files"].begin(), summary["files"].end()), expected);
  expectOnly(dir.path(), {"world.yaml", "maps"});

  const hosts::PixelSize preview = hosts::previewLayout(80, 60).image;
  EXPECT_GE(preview.width, 80 * 3);  // small maps are magnified (3 px per cell here)
  for (const auto& name : floats) EXPECT_EQ(pngSize(out / (name + ".png")), preview) << name;
  EXPECT_EQ(pngSize(out / "soil_label.png"), preview);
  EXPECT_EQ(pngSize(out / "fig5_costs.png"), hosts::fusionFigureSize(80, 60));
  EXPECT_EQ(pngSize(out / "fig2_soil_surface.png"), hosts::kLogHeatMapSize);
}

TEST(CostmapCommand, GeoTiffsRoundTripWithTheMapGeometryAndTheSummaryStatistics) {
  test::TempDir dir;
  const auto config = dir.write("world.yaml", syntheticConfig());
  const json summary = runCostmap(config.string() + " --seed 5 --out " + (dir / "maps").string());
  ASSERT_EQ(summary["seed"], 5);
  const GridGeometry expected({0.0, 0.0}, 0.25, 80, 60);
  for (const std::string name : {"elevation", "c_slope", "c_soil_ucb", "lethal"}) {
    DemReadOptions read;
    read.layer = name;
    const TerrainMap back = readDemRaster(dir / "maps" / (name + ".tif"), read);
    EXPECT_EQ(back.geometry(), expected) << name;
    const auto& stats = summary["layers"][name];
    const auto& v = back.floatLayer(name).data();
    EXPECT_FLOAT_EQ(*std::min_element(v.begin(), v.end()), stats["min"].get<float>()) << name;
    EXPECT_FLOAT_EQ(*std::max_element(v.begin(), v.end()), stats["max"].get<float>()) << name;
  }
  // Obstacles are +inf in c_total and counted, not averaged in.
  EXPECT_GT(summary["layers"]["c_total"]["infinite_fraction"].get<double>(), 0.0);
  EXPECT_TRUE(summary["timing_ms"].contains("cost_update"));
}

TEST(CostmapCommand, BadConfigExits2AndLeavesNoOutput) {
  test::TempDir dir;
  const auto bad = dir.write("bad.yaml", "vehicle: [\n");
  const auto r = test::runCommand(
      test::tplan("costmap " + bad.string() + " --out " + (dir / "maps").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:2:1: YAML syntax error"));
  expectOnly(dir.path(), {"bad.yaml"});
}

TEST(CostmapCommand, UnwritableOutputDirectoryExits2AndLeavesNoOutput) {
  test::TempDir dir;
  const auto config = dir.write("world.yaml", syntheticConfig());
  const auto blocker = dir.write("file", "not a directory\n");
  // Root ignores permissions, but not a regular file in the way of a directory.
  const auto r = test::runCommand(
      test::tplan("costmap " + config.string() + " --out " + (blocker / "maps").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(blocker.string()));
  expectOnly(dir.path(), {"world.yaml", "file"});
}

TEST(CostmapCommand, MissingOutOptionIsAUsageError) {
  test::TempDir dir;
  const auto config = dir.write("world.yaml", syntheticConfig());
  EXPECT_EQ(test::runCommand(test::tplan("costmap " + config.string())).exit_code, 2);
  const auto help = test::runCommand(test::tplan("costmap --help"));
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("--soil-from-synthetic"));
}

// A bare DEM (files source without soil labels), written here so the test needs no shared data.
fs::path writeBareDem(const test::TempDir& dir) {
  TerrainMap dem(GridGeometry({500.0, 2000.0}, 2.0, 50, 40));
  FloatLayer& h = dem.addFloatLayer(layers::kElevation);
  for (int iy = 0; iy < 40; ++iy)
    for (int ix = 0; ix < 50; ++ix) h(ix, iy) = float(0.05 * ix * ix / 50.0 + 0.2 * iy);
  writeGeoTiff(dem, layers::kElevation, dir / "dem.tif");
  const std::string src = test::sourceDir();
  return dir.write("dem.yaml", "vehicle:\n  include: " + src +
                                   "/configs/vehicles/rgator.yaml\n"
                                   "map:\n  type: files\n  elevation: dem.tif\n"
                                   "cost_terms:\n"
                                   "  - type: soil_bekker\n    table: " +
                                   src +
                                   "/configs/soils/paper.yaml\n"
                                   "  - type: slope\n");
}

TEST(CostmapCommand, BareDemNeedsSyntheticSoilAndSaysSo) {
  test::TempDir dir;
  const auto config = writeBareDem(dir);
  const auto r = test::runCommand(
      test::tplan("costmap " + config.string() + " --out " + (dir / "maps").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("'soil_label'"));
  EXPECT_THAT(r.err, HasSubstr("--soil-from-synthetic"));
  EXPECT_FALSE(fs::exists(dir / "maps"));

  const json summary =
      runCostmap(config.string() + " --soil-from-synthetic 7 --out " + (dir / "maps").string());
  ASSERT_EQ(summary["soil"]["source"], "synthetic");
  EXPECT_EQ(summary["soil"]["seed"], 7);
  EXPECT_EQ(summary["layers"]["soil_label"]["unknown_fraction"], 0.0);
  EXPECT_EQ(summary["layers"]["soil_label"]["class_fractions"].size(), 6u);
  EXPECT_EQ(pngSize(dir / "maps" / "soil_label.png"), hosts::previewLayout(50, 40).image);
  const TerrainMap back = readDemRaster(dir / "maps" / "c_soil_ucb.tif", {layers::kCSoilUcb});
  EXPECT_EQ(back.geometry(), GridGeometry({500.0, 2000.0}, 2.0, 50, 40));
}

TEST(CostmapCommand, RealDemGivesAGradedCostMap) {
  const fs::path data = test::sharedDataDir();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  test::TempDir dir;
  const json summary = runCostmap(test::sourceDir() +
                                  "/configs/costmap_bigtujunga.yaml --soil-from-synthetic 7 "
                                  "--out " +
                                  (dir / "maps").string());
  ASSERT_EQ(summary["outcome"], "success");
  const TerrainMap dem = readDemRaster(data / "dem" / "bigtujunga.tif");
  const TerrainMap back = readDemRaster(dir / "maps" / "c_total.tif", {layers::kCTotal});
  EXPECT_EQ(back.geometry(), dem.geometry());
  // 1197 x 643 cells: drawn at 1024 x 550.
  EXPECT_EQ(hosts::previewLayout(1197, 643).raster, (hosts::PixelSize{1024, 550}));
  EXPECT_EQ(pngSize(dir / "maps" / "c_total.png"), hosts::previewLayout(1197, 643).image);
  EXPECT_EQ(pngSize(dir / "maps" / "fig5_costs.png"), hosts::fusionFigureSize(1197, 643));
  // The demo is meant to show gradation: neither (almost) all free nor (almost) all lethal.
  const double lethal = summary["layers"]["lethal"]["mean"];
  EXPECT_GT(lethal, 0.05);
  EXPECT_LT(lethal, 0.6);
}

}  // namespace
}  // namespace tp
