// Micro-benchmarks of the terrain map's hot accessors. Run: build/bin/tp_bench
#include <benchmark/benchmark.h>

#include "tp/map/terrain_map.hpp"

namespace {

tp::TerrainMap makeMap() {
  tp::TerrainMap map(tp::GridGeometry({0.0, 0.0}, 0.1, 1024, 1024));
  auto& h = map.addFloatLayer(tp::layers::kElevation, 0.0f);
  for (int iy = 0; iy < 1024; ++iy)
    for (int ix = 0; ix < 1024; ++ix) h(ix, iy) = float(0.01 * ix + 0.02 * iy);
  return map;
}

void BM_SampleBilinear(benchmark::State& state) {
  const tp::TerrainMap map = makeMap();
  const auto& layer = map.floatLayer(tp::layers::kElevation);
  double x = 1.0;
  for (auto _ : state) {
    x = x > 100.0 ? 1.0 : x + 0.0137;
    benchmark::DoNotOptimize(tp::TerrainMap::sampleBilinear(layer, map.geometry(), {x, 50.0}));
  }
}
BENCHMARK(BM_SampleBilinear);

}  // namespace
