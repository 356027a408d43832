#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "bekker_sinkage.hpp"
#include "soil_table.hpp"
#include "test_support.hpp"
#include "tp/config/vehicle_file.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

using ::testing::HasSubstr;

Vehicle jackal() { return loadVehicleFile(test::sourceDir() + "/configs/vehicles/jackal.yaml"); }

class SoilBekkerCostTest : public ::testing::Test {
 protected:
  std::shared_ptr<CostTerm> make(const std::string& table = "soils/paper.yaml",
                                 const std::string& model = "bekker", Vehicle v = jackal()) {
    registry_.addDirectory(test::pluginDir());
    PluginContext c;
    c.params =
        ParamValues::defaultsOf(registry_.find(PluginKind::cost_term, "soil_bekker")->params);
    c.params.set("table", table);
    c.params.set("model", model);
    c.vehicle = v;
    c.config_dir = test::sourceDir() + "/configs";
    auto t = registry_.create<CostTerm>("soil_bekker");
    t->configure(c);
    return t;
  }

  static TerrainMap labelled(const std::vector<std::string>& legend) {
    TerrainMap m(GridGeometry({0, 0}, 0.1, 8, 2));
    auto& labels = m.addLabelLayer(layers::kSoilLabel);
    labels.legend = legend;
    for (int ix = 0; ix < 8; ++ix) labels(ix, 0) = ix % int(legend.size());
    labels(7, 1) = kUnknownLabel;
    return m;
  }

  PluginRegistry registry_;
};

TEST_F(SoilBekkerCostTest, RasterIsTheFormulaPerLabelAndTheBoundDominates) {
  auto term = make();
  TerrainMap m = labelled({"pavement", "gravel", "wood_chips", "loam", "grass", "sand"});
  term->update(m, m.geometry().full());
  const auto table = soil::loadSoilTable(test::sourceDir() + "/configs/soils/paper.yaml", 0.04);
  const soil::RigidWheel wheel{jackal().wheelLoadN(), 0.098, 0.04};
  const auto& labels = m.labelLayer(layers::kSoilLabel);
  for (int ix = 0; ix < 8; ++ix) {
    const auto& entry = table.at(labels.legend[labels(ix, 0)]);
    const double z = soil::sinkage(entry.params, wheel, soil::SinkageModel::bekker);
    EXPECT_NEAR(m.floatLayer(layers::kCSoil)(ix, 0), std::min(1.0, z / 0.098), 1e-6);
    EXPECT_GE(m.floatLayer(layers::kCSoilUcb)(ix, 0), m.floatLayer(layers::kCSoil)(ix, 0));
  }
  EXPECT_TRUE(std::isnan(m.floatLayer(layers::kCSoil)(7, 1)));  // unknown soil stays unknown
  // Loose sand lets the wheel sink over ten times deeper than pavement.
  EXPECT_GT(m.floatLayer(layers::kCSoil)(5, 0), 10 * m.floatLayer(layers::kCSoil)(0, 0));
}

TEST_F(SoilBekkerCostTest, LethalWhereTheUpperBoundReachesTheSinkageLimit) {
  Vehicle heavy = jackal();
  heavy.mass_kg = 400.0;  // same small wheels: sinks into sand, not into pavement
  auto term = make("soils/paper.yaml", "bekker", heavy);
  TerrainMap m = labelled({"pavement", "sand"});
  term->update(m, m.geometry().full());
  const auto& lethal = m.floatLayer("lethal_soil");
  EXPECT_EQ(lethal(0, 0), 0.0f);
  EXPECT_EQ(lethal(1, 0), 1.0f);
  EXPECT_THAT(term->warnings(), ::testing::Contains(HasSubstr("soil 'sand': worst-case sinkage")));
}

TEST_F(SoilBekkerCostTest, UnknownLabelNamesTheLabelAndTheTable) {
  auto term = make();
  TerrainMap m = labelled({"loam", "basalt"});
  try {
    term->update(m, m.geometry().full());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("soil label 'basalt' is not in the soil table"));
    EXPECT_THAT(e.what(), HasSubstr("configs/soils/paper.yaml"));
  }
}

TEST_F(SoilBekkerCostTest, WongsTableIsConvertedFromKiloNewtons) {
  const auto table = soil::loadSoilTable(test::sourceDir() + "/configs/soils/wong.yaml", 0.04);
  EXPECT_DOUBLE_EQ(table.at("dry_sand").params.k_c, 990.0);
  EXPECT_DOUBLE_EQ(table.at("dry_sand").params.k_phi, 1528430.0);
  EXPECT_DOUBLE_EQ(table.at("lete_sand").params.n, 0.79);
}

TEST(SoilTable, BadEntriesAreAllReportedWithPositions) {
  test::TempDir dir;
  const auto file = dir.write("soils.yaml",
                              "force_unit: N\nsoils:\n  mud: {k_c: 1.0e3, k_phi: 1.0e5, n: 2.0}\n"
                              "  tar: {k_c: -5, k_phi: 1.0e5, n: 1.0}\n  clay: {k_c: 1, n: 1}\n");
  try {
    soil::loadSoilTable(file, 0.05);
    FAIL();
  } catch (const InputError& e) {
    const std::string err = e.what();
    EXPECT_THAT(err, HasSubstr("soils.yaml:3:8: soils.mud: n must be in (0, 2)"));
    EXPECT_THAT(err, HasSubstr("soils.yaml:4:14: soils.tar.k_c: -5 force/m^(n+1) is out of range"));
    EXPECT_THAT(err, HasSubstr("soils.yaml:5:9: soils.clay: missing required key 'k_phi'"));
  }
}

}  // namespace
}  // namespace tp
