// VD-RRT* on the default world (1024 x 1024 cells at 0.1 m, configs/default.yaml): time to the
// first solution and the cost after a fixed budget, on 20 queries 75-100 m apart between
// drivable states (issue 5's Table II setting). Counters hold the per-query p50/p90 (ms) and
// the success fraction. Run: build/bin/tp_bench --benchmark_filter=VdRrtStar
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "sample_stats.hpp"
#include "sim_settings.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace {

struct World {
  tp::AssembledPipeline p;
  std::vector<std::pair<tp::Pose2, tp::Pose2>> queries;
  World() {
    tp::PluginRegistry registry;
    registry.addDirectory(TP_PLUGIN_DIR);
    const auto config = tp::loadPipelineConfig(std::string(TP_SOURCE_DIR) + "/configs/default.yaml",
                                               registry, tp::sim::simSections());
    p = tp::assemblePipeline(config, registry);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(2.0, 100.0), yaw(-M_PI, M_PI);
    while (queries.size() < 20) {
      const tp::Pose2 a{u(rng), u(rng), yaw(rng)}, b{u(rng), u(rng), yaw(rng)};
      const double d = std::hypot(a.x - b.x, a.y - b.y);
      if (d < 75.0 || d > 100.0) continue;
      if (!p.evaluator->checkPose(a).admissible || !p.evaluator->checkPose(b).admissible) continue;
      queries.push_back({a, b});
    }
  }
};

World& plannerWorld() {
  static World w;
  return w;
}

void plan(benchmark::State& state, bool first_solution, double budget_s) {
  World& w = plannerWorld();
  std::vector<double> ms, costs;
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    const auto& [start, goal] = w.queries[i++ % w.queries.size()];
    tp::PlanRequest r;
    r.start = start;
    r.goal = goal;
    r.budget = tp::PlanBudget(budget_s);
    r.stop_at_first_solution = first_solution;
    const tp::PlanResult result = w.p.global_planner->plan(r);
    const double elapsed = result.stats.count("first_solution_s")
                               ? 1e3 * result.stats.at("first_solution_s")
                               : 1e3 * budget_s;
    state.SetIterationTime(first_solution ? elapsed / 1e3 : budget_s);
    if (result.status.ok()) ++found, ms.push_back(elapsed), costs.push_back(result.cost);
  }
  state.counters["success"] = double(found) / double(i);
  state.counters["first_ms_p50"] = tp::hosts::nearestRank(ms, 0.5);
  state.counters["first_ms_p90"] = tp::hosts::nearestRank(ms, 0.9);
}

void BM_VdRrtStarFirstSolution(benchmark::State& state) { plan(state, true, 2.0); }
BENCHMARK(BM_VdRrtStarFirstSolution)
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);

}  // namespace
