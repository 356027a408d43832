#include "sim_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "world_test_util.hpp"

namespace tp::sim {
namespace {

using test::expectInputError;

// Relative position of v in the box nominal * [1 - m, 1 + m]: in [-1, 1] when inside.
double boxPosition(double v, double nominal, double m) {
  return nominal == 0.0 ? 0.0 : (v / nominal - 1.0) / m;
}

TEST(SimWorld, TrueSoilIsInTheBoxConstantPerPatchAndDiffersBetweenPatches) {
  WorldParams params;
  params.soil_margin = {0.2, 0.1, 0.05};
  const SimWorld w = test::makeWorld(test::smallWorld(3), 77, params);
  const SoilTable table = readSoilTable(test::paperTable());
  const TerrainMap& m = w.map();
  const LabelLayer& soil = m.labelLayer(layers::kSoilLabel);
  const FloatLayer& k_c = m.floatLayer(layers::kTrueKc);
  const FloatLayer& k_phi = m.floatLayer(layers::kTrueKphi);
  const FloatLayer& n = m.floatLayer(layers::kTrueN);
  const GridGeometry& g = w.geometry();
  constexpr double kFloat = 1e-6;  // the layers hold float32
  double lo = 1.0, hi = -1.0;
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const BekkerParams& nominal = table.at(soil.legend[soil(ix, iy)]).nominal;
      const double u = boxPosition(k_phi(ix, iy), nominal.k_phi, 0.1);
      ASSERT_LE(std::abs(u), 1.0 + kFloat / 0.1);
      ASSERT_LE(std::abs(boxPosition(k_c(ix, iy), nominal.k_c, 0.2)), 1.0 + kFloat / 0.2);
      ASSERT_LE(std::abs(boxPosition(n(ix, iy), nominal.n, 0.05)), 1.0 + kFloat / 0.05);
      lo = std::min(lo, u);
      hi = std::max(hi, u);
      // Neighbours of one label are one patch: the same parameters (an independent check of
      // the patch labelling, which is 4-connected).
      if (ix + 1 < g.nx() && soil(ix + 1, iy) == soil(ix, iy)) {
        ASSERT_EQ(k_phi(ix + 1, iy), k_phi(ix, iy));
        ASSERT_EQ(n(ix + 1, iy), n(ix, iy));
      }
      if (iy + 1 < g.ny() && soil(ix, iy + 1) == soil(ix, iy)) {
        ASSERT_EQ(k_c(ix, iy + 1), k_c(ix, iy));
      }
    }
  // Uniform over the box: with this many patches the draws reach near both faces.
  const std::int32_t patches =
      *std::max_element(w.patchOfCell().begin(), w.patchOfCell().end()) + 1;
  ASSERT_EQ(std::size_t(patches), w.patchSoil().size());
  ASSERT_GE(patches, 20);
  EXPECT_LT(lo, -0.5);
  EXPECT_GT(hi, 0.5);
  // Every patch its own draw.
  std::set<double> distinct;
  for (const BekkerParams& s : w.patchSoil()) distinct.insert(s.k_phi);
  EXPECT_EQ(distinct.size(), w.patchSoil().size());
  // The double-precision lookup agrees with the layer.
  const Eigen::Vector2d p = g.cellCenter({17, 23});
  EXPECT_FLOAT_EQ(float(w.soilAt(p)->k_phi), k_phi(17, 23));
  EXPECT_FALSE(w.soilAt(g.origin() - Eigen::Vector2d(1.0, 1.0)));
}

TEST(SimWorld, SameSeedSameTruthOtherSeedOtherSoil) {
  const SyntheticTerrainParams p = test::smallWorld(5, 90, 70);
  const SimWorld a = test::makeWorld(p, 1), b = test::makeWorld(p, 1), c = test::makeWorld(p, 2);
  for (const char* name : {layers::kTrueKc, layers::kTrueKphi, layers::kTrueN, layers::kSurface})
    EXPECT_EQ(a.map().floatLayer(name).data(), b.map().floatLayer(name).data()) << name;
  EXPECT_NE(a.map().floatLayer(layers::kTrueKphi).data(),
            c.map().floatLayer(layers::kTrueKphi).data());
  // The terrain itself is the generator's, untouched.
  EXPECT_EQ(a.map().floatLayer(layers::kSurface).data(),
            c.map().floatLayer(layers::kSurface).data());
  EXPECT_FALSE(a.obstacles().empty());
}

TEST(SimWorld, SurfaceIsElevationPlusObstacleHeight) {
  const SimWorld w = test::makeWorld(test::smallWorld(6, 120, 80), 3);
  const TerrainMap& m = w.map();
  EXPECT_EQ(m.layerNames(),
            (std::vector<std::string>{"elevation", "obstacle_height", "occupancy", "soil_label",
                                      "surface", "true_k_c", "true_k_phi", "true_n"}));
  const auto& z = m.floatLayer(layers::kElevation).data();
  const auto& h = m.floatLayer(layers::kObstacleHeight).data();
  const auto& s = m.floatLayer(layers::kSurface).data();
  std::size_t raised = 0;
  for (std::size_t c = 0; c < z.size(); ++c) {
    ASSERT_EQ(s[c], z[c] + h[c]);
    raised += s[c] > z[c] ? 1 : 0;
  }
  EXPECT_GT(raised, 0u);
}

// A real DEM with an occupancy raster but no obstacle heights.
TerrainMap demLikeMap() {
  TerrainMap m(GridGeometry({100.0, 200.0}, 0.5, 6, 4));
  m.addFloatLayer(layers::kElevation, 250.0f);
  m.addFloatLayer(layers::kOccupancy, 0.0f)(2, 1) = 1.0f;
  LabelLayer& soil = m.addLabelLayer(layers::kSoilLabel);
  soil.legend = {"loam", "sand"};
  for (int iy = 0; iy < 4; ++iy)
    for (int ix = 0; ix < 6; ++ix) soil(ix, iy) = ix < 3 ? 0 : 1;
  return m;
}

TEST(SimWorld, AMapWithoutObstacleHeightsGetsTheConfiguredOne) {
  WorldParams params;
  params.obstacle_height_m = 0.7;
  const SimWorld w(demLikeMap(), readSoilTable(test::paperTable()), params, 9);
  const FloatLayer& s = w.map().floatLayer(layers::kSurface);
  EXPECT_FLOAT_EQ(s(2, 1), 250.7f);
  EXPECT_FLOAT_EQ(s(3, 1), 250.0f);
  EXPECT_EQ(w.patchSoil().size(), 2u);  // two patches, one per label
  EXPECT_TRUE(w.obstacles().empty());
}

TEST(SimWorld, BadTruthIsNamed) {
  const SoilTable table = readSoilTable(test::paperTable());
  TerrainMap m = demLikeMap();
  m.labelLayer(layers::kSoilLabel).legend = {"loam", "quicksand"};
  expectInputError([&] { SimWorld(m, table, {}, 1); },
                   {"quicksand", "not in the soil table", "pavement"});
  m = demLikeMap();
  m.floatLayer(layers::kElevation)(1, 1) = kUnknown;
  expectInputError([&] { SimWorld(m, table, {}, 1); }, {"elevation", "1 unknown"});
  m = demLikeMap();
  m.removeLayer(layers::kOccupancy);
  expectInputError([&] { SimWorld(m, table, {}, 1); }, {"occupancy"});
  m = demLikeMap();
  m.labelLayer(layers::kSoilLabel)(0, 0) = kUnknownLabel;
  expectInputError([&] { SimWorld(m, table, {}, 1); }, {"soil_label", "-1"});
  WorldParams params;
  params.soil_margin.n = 0.7;  // sand's n = 1.2 would reach 2.04
  expectInputError([&] { SimWorld(demLikeMap(), table, params, 1); },
                   {"soil_margin", "sand", "n >= 2"});
}

TEST(WorldParams, SchemaDefaultsAndConfigSection) {
  Diagnostics diags;
  const WorldParams d =
      WorldParams::fromParams(test::section("{}", WorldParams::schema(), diags), "/cfg");
  ASSERT_TRUE(diags.empty()) << diags.str();
  EXPECT_EQ(d.soil_table, std::filesystem::path("/cfg/soils/paper.yaml"));
  EXPECT_DOUBLE_EQ(d.soil_margin.k_c, 0.2);
  EXPECT_DOUBLE_EQ(d.soil_margin.k_phi, 0.2);
  EXPECT_DOUBLE_EQ(d.soil_margin.n, 0.2);
  EXPECT_EQ(d.seedFor(42), 42u);

  const WorldParams p = WorldParams::fromParams(
      test::section("{soil_table: /abs/t.yaml, soil_margin: [0.1, 0.2, 0.3], seed: 5}",
                    WorldParams::schema(), diags),
      "/cfg");
  ASSERT_TRUE(diags.empty()) << diags.str();
  EXPECT_EQ(p.soil_table, std::filesystem::path("/abs/t.yaml"));
  EXPECT_DOUBLE_EQ(p.soil_margin.n, 0.3);
  EXPECT_EQ(p.seedFor(42), 5u);

  test::section("{soil_margin: [0.1, 1.5, 0.3]}", WorldParams::schema(), diags);
  test::section("{soil_margin: [0.1, 0.2]}", WorldParams::schema(), diags);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_NE(diags.errors()[0].str().find("soil_margin"), std::string::npos) << diags.str();
  EXPECT_NE(diags.errors()[1].str().find("3 elements"), std::string::npos) << diags.str();
  for (const ParamSpec& s : WorldParams::schema().specs()) EXPECT_FALSE(s.doc.empty()) << s.name;
}

TEST(WorldParams, CreateReadsTheTableAndResolvesTheSeed) {
  WorldParams params;
  params.soil_table = test::paperTable();
  const SimWorld a = SimWorld::create(demLikeMap(), params, 11);
  const SimWorld b(demLikeMap(), readSoilTable(test::paperTable()), params, 11);
  EXPECT_EQ(a.map().floatLayer(layers::kTrueKphi).data(),
            b.map().floatLayer(layers::kTrueKphi).data());
  params.soil_table = "/nonexistent/soils.yaml";
  expectInputError([&] { SimWorld::create(demLikeMap(), params, 11); },
                   {"/nonexistent/soils.yaml"});
}

}  // namespace
}  // namespace tp::sim
