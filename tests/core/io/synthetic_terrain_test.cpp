#include <gtest/gtest.h>

#include <algorithm>
#include <boost/crc.hpp>
#include <chrono>
#include <cmath>
#include <cstring>

#include "io_test_util.hpp"
#include "tp/io/map_source.hpp"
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

// ---- the obstacle mix (posts, boulders, fences, depressions) ----

// Checksums of generateSyntheticTerrain's layers taken before the obstacle mix existed: the
// defaults must keep making these maps.
TEST(SyntheticTerrain, DefaultsAreBitIdenticalToTheOriginalModel) {
  std::vector<SyntheticObstacle> obstacles;
  const TerrainMap m = generateSyntheticTerrain(SyntheticTerrainParams{}, obstacles);
  EXPECT_EQ(m.layerNames(), (std::vector<std::string>{"elevation", "occupancy", "soil_label"}));
  EXPECT_EQ(crcOf(m.floatLayer(layers::kElevation).data()), 383700828u);
  EXPECT_EQ(crcOf(m.labelLayer(layers::kSoilLabel).data()), 3196849531u);
  EXPECT_EQ(crcOf(m.floatLayer(layers::kOccupancy).data()), 4267610286u);

  SyntheticTerrainParams p;
  p.cells_x = 300;
  p.cells_y = 200;
  p.seed = 11;
  p.obstacle_density = 0.06;
  p.obstacle_radius_min_m = 0.05;
  p.obstacle_radius_max_m = 0.3;
  p.soil_correlation = 0.5;
  p.origin = {3.0, -7.0};
  const TerrainMap d = generateSyntheticTerrain(p);
  EXPECT_EQ(crcOf(d.floatLayer(layers::kElevation).data()), 3388199212u);
  EXPECT_EQ(crcOf(d.labelLayer(layers::kSoilLabel).data()), 1030987560u);
  EXPECT_EQ(crcOf(d.floatLayer(layers::kOccupancy).data()), 4294077601u);

  // The list reports the discs that made the occupancy, each cell counted once.
  ASSERT_FALSE(obstacles.empty());
  std::size_t cells = 0;
  for (const SyntheticObstacle& o : obstacles) {
    EXPECT_EQ(o.kind, ObstacleKind::disc);
    EXPECT_TRUE(std::isnan(o.height_m));
    EXPECT_GE(o.radius_m, 0.1);
    EXPECT_LE(o.radius_m, 0.5);
    cells += o.cells;
  }
  const auto& occ = m.floatLayer(layers::kOccupancy).data();
  EXPECT_EQ(cells, std::size_t(std::count(occ.begin(), occ.end(), 1.0f)));
}

// Heights chosen apart so that a cell's obstacle_height tells which kind made it.
SyntheticTerrainParams mixWorld(std::uint64_t seed, std::vector<double> mix) {
  SyntheticTerrainParams p = smallWorld(seed);
  p.cells_x = 600;
  p.cells_y = 500;
  p.obstacle_density = 0.05;
  p.obstacle_mix = std::move(mix);
  p.post_height_m = {1.3, 1.5};
  p.boulder_height_m = {0.3, 0.8};
  p.fence_height_m = 1.0;
  p.fence_length_m = {3.0, 8.0};
  p.depression_radius_m = {0.3, 0.6};  // small pits: the last one overshoots its share little
  return p;
}

enum Kind { kPost, kBoulder, kFence, kDepression, kFree };

Kind classify(float occupied, float height) {
  if (occupied == 0.0f) return kFree;
  if (height == 0.0f) return kDepression;
  if (height == 1.0f) return kFence;
  if (height >= 1.3f) return kPost;
  return kBoulder;
}

TEST(SyntheticTerrain, MixIsDeterministicForASeed) {
  const std::vector<double> mix{0.25, 0.25, 0.25, 0.25};
  std::vector<SyntheticObstacle> oa, ob, oc;
  const TerrainMap a = generateSyntheticTerrain(mixWorld(3, mix), oa);
  const TerrainMap b = generateSyntheticTerrain(mixWorld(3, mix), ob);
  const TerrainMap c = generateSyntheticTerrain(mixWorld(4, mix), oc);
  EXPECT_EQ(a.layerNames(),
            (std::vector<std::string>{"elevation", "obstacle_height", "occupancy", "soil_label"}));
  for (const char* name : {layers::kElevation, layers::kOccupancy, layers::kObstacleHeight}) {
    EXPECT_EQ(a.floatLayer(name).data(), b.floatLayer(name).data()) << name;
    EXPECT_NE(a.floatLayer(name).data(), c.floatLayer(name).data()) << name;
  }
  ASSERT_EQ(oa.size(), ob.size());
  for (std::size_t i = 0; i < oa.size(); ++i) {
    EXPECT_EQ(oa[i].center, ob[i].center);
    EXPECT_EQ(oa[i].cells, ob[i].cells);
  }
}

