// Local repair (issue 6): a 100 m x 100 m map at 0.1 m (gentle synthetic relief, slope cost),
// Dubins primitives on a 0.5 m x 16 heading lattice, a straight backbone, and a 1 m x 1 m
// obstacle appearing on it 10 m ahead of the vehicle. Timed: onMapUpdate + repair of
// vd_dstar_lite (what the pipeline's tick pays once the cost layers are fused).
//   Repair/first      the post appears; the search so far only knew the backbone
//   Repair/successive the vehicle has driven 1 m along the detour and the post is seen 0.4 m
//                     wider: this is where D* Lite reuses its search
// Counters: p50_ms, p99_ms, expansions (incremental) and scratch_expansions (a fresh repairer on
// the same map and query), ratio = scratch / incremental.
// Run: taskset -c 1 build/bin/tp_bench --benchmark_filter=Repair
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "sample_stats.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes the scene's config (the Jackal, a 100 m x 100 m synthetic map) and returns its path.
fs::path writeConfig() {
  const fs::path dir = fs::temp_directory_path() / "tp-repair-bench";
  fs::create_directories(dir);
  std::ofstream(dir / "vehicle.yaml")
      << slurp(fs::path(TP_SOURCE_DIR) / "configs" / "vehicles" / "jackal.yaml");
  std::ofstream(dir / "config.yaml")
      << "seed: 7\nvehicle: {include: vehicle.yaml}\n"
         "map: {type: synthetic, cells_x: 1000, cells_y: 1000, resolution_m: 0.1, "
         "amplitude_m: 0.5, wavelength_m: 25.0, obstacle_density: 0.0}\n"
         "cost_terms: [{type: slope}]\n"
         "primitives: {type: dubins, lattice_resolution_m: 0.5, heading_bins: 16}\n"
         "local_repairer: {type: vd_dstar_lite, horizon_m: 30}\n";
  return dir / "config.yaml";
}

tp::PipelineConfig loadConfig(tp::PluginRegistry& registry) {
  registry.addDirectory(TP_PLUGIN_DIR);
  return tp::loadPipelineConfig(writeConfig(), registry);
}

struct RepairScene {
  tp::PluginRegistry registry;
  tp::PipelineConfig config{loadConfig(registry)};
  // Initialised in place: the evaluator points into the pipeline, which must not move.
  tp::AssembledPipeline pipeline{tp::assemblePipeline(config, registry)};
  tp::Path backbone{tp::samplePrimitive({{5.0, 50.0, 0.0}, "S", {{'S', 0.0, 90.0}}, 0.0}, 0.05)};

  // Occupancy over [x0, x1] x [y0, y1]; returns the regions the repairer is told about.
  std::vector<tp::CellRegion> setObstacle(double x0, double y0, double x1, double y1, float v) {
    tp::TerrainMap& m = *pipeline.map;
    const tp::CellRegion r = m.geometry().regionOf({x0, y0}, {x1, y1});
    auto& occ = m.floatLayer(tp::layers::kOccupancy);
    for (int iy = r.iy0; iy < r.iy1; ++iy)
      for (int ix = r.ix0; ix < r.ix1; ++ix) occ(ix, iy) = v;
    m.markDirty(tp::layers::kOccupancy, r);
    std::vector<tp::CellRegion> changed = tp::distinctRegions(tp::applyMapChanges(pipeline));
    changed.push_back(r);
    return changed;
  }
};

RepairScene& repairScene() {
  static RepairScene s;
  return s;
}

tp::RepairRequest at(const tp::Pose2& p) {
  tp::RepairRequest r;
  r.vehicle = p;
  return r;
}

// Expansions of a repairer made afresh on the current map for the same query.
double scratchExpansions(RepairScene& s, const tp::Pose2& vehicle) {
  auto slot = *s.config.local_repairer;
  auto repairer = s.registry.create<tp::LocalRepairer>(slot.type);
  tp::PlannerContext c;
  c.params = slot.params;
  c.vehicle = s.config.vehicle;
  c.map = s.pipeline.map.get();
  c.primitives = s.pipeline.primitives.get();
  c.evaluator = s.pipeline.evaluator.get();
  repairer->configure(c);
  repairer->setBackbone(s.backbone, s.backbone.back().pose);
  return repairer->repair(at(vehicle)).stats.at("expansions");
}

