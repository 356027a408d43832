#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "test_support.hpp"
#include "tp/config/vehicle_file.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/io/synthetic_terrain.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

// With the real cost plugins on a generated world: changing heights, labels and obstacles in a
// region and updating incrementally gives bit for bit the layers a full rebuild gives, and the
// reported region covers every cell that changed.
class IncrementalUpdate : public ::testing::Test {
 protected:
  CostModel model(const TerrainMap& map) {
    std::vector<CostTermInstance> terms;
    for (const char* type : {"soil_bekker", "slope", "attitude"}) {
      auto t = registry_.create<CostTerm>(type);
      PluginContext c;
      c.params = ParamValues::defaultsOf(registry_.find(PluginKind::cost_term, type)->params);
      c.vehicle = loadVehicleFile(test::sourceDir() + "/configs/vehicles/jackal.yaml");
      c.config_dir = test::sourceDir() + "/configs";
      t->configure(c);
      terms.push_back({type, 1.0, t->layers().fuse_weight, t});
    }
    return CostModel(terms, map);
  }
  void SetUp() override { registry_.addDirectory(test::pluginDir()); }
  PluginRegistry registry_;
};

TEST_F(IncrementalUpdate, EqualsAFullRebuildAndReportsWhatChanged) {
  SyntheticTerrainParams p;
  p.cells_x = 200, p.cells_y = 160, p.seed = 8;
  TerrainMap incremental = generateSyntheticTerrain(p);
  CostModel inc_model = model(incremental);
  inc_model.updateAll(incremental);
  const TerrainMap before = incremental;

  // A LiDAR footprint: new heights (one unknown), new soil labels, a new obstacle.
  const CellRegion region{40, 30, 90, 70};
  std::mt19937_64 rng(2);
  auto& h = incremental.floatLayer(layers::kElevation);
  auto& labels = incremental.labelLayer(layers::kSoilLabel);
  for (int iy = region.iy0; iy < region.iy1; ++iy)
    for (int ix = region.ix0; ix < region.ix1; ++ix) {
      h(ix, iy) += float((rng() % 1000) * 1e-4);
      labels(ix, iy) = int(rng() % labels.legend.size());
    }
  h(60, 50) = kUnknown;
  incremental.floatLayer(layers::kOccupancy)(70, 40) = 1.0f;
  for (const char* l : {layers::kElevation, layers::kSoilLabel, layers::kOccupancy})
    incremental.markDirty(l, region);
  const auto changed = inc_model.update(incremental);

  TerrainMap full = incremental;
  CostModel full_model = model(full);
  full_model.updateAll(full);
  for (const char* layer :
       {layers::kCSoil, layers::kCSoilUcb, layers::kCSlope, layers::kCTotal, kLethalLayer}) {
    const auto& a = incremental.floatLayer(layer).data();
    const auto& b = full.floatLayer(layer).data();
    ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << layer;
    // Every cell that differs from before lies inside the reported region.
    const auto& old = before.floatLayer(layer);
    for (int iy = 0; iy < p.cells_y; ++iy)
      for (int ix = 0; ix < p.cells_x; ++ix) {
        const float x = old(ix, iy), y = incremental.floatLayer(layer)(ix, iy);
        if (std::memcmp(&x, &y, sizeof x) != 0) {
          ASSERT_TRUE(changed.at(layer).contains({ix, iy})) << layer << " " << ix << "," << iy;
        }
      }
  }
  EXPECT_EQ(changed.at(layers::kCSlope), (CellRegion{39, 29, 91, 71}));  // reach 1
}

}  // namespace
}  // namespace tp
