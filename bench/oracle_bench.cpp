// The simulator's oracle on the default world (configs/default.yaml, 1024 x 1024 at 0.1 m):
// the explicit Boost.Graph Dijkstra (the reference) against the lazy A* (what the simulator
// uses) on the same 75-100 m queries and the same start-goal ellipse (slack 1.5, + 10 m).
// Counters: edges priced per query. Run: build/bin/tp_bench --benchmark_filter=Oracle
#include <benchmark/benchmark.h>

#include <random>

#include "sim_settings.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/search/lattice_astar.hpp"

namespace {

struct OracleWorld {
  tp::AssembledPipeline p;
  std::vector<std::pair<tp::Pose2, tp::Pose2>> queries;
  OracleWorld() {
    tp::PluginRegistry registry;
    registry.addDirectory(TP_PLUGIN_DIR);
    p = tp::assemblePipeline(
        tp::loadPipelineConfig(std::string(TP_SOURCE_DIR) + "/configs/default.yaml", registry,
                               tp::sim::simSections()),
        registry);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(2.0, 100.0), yaw(-M_PI, M_PI);
    while (queries.size() < 3) {
      const tp::Pose2 a{u(rng), u(rng), yaw(rng)}, b{u(rng), u(rng), yaw(rng)};
      const double d = std::hypot(a.x - b.x, a.y - b.y);
      if (d < 75.0 || d > 100.0) continue;
      if (!p.evaluator->checkPose(a).admissible || !p.evaluator->checkPose(b).admissible) continue;
      queries.push_back({a, b});
    }
  }
};

OracleWorld& oracleWorld() {
  static OracleWorld w;
  return w;
}

template <class Search>
void runOracle(benchmark::State& state, Search search) {
  OracleWorld& w = oracleWorld();
  const tp::StateLattice& l = w.p.primitives->lattice();
  std::size_t i = 0;
  double edges = 0, found = 0;
  for (auto _ : state) {
    const auto& [start, goal] = w.queries[i++ % w.queries.size()];
    const Eigen::Vector2d a = start.position(), b = goal.position();
    const double budget = 1.5 * (b - a).norm() + 10.0;
    const tp::search::LatticeRegion inside = [&](const tp::LatticeState& s) {
      const Eigen::Vector2d q = l.pose(s).position();
      return (q - a).norm() + (q - b).norm() <= budget;
    };
    const std::vector<tp::search::LatticeGoal> goals{{l.nearestState(goal), 0.0}};
    const auto r = search(l, *w.p.evaluator, l.nearestState(start), goals, inside);
    edges += double(r.edges), found += r.found();
  }
  state.counters["edges"] = edges / double(i);
  state.counters["found"] = found / double(i);
}

void BM_OracleDijkstra(benchmark::State& state) {
  runOracle(state,
            [](const tp::StateLattice& l, const tp::EdgeEvaluator& e, const tp::LatticeState& s,
               const std::vector<tp::search::LatticeGoal>& g, const tp::search::LatticeRegion& r) {
              return tp::search::latticeDijkstra(l, e, s, g, r);
            });
}
void BM_OracleAStar(benchmark::State& state) {
  runOracle(state,
            [](const tp::StateLattice& l, const tp::EdgeEvaluator& e, const tp::LatticeState& s,
               const std::vector<tp::search::LatticeGoal>& g, const tp::search::LatticeRegion& r) {
              return tp::search::latticeAStar(l, e, s, g, r);
            });
}
BENCHMARK(BM_OracleDijkstra)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OracleAStar)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
