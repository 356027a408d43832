#include "bench_test_configs.hpp"

#include "test_support.hpp"

namespace tp::test {

std::string tinyBench(const std::string& extra, int maps, int pairs, double time_limit_s) {
  const std::string src = sourceDir() + "/configs/";
  return "name: tiny\n"
         "base: " +
         src +
         "default.yaml\n"
         "overrides:\n"
         "  global_planner: {max_iterations: 1500}\n"
         "  hybrid: {reseed_iterations: 1000}\n"
         "maps:\n"
         "  count: " +
         std::to_string(maps) +
         "\n"
         "  seed: 11\n"
         "  cells_x: 120\n"
         "  cells_y: 120\n"
         "  resolution_m: 0.1\n"
         "  obstacle_density: [0.02, 0.04]\n"
         "pairs:\n"
         "  per_map: " +
         std::to_string(pairs) +
         "\n"
         "  min_distance_m: 4\n"
         "  max_distance_m: 5\n"
         "  margin_m: 2\n"
         "trial:\n"
         "  time_limit_s: " +
         std::to_string(time_limit_s) +
         "\n"
         "planners:\n"
         "  - name: hybrid\n"
         "    label: Hybrid\n"
         "    config: " +
         src +
         "hybrid.yaml\n"
         "    paper: {success_pct: 93.4, path_length_m: [117.9, 12.8], cpu_ms: [31.6, 6.3]}\n"
         "  - name: rrt_star_geom\n"
         "    label: RRT* (geom.)\n"
         "    config: " +
         src +
         "planners/rrt_star_geometric.yaml\n"
         "    overrides:\n"
         "      local_repairer: {horizon_m: 1}\n"
         "      hybrid: {epsilon: 10}\n" +
         extra;
}

}  // namespace tp::test
