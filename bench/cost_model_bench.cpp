// The terrain cost model on the paper's map size (1024 x 1024 at 0.1 m, synthetic world):
// a full rebuild of c_soil, c_soil_ucb, c_slope, c_total and the lethal mask, an incremental
// update of a 300 x 300 region, and J(e) + admissibility of 1 m primitives.
// Run: build/bin/tp_bench --benchmark_filter='Cost|Edge'
#include <benchmark/benchmark.h>

#include "tp/config/vehicle_file.hpp"
#include "tp/cost/edge_evaluator.hpp"
#include "tp/io/synthetic_terrain.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace {

tp::Vehicle jackal() {
  return tp::loadVehicleFile(std::string(TP_SOURCE_DIR) + "/configs/vehicles/jackal.yaml");
}

struct CostScene {
  tp::PluginRegistry registry;
  tp::TerrainMap map;
  tp::CostModel model;

  explicit CostScene(bool with_attitude, int slope_window = 0) {
    registry.addDirectory(TP_PLUGIN_DIR);
    map = tp::generateSyntheticTerrain(tp::SyntheticTerrainParams{});
    std::vector<tp::CostTermInstance> terms;
    for (const char* type : {"soil_bekker", "slope", "attitude"}) {
      if (!with_attitude && std::string(type) == "attitude") continue;
      auto t = registry.create<tp::CostTerm>(type);
      tp::PluginContext c;
      c.params =
          tp::ParamValues::defaultsOf(registry.find(tp::PluginKind::cost_term, type)->params);
      if (std::string(type) == "slope")
        c.params.set("fit_window_cells", std::int64_t(slope_window));
      c.vehicle = jackal();
      c.config_dir = std::string(TP_SOURCE_DIR) + "/configs";
      t->configure(c);
      terms.push_back({type, 1.0, t->layers().fuse_weight, t});
    }
    model = tp::CostModel(terms, map);
    model.updateAll(map);
  }
};

void BM_CostRebuildFullMap(benchmark::State& state) {
  CostScene s(false);
  for (auto _ : state) s.model.updateAll(s.map);
  state.counters["cells"] = double(s.map.geometry().cellCount());
}
BENCHMARK(BM_CostRebuildFullMap)->Unit(benchmark::kMillisecond);

// Arg: slope's fit_window_cells (0: centred differences; 2: the default scenario's plane fit).
void BM_CostIncremental300x300(benchmark::State& state) {
  CostScene s(false, int(state.range(0)));
  const tp::CellRegion region{300, 300, 600, 600};
  for (auto _ : state) {
    // What a LiDAR footprint does: new heights and labels in one region.
    s.map.markDirty(tp::layers::kElevation, region);
    s.map.markDirty(tp::layers::kSoilLabel, region);
    benchmark::DoNotOptimize(s.model.update(s.map));
  }
}
BENCHMARK(BM_CostIncremental300x300)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_EdgeEvaluate1m(benchmark::State& state) {
  CostScene s(true);
  tp::EdgeEvaluator e(s.map, s.model, jackal());
  // 1 m primitives: arcs of radius 0.5-2 m and straights, at many places and headings.
  std::vector<tp::Primitive> edges;
  for (int i = 0; i < 512; ++i) {
    const double kappa = (i % 3 == 0) ? 0.0 : ((i % 2) ? 1.0 : -1.0) / (0.5 + 0.003 * i);
    edges.push_back({{10.0 + 0.17 * i, 20.0 + 0.11 * (i % 400), 0.37 * i},
                     "X",
                     {{kappa > 0   ? 'L'
                       : kappa < 0 ? 'R'
                                   : 'S',
                       kappa, 1.0}}});
  }
  std::size_t i = 0, admissible = 0;
  for (auto _ : state) {
    const auto r = e.evaluate(edges[i++ % edges.size()]);
    admissible += r.admissible;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["admissible_fraction"] = double(admissible) / double(i);
}
BENCHMARK(BM_EdgeEvaluate1m)->Unit(benchmark::kNanosecond);

}  // namespace
