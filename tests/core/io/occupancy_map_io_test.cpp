#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.hpp"
#include "test_support.hpp"
#include "tp/io/occupancy_map_io.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using test::expectInputError;

// 4 x 2 pixels, top row first. p = (255 - v) / 255:
//   0 -> 1.0, 254 -> 0.004, 205 -> 0.196 (just above 0.196), 100 -> 0.61,
//   255 -> 0.0, 180 -> 0.29, 50 -> 0.80, 230 -> 0.098
const std::vector<unsigned char> kPixels{0, 254, 205, 100, 255, 180, 50, 230};

fs::path writeMap(const test::TempDir& dir, const std::string& extra) {
  test::writeBytes(dir / "map.pgm", test::pgm(4, 2, kPixels));
  return dir.write("map.yaml",
                   "image: map.pgm\nresolution: 0.5\norigin: [2.5, -1.0, 0.0]\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                       extra);
}

// The layer as image rows (top first), so expectations read like the pixels above.
std::vector<float> imageOrder(const TerrainMap& map) {
  const FloatLayer& l = map.floatLayer(layers::kOccupancy);
  std::vector<float> out;
  for (int iy = l.ny() - 1; iy >= 0; --iy)
    for (int ix = 0; ix < l.nx(); ++ix) out.push_back(l(ix, iy));
  return out;
}

void expectCells(const std::vector<float>& got, const std::vector<float>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (std::isnan(want[i]))
      EXPECT_TRUE(std::isnan(got[i])) << "pixel " << i << " = " << got[i];
    else
      EXPECT_NEAR(got[i], want[i], 1e-6) << "pixel " << i;
  }
}

TEST(OccupancyMap, TrinaryThresholdsAndGeometry) {
  test::TempDir dir;
  const TerrainMap map = readOccupancyMap(writeMap(dir, "negate: 0\n"));
  EXPECT_EQ(map.geometry(), GridGeometry({2.5, -1.0}, 0.5, 4, 2));
  const float U = kUnknown;
  expectCells(imageOrder(map), {1, 0, U, U, 0, U, 1, 0});
}

TEST(OccupancyMap, NegateSwapsBlackAndWhite) {
  test::TempDir dir;
  const TerrainMap map = readOccupancyMap(writeMap(dir, "negate: 1\n"));
  // p = v / 255: 0, 0.996, 0.80, 0.39, 1.0, 0.71, 0.196, 0.90
  const float U = kUnknown;
  expectCells(imageOrder(map), {0, 1, 1, U, 1, 1, U, 1});
}

TEST(OccupancyMap, ScaleAndRawModes) {
  test::TempDir dir;
  const TerrainMap scale = readOccupancyMap(writeMap(dir, "mode: scale\n"));
  auto mid = [](double v) { return float(((255.0 - v) / 255.0 - 0.196) / (0.65 - 0.196)); };
  expectCells(imageOrder(scale), {1, 0, mid(205), mid(100), 0, mid(180), 1, 0});
  const TerrainMap raw = readOccupancyMap(writeMap(dir, "mode: raw\n"));
  const float U = kUnknown;
  expectCells(imageOrder(raw), {0, U, U, 1.0f, U, U, 0.5f, U});
}

TEST(OccupancyMap, RotatedMapsAreRefused) {
  test::TempDir dir;
  test::writeBytes(dir / "map.pgm", test::pgm(4, 2, kPixels));
  const fs::path yaml =
      dir.write("map.yaml", "image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0.3]\n");
  expectInputError([&] { readOccupancyMap(yaml); }, {"map.yaml:3:9", "rotated"});
}

TEST(OccupancyMap, MissingKeysAndBadTypesPointIntoTheYaml) {
  test::TempDir dir;
  test::writeBytes(dir / "map.pgm", test::pgm(4, 2, kPixels));
  const fs::path missing = dir.write("a.yaml", "image: map.pgm\norigin: [0, 0, 0]\n");
  expectInputError([&] { readOccupancyMap(missing); }, {"a.yaml", "resolution"});
  const fs::path bad = dir.write("b.yaml",
                                 "image: map.pgm\nresolution: fine\norigin: [0, 0, 0]\n"
                                 "mode: fancy\nnegate: 2\n");
  expectInputError([&] { readOccupancyMap(bad); },
                   {"b.yaml:2:13", "resolution", "b.yaml:4:7", "fancy", "b.yaml:5:9"});
  const fs::path broken = dir.write("c.yaml", "image: [map.pgm\n");
  expectInputError([&] { readOccupancyMap(broken); }, {"c.yaml"});
}

TEST(OccupancyMap, MissingOrCorruptImageNamesTheImage) {
  test::TempDir dir;
  const fs::path yaml =
      dir.write("map.yaml", "image: gone.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n");
  expectInputError([&] { readOccupancyMap(yaml); }, {"gone.pgm"});

  dir.write("gone.pgm", "P5\nthis is not a header\n");
  expectInputError([&] { readOccupancyMap(yaml); }, {"gone.pgm"});

  std::string cut = test::pgm(40, 40, std::vector<unsigned char>(1600, 254));
  cut.resize(cut.size() - 900);  // the header promises more pixels than follow
  test::writeBytes(dir / "gone.pgm", cut);
  expectInputError([&] { readOccupancyMap(yaml); }, {"gone.pgm"});
}

TEST(OccupancyMap, WriteThenReadGivesTheSameLayer) {
  test::TempDir dir;
  TerrainMap map(GridGeometry({-3.0, 7.5}, 0.25, 5, 3));
  FloatLayer& occ = map.addFloatLayer(layers::kOccupancy, 0.0f);
  occ(0, 0) = 1.0f;
  occ(4, 2) = 1.0f;
  occ(2, 1) = kUnknown;
  writeOccupancyMap(map, layers::kOccupancy, dir / "out.yaml");
  EXPECT_EQ(test::listDir(dir.path()), (std::vector<std::string>{"out.pgm", "out.yaml"}));
  const TerrainMap back = readOccupancyMap(dir / "out.yaml");
  EXPECT_EQ(back.geometry(), map.geometry());
  const FloatLayer& b = back.floatLayer(layers::kOccupancy);
  for (std::size_t i = 0; i < occ.data().size(); ++i) {
    if (std::isnan(occ.data()[i]))
      EXPECT_TRUE(std::isnan(b.data()[i]));
    else
      EXPECT_EQ(b.data()[i], occ.data()[i]);
  }
}

}  // namespace
}  // namespace tp
