#include <gtest/gtest.h>

#include <boost/crc.hpp>
#include <cmath>
#include <cstring>

#include "io_test_util.hpp"
#include "test_support.hpp"
#include "tp/io/crs.hpp"
#include "tp/io/native_map_io.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using test::expectInputError;

TerrainMap sampleMap() {
  TerrainMap map(GridGeometry({1234.5, -98.25}, 0.2, 7, 5));
  map.setCrsWkt(crsWktFromUserInput("EPSG:32615"));
  FloatLayer& h = map.addFloatLayer(layers::kElevation);
  for (std::size_t i = 0; i < h.data().size(); ++i) h.data()[i] = float(std::cos(i * 0.7) * 3);
  h(2, 3) = kUnknown;
  map.addFloatLayer(layers::kOccupancy, 0.0f)(6, 4) = 1.0f;
  LabelLayer& soil = map.addLabelLayer(layers::kSoilLabel);
  soil.legend = {"sand", "gravel", "grass"};
  for (std::size_t i = 0; i < soil.data().size(); ++i) soil.data()[i] = std::int32_t(i % 3);
  soil(0, 0) = kUnknownLabel;
  return map;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Re-seals a modified file with a valid CRC, to reach the checks behind the CRC.
void reseal(std::string& bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size() - 4);
  const std::uint32_t v = crc.checksum();
  for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + i] = char((v >> (8 * i)) & 0xFF);
}

void putU32(std::string& bytes, std::size_t offset, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = char((v >> (8 * i)) & 0xFF);
}

TEST(NativeMap, RoundTripIsExact) {
  test::TempDir dir;
  const TerrainMap map = sampleMap();
  writeNativeMap(map, dir / "map.tpmap");
  EXPECT_EQ(test::listDir(dir.path()), std::vector<std::string>{"map.tpmap"});
  const TerrainMap back = readNativeMap(dir / "map.tpmap");
  EXPECT_EQ(back.geometry(), map.geometry());
  EXPECT_EQ(back.crsWkt(), map.crsWkt());
  EXPECT_EQ(back.layerNames(), map.layerNames());
  for (const char* name : {layers::kElevation, layers::kOccupancy})
    EXPECT_TRUE(sameBytes(back.floatLayer(name).data(), map.floatLayer(name).data())) << name;
  EXPECT_TRUE(sameBytes(back.labelLayer(layers::kSoilLabel).data(),
                        map.labelLayer(layers::kSoilLabel).data()));
  EXPECT_EQ(back.labelLayer(layers::kSoilLabel).legend, map.labelLayer(layers::kSoilLabel).legend);
}

TEST(NativeMap, HeaderLayoutIsAsDocumented) {
  test::TempDir dir;
  writeNativeMap(sampleMap(), dir / "map.tpmap");
  const std::string b = test::readBytes(dir / "map.tpmap");
  EXPECT_EQ(b.substr(0, 8), std::string("\x89TPMAP\r\n"));
  EXPECT_EQ(std::uint8_t(b[8]), kNativeMapVersion);  // u32 LE version
  EXPECT_EQ(std::uint8_t(b[12]), 7);                 // nx
  EXPECT_EQ(std::uint8_t(b[16]), 5);                 // ny
  EXPECT_EQ(std::uint8_t(b[20]), 2);                 // float layers
  EXPECT_EQ(std::uint8_t(b[24]), 1);                 // label layers
}

TEST(NativeMap, TruncationAndCorruptionAreDetected) {
  test::TempDir dir;
  writeNativeMap(sampleMap(), dir / "map.tpmap");
  const std::string good = test::readBytes(dir / "map.tpmap");
  const fs::path bad = dir / "bad.tpmap";
  for (std::size_t len :
       {std::size_t(0), std::size_t(5), std::size_t(40), good.size() / 2, good.size() - 1}) {
    SCOPED_TRACE(len);
    test::writeBytes(bad, good.substr(0, len));
    expectInputError([&] { readNativeMap(bad); }, {"bad.tpmap"});
  }
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  test::writeBytes(bad, flipped);
  expectInputError([&] { readNativeMap(bad); }, {"bad.tpmap", "CRC"});

  test::writeBytes(bad, "just some text, not a map\n");
  expectInputError([&] { readNativeMap(bad); }, {"bad.tpmap", "magic"});
  expectInputError([&] { readNativeMap(dir / "none.tpmap"); }, {"none.tpmap"});
}

TEST(NativeMap, HugeSizeFieldsBehindAValidCrcAllocateNothing) {
  test::TempDir dir;
  writeNativeMap(sampleMap(), dir / "map.tpmap");
  const std::string good = test::readBytes(dir / "map.tpmap");
  const fs::path bad = dir / "bad.tpmap";
  struct Case {
    std::size_t offset;
    std::uint32_t value;
    const char* why;
  };
  for (const Case& c :
       {Case{12, 0x7FFFFFFF, "nx"}, Case{16, 0x40000000, "ny"},
        Case{20, 0xFFFFFFFF, "float layer count"}, Case{28, 0xFFFFFFF0, "CRS length"},
        Case{12, 0, "zero nx"}, Case{8, 2, "version"}}) {
    SCOPED_TRACE(c.why);
    std::string b = good;
    putU32(b, c.offset, c.value);
    reseal(b);
    test::writeBytes(bad, b);
    expectInputError([&] { readNativeMap(bad); }, {"bad.tpmap"});
  }
}

TEST(NativeMap, UnwritableTargetLeavesNothing) {
  test::TempDir dir;
  expectInputError([&] { writeNativeMap(sampleMap(), dir / "missing" / "map.tpmap"); },
                   {"map.tpmap"});
  EXPECT_TRUE(test::listDir(dir.path()).empty());
}

}  // namespace
}  // namespace tp
