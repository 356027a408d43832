// OMPL RRT* on Dubins on the default world (configs/planners/rrt_star_geometric.yaml: the
// 1024 x 1024 synthetic map at 0.1 m, the Jackal, the 83.7 m query; path length, obstacles
// only): planner iterations per second with OMPL's default nearest neighbours (on a non-metric
// space, NearestNeighborsSqrtApprox: the exact steering distance to every state) against ours
// (KdTreeNearestNeighbors: a k-d tree on (x, y), exact distance only for candidates the
// Euclidean bound cannot rule out). A fixed iteration budget per run, so both do the same work.
// Run: build/bin/tp_bench --benchmark_filter=OmplRrtStar
#include <benchmark/benchmark.h>

#include <memory>

#include "sim_settings.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace {

struct OmplScene {
  tp::PluginRegistry registry;
  tp::PipelineConfig config;
  tp::AssembledPipeline pipeline;

  OmplScene() {
    registry.addDirectory(TP_PLUGIN_DIR);
    config = tp::loadPipelineConfig(
        std::string(TP_SOURCE_DIR) + "/configs/planners/rrt_star_geometric.yaml", registry,
        tp::sim::simSections());
    pipeline = tp::assemblePipeline(config, registry);
  }

  // The config's planner with one parameter changed.
  std::shared_ptr<tp::GlobalPlanner> planner(const std::string& nearest_neighbors) const {
    tp::PlannerContext c;
    c.instance_name = config.global_planner->name;
    c.params = config.global_planner->params;
    c.params.set("nearest_neighbors", nearest_neighbors);
    c.vehicle = config.vehicle;
    c.seed = config.seed;
    c.map = pipeline.map.get();
    c.primitives = pipeline.primitives.get();
    c.evaluator = pipeline.evaluator.get();
    auto p = registry.create<tp::GlobalPlanner>("ompl_planner");
    p->configure(c);
    return p;
  }
};

OmplScene& omplScene() {
  static OmplScene s;  // the map and its cost layers take seconds to build: once per process
  return s;
}

void BM_OmplRrtStarDubins(benchmark::State& state, const char* nearest_neighbors) {
  OmplScene& s = omplScene();
  auto planner = s.planner(nearest_neighbors);
  const auto iterations = std::uint64_t(state.range(0));
  tp::PlanRequest request;
  request.start = *s.config.start;
  request.goal = *s.config.goal;
  double polls = 0.0, solved = 0.0, runs = 0.0;
  for (auto _ : state) {
    request.budget = tp::PlanBudget(600.0, iterations);
    const tp::PlanResult r = planner->plan(request);
    polls += r.stats.at("termination_polls");
    solved += r.status.ok() ? 1.0 : 0.0;
    runs += 1.0;
  }
  state.counters["iterations_per_s"] = benchmark::Counter(polls, benchmark::Counter::kIsRate);
  state.counters["solved"] = solved / runs;
}
BENCHMARK_CAPTURE(BM_OmplRrtStarDubins, ompl_default_nn, "ompl_default")
    ->Arg(1000)
    ->Arg(4000)
    ->Arg(20000)  // the baseline config's budget
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_CAPTURE(BM_OmplRrtStarDubins, kd_tree_nn, "kd_tree")
    ->Arg(1000)
    ->Arg(4000)
    ->Arg(20000)  // the baseline config's budget
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