TEST(SyntheticTerrain, EachKindCoversItsShareOfTheObstacleCells) {
  const std::vector<double> mix{0.4, 0.3, 0.2, 0.1};
  const SyntheticTerrainParams p = mixWorld(8, mix);
  std::vector<SyntheticObstacle> obstacles;
  const TerrainMap m = generateSyntheticTerrain(p, obstacles);
  const auto& occ = m.floatLayer(layers::kOccupancy).data();
  const auto& height = m.floatLayer(layers::kObstacleHeight).data();
  std::vector<double> cells(5, 0.0);
  for (std::size_t c = 0; c < occ.size(); ++c) {
    ASSERT_TRUE(occ[c] == 0.0f || occ[c] == 1.0f);
    if (occ[c] == 0.0f) {
      ASSERT_EQ(height[c], 0.0f) << "free cells have no height";
    }
    cells[classify(occ[c], height[c])] += 1.0;
  }
  const double occupied = double(occ.size()) - cells[kFree];
  EXPECT_NEAR(occupied / double(occ.size()), p.obstacle_density, 0.002);
  // Overlaps hide a little of one kind under another (the highest top wins).
  for (int k = kPost; k <= kDepression; ++k)
    EXPECT_NEAR(cells[k] / occupied, mix[k], 0.025) << toString(ObstacleKind(k + 1));

  // The list agrees with the raster: the cells it reports per kind add up to the occupancy,
  // and the sizes are inside the configured ranges.
  std::vector<double> listed(4, 0.0);
  for (const SyntheticObstacle& o : obstacles) {
    listed[int(o.kind) - 1] += double(o.cells);
    if (o.kind == ObstacleKind::post) {
      EXPECT_GE(o.radius_m, p.post_radius_m.min);
      EXPECT_LE(o.radius_m, p.post_radius_m.max);
      EXPECT_GE(o.height_m, 1.3);
      EXPECT_LE(o.height_m, 1.5);
    } else if (o.kind == ObstacleKind::fence) {
      EXPECT_GE((o.end_b - o.end_a).norm(), 3.0 - 1e-9);
      EXPECT_LE((o.end_b - o.end_a).norm(), 8.0 + 1e-9);
      EXPECT_NEAR(((o.end_a + o.end_b) / 2 - o.center).norm(), 0.0, 1e-9);
    } else if (o.kind == ObstacleKind::depression) {
      EXPECT_LE(-o.height_m, p.depression_depth_m.max);
      EXPECT_GE(-o.height_m, p.depression_depth_m.min);
    }
  }
  EXPECT_DOUBLE_EQ(listed[0] + listed[1] + listed[2] + listed[3], occupied);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(listed[k] / occupied, mix[k], 0.01) << k;
}

TEST(SyntheticTerrain, MixedDensityIsAsConfigured) {
  for (double density : {0.02, 0.06}) {
    SyntheticTerrainParams p = mixWorld(12, {0.25, 0.25, 0.25, 0.25});
    p.obstacle_density = density;
    const TerrainMap m = generateSyntheticTerrain(p);
    const auto& occ = m.floatLayer(layers::kOccupancy).data();
    EXPECT_NEAR(double(std::count(occ.begin(), occ.end(), 1.0f)) / double(occ.size()), density,
                0.002);
  }
}

// Vertical and horizontal grid lines strictly between a and b: the cells a segment crosses are
// one more than that (a thin fence is a 4-connected staircase).
std::size_t crossedLines(double a, double b, double origin, double res) {
  std::size_t n = 0;
  for (double k = std::floor((std::min(a, b) - origin) / res) - 1;
       origin + k * res < std::max(a, b); ++k)
    n += origin + k * res > std::min(a, b) ? 1 : 0;
  return n;
}