void report(benchmark::State& state, const std::vector<double>& ms, double expansions,
            double scratch, const tp::RepairResult& last) {
  // Where the time goes (last iteration): onMapUpdate's edge re-pricing vs the search.
  state.counters["update_ms"] = last.stats.at("update_ms");
  state.counters["updated_edges"] = last.stats.at("updated_edges");
  state.counters["stale_edges"] = last.stats.at("stale_edges");
  state.counters["search_ms"] = last.stats.at("ms");
  state.counters["edge_evaluations"] = last.stats.at("edge_evaluations");
  state.counters["evaluator_evaluations"] = last.stats.at("evaluator_evaluations");
  state.counters["p50_ms"] = tp::hosts::nearestRank(ms, 0.5);
  state.counters["p99_ms"] = tp::hosts::nearestRank(ms, 0.99);
  state.counters["max_ms"] = tp::hosts::nearestRank(ms, 1.0);
  state.counters["expansions"] = expansions;
  state.counters["scratch_expansions"] = scratch;
  state.counters["ratio"] = expansions > 0 ? scratch / expansions : 0.0;
}

void BM_RepairFirst(benchmark::State& state) {
  RepairScene& s = repairScene();
  tp::LocalRepairer& r = *s.pipeline.local_repairer;
  const tp::Pose2 vehicle{30.0, 50.0, 0.0};
  std::vector<double> ms;
  double expansions = 0.0, scratch = 0.0;
  tp::RepairResult last;
  for (auto _ : state) {
    state.PauseTiming();
    r.setBackbone(s.backbone, s.backbone.back().pose);
    r.repair(at(vehicle));  // the search before the post: the vehicle is on the backbone
    const auto changed = s.setObstacle(39.5, 49.5, 40.5, 50.5, 1.0f);
    state.ResumeTiming();
    const auto t0 = Clock::now();
    r.onMapUpdate(changed);
    const tp::RepairResult res = r.repair(at(vehicle));
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    state.PauseTiming();
    if (!res.status.ok()) state.SkipWithError(res.status.message.c_str());
    expansions = res.stats.at("expansions");
    last = res;
    if (scratch == 0.0) scratch = scratchExpansions(s, vehicle);
    r.onMapUpdate(s.setObstacle(39.5, 49.5, 40.5, 50.5, 0.0f));
    state.ResumeTiming();
  }
  report(state, ms, expansions, scratch, last);
}
BENCHMARK(BM_RepairFirst)->Name("Repair/first")->Unit(benchmark::kMillisecond)->Iterations(200);

void BM_RepairSuccessive(benchmark::State& state) {
  RepairScene& s = repairScene();
  tp::LocalRepairer& r = *s.pipeline.local_repairer;
  const tp::Pose2 vehicle{30.0, 50.0, 0.0};
  const auto& lattice = s.pipeline.primitives->lattice();
  std::vector<double> ms;
  double expansions = 0.0, scratch = 0.0;
  tp::RepairResult last;
  for (auto _ : state) {
    state.PauseTiming();
    r.setBackbone(s.backbone, s.backbone.back().pose);
    r.repair(at(vehicle));
    r.onMapUpdate(s.setObstacle(39.5, 49.5, 40.5, 50.5, 1.0f));
    const tp::RepairResult first = r.repair(at(vehicle));
    const tp::Pose2 moved = lattice.pose(lattice.nearestState(
        first.detour[std::min<std::size_t>(20, first.detour.size() - 1)].pose));
    const auto changed = s.setObstacle(39.5, 50.5, 40.5, 50.9, 1.0f);
    state.ResumeTiming();
    const auto t0 = Clock::now();
    r.onMapUpdate(changed);
    const tp::RepairResult res = r.repair(at(moved));
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    state.PauseTiming();
    if (!res.status.ok()) state.SkipWithError(res.status.message.c_str());
    expansions = res.stats.at("expansions");
    last = res;
    if (scratch == 0.0) scratch = scratchExpansions(s, moved);
    r.onMapUpdate(s.setObstacle(39.5, 49.5, 40.5, 50.9, 0.0f));
    state.ResumeTiming();
  }
  report(state, ms, expansions, scratch, last);
}
BENCHMARK(BM_RepairSuccessive)
    ->Name("Repair/successive")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200);

}  // namespace
