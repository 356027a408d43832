// The simulator's true world at the benchmark size (SPEC §7: 1024 x 1024 cells at 0.1 m): the
// generator (the original discs and the full obstacle mix), the truth's soil draws and the
// prior map. Budget: a world in at most 1 s. Run: build/bin/tp_bench --benchmark_filter=World
#include <benchmark/benchmark.h>

#include "tp/io/synthetic_terrain.hpp"

namespace {

tp::SyntheticTerrainParams mixParams() {
  tp::SyntheticTerrainParams p;  // 1024 x 1024 at 0.1 m
  p.obstacle_density = 0.04;
  p.obstacle_mix = {0.3, 0.3, 0.2, 0.2};
  return p;
}

void BM_WorldSyntheticDiscs(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(tp::generateSyntheticTerrain({}));
}
BENCHMARK(BM_WorldSyntheticDiscs)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WorldSyntheticMix(benchmark::State& state) {
  const tp::SyntheticTerrainParams p = mixParams();
  for (auto _ : state) benchmark::DoNotOptimize(tp::generateSyntheticTerrain(p));
}
BENCHMARK(BM_WorldSyntheticMix)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// The world library is a part of the simulator that a build may leave out.
#if __has_include("sim_world.hpp")
#include "prior_map.hpp"
#include "sim_world.hpp"

namespace {

const tp::sim::SoilTable& paperTable() {
  static const tp::sim::SoilTable t =
      tp::sim::readSoilTable(std::string(TP_SOURCE_DIR) + "/configs/soils/paper.yaml");
  return t;
}

void BM_WorldTruth(benchmark::State& state) {
  const tp::TerrainMap map = tp::generateSyntheticTerrain(mixParams());
  for (auto _ : state) benchmark::DoNotOptimize(tp::sim::SimWorld(map, paperTable(), {}, 1));
}
BENCHMARK(BM_WorldTruth)->Unit(benchmark::kMillisecond)->UseRealTime();

// Everything a trial needs before it starts: map, truth and prior.
void BM_WorldGenerateTruthPrior(benchmark::State& state) {
  const tp::SyntheticTerrainParams p = mixParams();
  for (auto _ : state) {
    const tp::sim::SimWorld world(tp::generateSyntheticTerrain(p), paperTable(), {}, 1);
    benchmark::DoNotOptimize(tp::sim::makePriorMap(world, {}, 1));
  }
}
BENCHMARK(BM_WorldGenerateTruthPrior)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WorldPrior(benchmark::State& state) {
  const tp::sim::SimWorld world(tp::generateSyntheticTerrain(mixParams()), paperTable(), {}, 1);
  for (auto _ : state) benchmark::DoNotOptimize(tp::sim::makePriorMap(world, {}, 1));
}
BENCHMARK(BM_WorldPrior)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
#endif