TEST(SyntheticTerrain, FencesAreThinGaplessLines) {
  int inside_count = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SyntheticTerrainParams p = smallWorld(seed);
    p.cells_x = p.cells_y = 200;
    p.octaves = 1;              // the ground does not matter here
    p.obstacle_density = 1e-4;  // stops after the first fence
    p.obstacle_mix = {0, 0, 1, 0};
    std::vector<SyntheticObstacle> fences;
    const TerrainMap m = generateSyntheticTerrain(p, fences);
    ASSERT_EQ(fences.size(), 1u);
    const SyntheticObstacle& f = fences[0];
    EXPECT_EQ(f.kind, ObstacleKind::fence);
    const GridGeometry& g = m.geometry();
    const FloatLayer& occ = m.floatLayer(layers::kOccupancy);
    const FloatLayer& height = m.floatLayer(layers::kObstacleHeight);
    // No gaps: every point of the centre line on the map is in an occupied cell of fence height.
    for (double s = 0; s <= 1.0; s += 1e-4)
      if (auto cell = g.cellAt(f.end_a + s * (f.end_b - f.end_a))) {
        ASSERT_EQ(occ[*cell], 1.0f);
        ASSERT_FLOAT_EQ(height[*cell], float(p.fence_height_m));
      }
    // Thin: inside the map, exactly the cells the line crosses.
    const bool inside = g.containsWorld(f.end_a) && g.containsWorld(f.end_b);
    if (inside) {
      ++inside_count;
      const std::size_t expected =
          1 + crossedLines(f.end_a.x(), f.end_b.x(), g.origin().x(), g.resolution()) +
          crossedLines(f.end_a.y(), f.end_b.y(), g.origin().y(), g.resolution());
      EXPECT_EQ(f.cells, expected) << "seed " << seed;
    }
    const auto& v = occ.data();
    EXPECT_EQ(std::size_t(std::count(v.begin(), v.end(), 1.0f)), f.cells);
  }
  EXPECT_GE(inside_count, 5);
}

TEST(SyntheticTerrain, ThickFencesCoverTheirWidth) {
  SyntheticTerrainParams p = smallWorld(2);
  p.obstacle_density = 0.01;
  p.obstacle_mix = {0, 0, 1, 0};
  p.fence_thickness_m = 0.5;
  std::vector<SyntheticObstacle> fences;
  const TerrainMap m = generateSyntheticTerrain(p, fences);
  const GridGeometry& g = m.geometry();
  const FloatLayer& occ = m.floatLayer(layers::kOccupancy);
  auto distance = [](const SyntheticObstacle& f, Eigen::Vector2d q) {
    const Eigen::Vector2d d = f.end_b - f.end_a;
    const double s = std::clamp((q - f.end_a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (q - f.end_a - s * d).norm();
  };
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const Eigen::Vector2d q = g.cellCenter({ix, iy});
      double nearest = 1e9;
      for (const SyntheticObstacle& f : fences) nearest = std::min(nearest, distance(f, q));
      if (nearest <= 0.25 - 1e-9) {
        ASSERT_EQ(occ(ix, iy), 1.0f) << ix << "," << iy;
      }
      // And nothing wider: the centre line's own cells are within half a cell diagonal.
      if (occ(ix, iy) == 1.0f) {
        ASSERT_LE(nearest, std::max(0.25, 0.05 * std::sqrt(2.0)) + 1e-9);
      }
    }
}

TEST(SyntheticTerrain, DepressionsLowerTheGroundAndAreObstacles) {
  SyntheticTerrainParams p = smallWorld(6);
  p.obstacle_density = 0.04;
  p.obstacle_mix = {0, 0, 0, 1};
  std::vector<SyntheticObstacle> pits;
  const TerrainMap m = generateSyntheticTerrain(p, pits);
  p.obstacle_density = 0.0;
  const TerrainMap bare = generateSyntheticTerrain(p);
  const GridGeometry& g = m.geometry();
  const FloatLayer& z = m.floatLayer(layers::kElevation);
  const FloatLayer& z0 = bare.floatLayer(layers::kElevation);
  const FloatLayer& occ = m.floatLayer(layers::kOccupancy);
  const FloatLayer& height = m.floatLayer(layers::kObstacleHeight);
  ASSERT_FALSE(pits.empty());
  for (const SyntheticObstacle& pit : pits) {
    ASSERT_EQ(pit.kind, ObstacleKind::depression);
    ASSERT_LT(pit.height_m, 0.0);
    const auto cell = g.cellAt(pit.center);
    ASSERT_TRUE(cell);
    // The flat bottom: at least as deep as this pit (another may overlap it).
    EXPECT_LE(z[*cell], z0[*cell] + float(pit.height_m) + 1e-4f);
    EXPECT_EQ(occ[*cell], 1.0f);
  }
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const float carved = z0(ix, iy) - z(ix, iy);
      ASSERT_GE(carved, -1e-6f);
      ASSERT_LE(carved, float(p.depression_depth_m.max) + 1e-4f);
      if (carved > 1e-6f) {
        ASSERT_EQ(occ(ix, iy), 1.0f);
      }
      ASSERT_EQ(height(ix, iy), 0.0f);  // pits have no height above the ground
      bool in_a_pit = false;
      for (const SyntheticObstacle& pit : pits)
        in_a_pit = in_a_pit || (g.cellCenter({ix, iy}) - pit.center).norm() <= pit.radius_m;
      if (!in_a_pit) {
        ASSERT_EQ(carved, 0.0f);
      }
      ASSERT_EQ(occ(ix, iy) == 1.0f, in_a_pit);
    }
}

