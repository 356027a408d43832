#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "test_support.hpp"
#include "tp/io/geotiff_io.hpp"
#include "tp/io/map_source.hpp"
#include "tp/io/native_map_io.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using test::expectInputError;

MapSourceSpec spec(const std::string& type, const fs::path& base = {}) {
  MapSourceSpec s;
  s.type = type;
  s.where = {"pipeline.yaml", 4, 3};
  s.base_dir = base;
  return s;
}

TEST(MapSource, TypesAreListedWithDocumentedParameters) {
  EXPECT_EQ(mapSourceTypeNames(), (std::vector<std::string>{"synthetic", "files", "native"}));
  for (const MapSourceType& t : mapSourceTypes()) {
    EXPECT_FALSE(t.summary.empty()) << t.type;
    for (const ParamSpec& p : t.schema.specs()) {
      EXPECT_FALSE(p.doc.empty()) << t.type << "." << p.name;
      if (p.type == ParamType::number || p.type == ParamType::number_list) {
        EXPECT_FALSE(p.unit.empty()) << t.type << "." << p.name;
      }
    }
  }
  EXPECT_EQ(findMapSourceType("nope"), nullptr);
  expectInputError([] { buildMap(spec("nope"), 1); },
                   {"pipeline.yaml:4:3", "nope", "synthetic, files, native"});
}

TEST(MapSource, SyntheticSeedMinusOneUsesTheRunSeed) {
  MapSourceSpec s = spec("synthetic");
  s.params.set("cells_x", std::int64_t(64));
  s.params.set("cells_y", std::int64_t(48));
  const auto elevation = [&](std::uint64_t run_seed) {
    return buildMap(s, run_seed).floatLayer(layers::kElevation).data();
  };
  EXPECT_EQ(elevation(1), elevation(1));
  EXPECT_NE(elevation(1), elevation(2));
  s.params.set("seed", std::int64_t(5));
  EXPECT_EQ(elevation(1), elevation(2));
  s.params.set("soil_fractions", std::vector<double>{0.5, 0.6, 0, 0, 0, 0});
  expectInputError([&] { buildMap(s, 1); }, {"pipeline.yaml:4:3", "soil_fractions"});
}

TEST(MapSource, FilesResolvesRelativePathsAndStacksLayers) {
  test::TempDir dir;
  TerrainMap dem(GridGeometry({10.0, 20.0}, 1.0, 4, 3));
  dem.addFloatLayer(layers::kElevation, 250.0f);
  writeGeoTiff(dem, layers::kElevation, dir / "dem.tif");
  test::writeBytes(dir / "soil.pgm", test::pgm(4, 3, {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1}));
  dir.write("legend.yaml", "labels: {0: sand, 1: grass}\n");
  test::writeBytes(dir / "occ.pgm", test::pgm(2, 1, {0, 254}));  // 2 m cells: west occupied
  dir.write("occ.yaml", "image: occ.pgm\nresolution: 2.0\norigin: [10, 21, 0]\n");

  MapSourceSpec s = spec("files", dir.path());
  s.params.set("elevation", std::string("dem.tif"));
  s.params.set("z_scale", 0.01);
  s.params.set("soil_labels", std::string("soil.pgm"));
  s.params.set("soil_legend", std::string("legend.yaml"));
  s.params.set("occupancy", std::string("occ.yaml"));
  const TerrainMap map = buildMap(s, 0);
  EXPECT_EQ(map.geometry(), dem.geometry());
  EXPECT_FLOAT_EQ(map.floatLayer(layers::kElevation)(1, 1), 2.5f);
  EXPECT_EQ(map.labelLayer(layers::kSoilLabel)(3, 0), 1);
  EXPECT_EQ(map.labelLayer(layers::kSoilLabel).legend[1], "grass");
  const FloatLayer& occ = map.floatLayer(layers::kOccupancy);
  EXPECT_TRUE(std::isnan(occ(0, 0)));  // below the occupancy map (it starts at y = 21)
  EXPECT_EQ(occ(0, 1), 1.0f);
  EXPECT_EQ(occ(1, 2), 1.0f);
  EXPECT_EQ(occ(2, 1), 0.0f);
  EXPECT_EQ(occ(3, 2), 0.0f);

  s.params.set("soil_legend", std::string(""));
  expectInputError([&] { buildMap(s, 0); }, {"pipeline.yaml:4:3", "soil_legend"});
  s.params.set("elevation", std::string("missing.tif"));
  expectInputError([&] { buildMap(s, 0); }, {"pipeline.yaml:4:3", "missing.tif"});
}

TEST(MapSource, NativeLoadsACache) {
  test::TempDir dir;
  TerrainMap m(GridGeometry({0.0, 0.0}, 0.5, 3, 3));
  m.addFloatLayer(layers::kElevation, 1.5f);
  writeNativeMap(m, dir / "cache.tpmap");
  MapSourceSpec s = spec("native", dir.path());
  s.params.set("file", std::string("cache.tpmap"));
  EXPECT_EQ(buildMap(s, 0).floatLayer(layers::kElevation)(2, 2), 1.5f);
  MapSourceSpec missing = spec("native");
  expectInputError([&] { buildMap(missing, 0); }, {"pipeline.yaml:4:3", "file"});
}

}  // namespace
}  // namespace tp
