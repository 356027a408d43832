#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

using ::testing::HasSubstr;

class CostModelTest : public ::testing::Test {
 protected:
  void SetUp() override { registry_.addDirectory(test::fixturePluginDir("layers")); }

  CostTermInstance term(const std::string& name, std::vector<std::string> reads,
                        std::vector<std::string> writes, int reach = 0, std::string cost = "",
                        double fuse_weight = 1.0) {
    PluginContext c;
    c.instance_name = name;
    c.params.set("reads", reads);
    c.params.set("writes", writes);
    c.params.set("reach", std::int64_t(reach));
    c.params.set("cost", cost);
    auto t = registry_.create<CostTerm>("fixture_layers");
    t->configure(c);
    return {name, 1.0, fuse_weight, t};
  }

  static TerrainMap map() {
    TerrainMap m(GridGeometry({0, 0}, 1.0, 20, 20));
    m.addFloatLayer("elevation", 0.0f);
    return m;
  }

  static std::vector<std::string> order(const CostModel& model) {
    std::vector<std::string> names;
    for (const auto& t : model.terms()) names.push_back(t.name);
    return names;
  }

  PluginRegistry registry_;
};

TEST_F(CostModelTest, RunsWritersBeforeReadersWhateverTheConfigOrder) {
  const TerrainMap m = map();
  CostModel model({term("total", {"a", "b"}, {"total"}), term("b", {"a"}, {"b"}),
                   term("a", {"elevation"}, {"a"})},
                  m);
  EXPECT_THAT(order(model), ::testing::ElementsAre("a", "b", "total"));
}

TEST_F(CostModelTest, IndependentTermsKeepTheConfigOrder) {
  const TerrainMap m = map();
  CostModel model({term("y", {"elevation"}, {"y"}), term("x", {"elevation"}, {"x"})}, m);
  EXPECT_THAT(order(model), ::testing::ElementsAre("y", "x"));
}

TEST_F(CostModelTest, ACycleIsRejectedNamingTheTerms) {
  const TerrainMap m = map();
  try {
    CostModel({term("p", {"q"}, {"p"}), term("q", {"p"}, {"q"})}, m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cycle: p, q"));
  }
}

TEST_F(CostModelTest, TwoWritersOfOneLayerAreRejected) {
  const TerrainMap m = map();
  EXPECT_THROW(CostModel({term("p", {}, {"c"}), term("q", {}, {"c"})}, m), InputError);
}

TEST_F(CostModelTest, AnInputNobodyProvidesIsRejected) {
  const TerrainMap m = map();
  try {
    CostModel({term("p", {"soil_label"}, {"c"})}, m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("reads layer 'soil_label', which neither the map nor"));
  }
}

TEST_F(CostModelTest, AnUpdateTouchesOnlyTheDirtyRegionGrownByTheReach) {
  TerrainMap m = map();
  CostModel model({term("a", {"elevation"}, {"a"}, 2), term("b", {"a"}, {"b"}, 1)}, m);
  model.updateAll(m);
  EXPECT_FLOAT_EQ(m.floatLayer("b")(0, 0), 2.0f);  // 1 + a(=1 + elevation 0)
  m.floatLayer("elevation")(10, 10) = 5.0f;
  m.markDirty("elevation", CellRegion::cell({10, 10}));
  const auto changed = model.update(m);
  EXPECT_EQ(changed.at("a"), (CellRegion{8, 8, 13, 13}));
  EXPECT_EQ(changed.at("b"), (CellRegion{7, 7, 14, 14}));
  EXPECT_FLOAT_EQ(m.floatLayer("b")(10, 10), 7.0f);
  EXPECT_TRUE(m.dirty("elevation").empty());  // consumed
  EXPECT_TRUE(model.update(m).empty());       // nothing left to do
}

TEST_F(CostModelTest, AnUpdateAtTheBorderIsClipped) {
  TerrainMap m = map();
  CostModel model({term("a", {"elevation"}, {"a"}, 3)}, m);
  m.markDirty("elevation", CellRegion::cell({0, 19}));
  EXPECT_EQ(model.update(m).at("a").bounds(), (CellRegion{0, 16, 4, 20}));
}

TEST_F(CostModelTest, FusesWeightedCostsObstaclesAndTheHighCostLimit) {
  TerrainMap m = map();
  auto& occupancy = m.addFloatLayer(layers::kOccupancy, 0.0f);
  occupancy(3, 3) = 1.0f;
  m.floatLayer("elevation")(5, 5) = 0.4f;  // a = 1.4 there, 1 elsewhere
  m.floatLayer("elevation")(6, 6) = kUnknown;
  CostModel model({term("a", {"elevation"}, {"a"}, 0, "a", 0.5)}, m, FusionParams{0.65, 0.3});
  model.updateAll(m);
  const auto& total = m.floatLayer(layers::kCTotal);
  const auto& lethal = m.floatLayer(kLethalLayer);
  EXPECT_FLOAT_EQ(total(0, 0), 0.5f);
  EXPECT_EQ(lethal(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(total(5, 5), 0.7f);
  EXPECT_EQ(lethal(5, 5), 1.0f);  // 0.7 >= c_high 0.65
  EXPECT_TRUE(std::isinf(total(3, 3)));
  EXPECT_EQ(lethal(3, 3), 1.0f);
  // A new obstacle alone (no term input changed) is fused too.
  occupancy(10, 10) = 1.0f;
  m.markDirty(layers::kOccupancy, CellRegion::cell({10, 10}));
  const auto changed = model.update(m);
  EXPECT_EQ(changed.at(kLethalLayer), CellRegion::cell({10, 10}));
  EXPECT_EQ(lethal(10, 10), 1.0f);
}

}  // namespace
}  // namespace tp