TEST(SyntheticTerrain, BouldersAreDomesAndPostsCylinders) {
  SyntheticTerrainParams p = smallWorld(4);
  p.obstacle_density = 0.01;
  p.obstacle_mix = {0.5, 0.5, 0, 0};
  std::vector<SyntheticObstacle> obstacles;
  const TerrainMap m = generateSyntheticTerrain(p, obstacles);
  const GridGeometry& g = m.geometry();
  const FloatLayer& height = m.floatLayer(layers::kObstacleHeight);
  for (const SyntheticObstacle& o : obstacles) {
    const auto cell = g.cellAt(o.center);
    if (!cell) continue;
    const double d = (g.cellCenter(*cell) - o.center).norm();
    if (o.kind == ObstacleKind::post) {
      // The cell under the centre reaches at least the post's top (a taller one may share it).
      EXPECT_GE(height[*cell], float(o.height_m) - 1e-6f);
    } else {
      const double dome =
          o.height_m * std::sqrt(std::max(0.0, 1.0 - d * d / (o.radius_m * o.radius_m)));
      EXPECT_GE(height[*cell], float(dome) - 1e-6f);
      EXPECT_LE(height[*cell], float(std::max(p.boulder_height_m.max, p.post_height_m.max)));
    }
  }
}

TEST(SyntheticTerrain, BadObstacleParametersAreNamed) {
  SyntheticTerrainParams p = smallWorld(1);
  p.obstacle_mix = {0.5, 0.5, 0.0};
  expectInputError([&] { generateSyntheticTerrain(p); }, {"obstacle_mix", "4"});
  p.obstacle_mix = {0.5, 0.3, 0.1, 0.0};
  expectInputError([&] { generateSyntheticTerrain(p); }, {"obstacle_mix", "sum to 1"});
  p.obstacle_mix = {0.25, 0.25, 0.25, 0.25};
  p.post_radius_m = {0.2, 0.1};
  expectInputError([&] { generateSyntheticTerrain(p); }, {"post_radius_m", "min <= max"});
  p = smallWorld(1);
  p.obstacle_mix = {0.25, 0.25, 0.25, 0.25};
  p.depression_depth_m = {0.0, 0.5};
  expectInputError([&] { generateSyntheticTerrain(p); }, {"depression_depth_m"});
  p = smallWorld(1);
  p.obstacle_mix = {0.25, 0.25, 0.25, 0.25};
  p.fence_thickness_m = 0.0;
  expectInputError([&] { generateSyntheticTerrain(p); }, {"fence_thickness_m"});
}

MapSourceSpec syntheticSpec() {
  MapSourceSpec s;
  s.type = "synthetic";
  s.where = {"world.yaml", 2, 3};
  s.params.set("cells_x", std::int64_t(120));
  s.params.set("cells_y", std::int64_t(100));
  s.params.set("seed", std::int64_t(3));
  return s;
}

TEST(SyntheticTerrain, MapSourceReadsTheObstacleParameters) {
  MapSourceSpec s = syntheticSpec();
  EXPECT_FALSE(buildMap(s, 1).hasLayer(layers::kObstacleHeight));
  s.params.set("obstacle_mix", std::vector<double>{0, 0, 1, 0});
  s.params.set("fence_height_m", 0.9);
  s.params.set("fence_length_m", std::vector<double>{2.0, 2.5});
  const TerrainMap m = buildMap(s, 1);
  const auto& h = m.floatLayer(layers::kObstacleHeight).data();
  EXPECT_FLOAT_EQ(*std::max_element(h.begin(), h.end()), 0.9f);
  s.params.set("post_height_m", std::vector<double>{2.0, 1.0});
  expectInputError([&] { buildMap(s, 1); }, {"world.yaml:2:3", "post_height_m"});
  const MapSourceType* type = findMapSourceType("synthetic");
  ASSERT_NE(type, nullptr);
  for (const char* name : {"obstacle_mix", "post_radius_m", "post_height_m", "boulder_radius_m",
                           "boulder_height_m", "fence_length_m", "fence_thickness_m",
                           "fence_height_m", "depression_radius_m", "depression_depth_m"}) {
    const ParamSpec* spec = type->schema.find(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_EQ(spec->unit, std::string(name) == "obstacle_mix" ? "1" : "m") << name;
  }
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
