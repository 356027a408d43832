#include <gtest/gtest.h>

#include <boost/crc.hpp>
#include <chrono>
#include <cmath>
#include <cstring>

#include "io_test_util.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace tp {
namespace {

using test::expectInputError;

SyntheticTerrainParams smallWorld(std::uint64_t seed) {
  SyntheticTerrainParams p;
  p.cells_x = 256;
  p.cells_y = 192;
  p.resolution_m = 0.1;
  p.origin = {-12.8, 40.0};
  p.seed = seed;
  p.wavelength_m = 8.0;
  p.soil_wavelength_m = 4.0;
  return p;
}

template <class T>
std::uint32_t crcOf(const std::vector<T>& v) {
  boost::crc_32_type crc;
  crc.process_bytes(v.data(), v.size() * sizeof(T));
  return crc.checksum();
}

// One checksum over every layer's bytes.
std::uint32_t fingerprint(const TerrainMap& m) {
  return crcOf(m.floatLayer(layers::kElevation).data()) ^
         (crcOf(m.labelLayer(layers::kSoilLabel).data()) * 3u) ^
         (crcOf(m.floatLayer(layers::kOccupancy).data()) * 7u);
}

TEST(SyntheticTerrain, SameSeedSameBytesOtherSeedOtherMap) {
  const TerrainMap a = generateSyntheticTerrain(smallWorld(42));
  const TerrainMap b = generateSyntheticTerrain(smallWorld(42));
  const TerrainMap c = generateSyntheticTerrain(smallWorld(43));
  EXPECT_EQ(a.layerNames(), (std::vector<std::string>{"elevation", "occupancy", "soil_label"}));
  EXPECT_EQ(fingerprint(a), fingerprint(b));
  for (const char* name : {layers::kElevation, layers::kOccupancy})
    EXPECT_NE(crcOf(a.floatLayer(name).data()), crcOf(c.floatLayer(name).data())) << name;
  EXPECT_NE(crcOf(a.labelLayer(layers::kSoilLabel).data()),
            crcOf(c.labelLayer(layers::kSoilLabel).data()));
}

TEST(SyntheticTerrain, OutputIsPinnedForASeed) {
  // Changing this value changes every benchmark world: only do it on purpose.
  EXPECT_EQ(fingerprint(generateSyntheticTerrain(smallWorld(7))), 1299485458u);
}

TEST(SyntheticTerrain, ElevationIsAPlausibleSurface) {
  const SyntheticTerrainParams p = smallWorld(1);
  const TerrainMap m = generateSyntheticTerrain(p);
  const auto& h = m.floatLayer(layers::kElevation).data();
  const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
  EXPECT_GT(*hi - *lo, 0.5 * p.amplitude_m);
  EXPECT_LT(*hi, 2.0 * p.amplitude_m);
  EXPECT_GT(*lo, -2.0 * p.amplitude_m);
}

TEST(SyntheticTerrain, LabelFractionsMatchTheConfiguredOnes) {
  for (double correlation : {0.0, 0.7}) {
    SyntheticTerrainParams p = smallWorld(5);
    p.soil_correlation = correlation;
    const TerrainMap m = generateSyntheticTerrain(p);
    const LabelLayer& soil = m.labelLayer(layers::kSoilLabel);
    EXPECT_EQ(soil.legend, p.soil_labels);
    std::vector<std::size_t> count(p.soil_labels.size(), 0);
    for (std::int32_t v : soil.data()) {
      ASSERT_GE(v, 0);
      ASSERT_LT(std::size_t(v), count.size());
      ++count[v];
    }
    for (std::size_t i = 0; i < count.size(); ++i)
      EXPECT_NEAR(double(count[i]) / double(soil.data().size()), p.soil_fractions[i], 0.01)
          << p.soil_labels[i];
  }
}

TEST(SyntheticTerrain, ObstacleDensityIsAsConfigured) {
  for (double density : {0.0, 0.02, 0.06}) {
    SyntheticTerrainParams p = smallWorld(9);
    p.obstacle_density = density;
    const TerrainMap m = generateSyntheticTerrain(p);
    const auto& occ = m.floatLayer(layers::kOccupancy).data();
    const auto occupied = std::count(occ.begin(), occ.end(), 1.0f);
    EXPECT_EQ(occupied + std::count(occ.begin(), occ.end(), 0.0f), std::ptrdiff_t(occ.size()));
    EXPECT_NEAR(double(occupied) / double(occ.size()), density, 0.002);
  }
}

TEST(SyntheticTerrain, BadParametersAreNamed) {
  SyntheticTerrainParams p = smallWorld(1);
  p.soil_fractions = {0.5, 0.5, 0.1, 0, 0, 0};
  expectInputError([&] { generateSyntheticTerrain(p); }, {"soil_fractions", "sum to 1"});
  p = smallWorld(1);
  p.soil_fractions = {1.0};
  expectInputError([&] { generateSyntheticTerrain(p); }, {"soil_fractions", "6"});
  p = smallWorld(1);
  p.obstacle_radius_min_m = 2.0;
  p.obstacle_radius_max_m = 1.0;
  expectInputError([&] { generateSyntheticTerrain(p); }, {"obstacle_radius"});
  p = smallWorld(1);
  p.octaves = 0;
  expectInputError([&] { generateSyntheticTerrain(p); }, {"octaves"});
}

TEST(SyntheticTerrain, BenchmarkSizeIsFast) {
  const SyntheticTerrainParams p;  // defaults: 1024 x 1024 at 0.1 m, as in SPEC §7
  const auto t0 = std::chrono::steady_clock::now();
  const TerrainMap m = generateSyntheticTerrain(p);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(m.geometry().cellCount(), 1024u * 1024u);
  RecordProperty("generation_seconds", std::to_string(s));
  std::printf("synthetic 1024x1024 at 0.1 m: %.3f s\n", s);
  EXPECT_LT(s, 10.0);  // generous: sanitizer and debug builds run this too
}

}  // namespace
}  // namespace tp
