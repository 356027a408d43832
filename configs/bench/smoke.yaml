# The paper's protocol (paper.yaml) in miniature, for CI: 3 maps of 256 x 256 cells at 0.1 m,
# 3 start-goal pairs per map 12-16 m apart, the same four planner rows with smaller planning
# budgets (the paper's are for 100 m queries). About 20 s in a Release build with --jobs 2;
# scripts/bench-smoke-sharded.sh runs it as 2 shards under GNU parallel and checks that their
# merge equals the unsharded run.
name: smoke
base: ../default.yaml
maps:
  count: 3
  seed: 7
  cells_x: 256
  cells_y: 256
  resolution_m: 0.1
  obstacle_density: [0.02, 0.06]
pairs:
  per_map: 3
  min_distance_m: 12
  max_distance_m: 16
  margin_m: 2
trial:
  time_limit_s: 120
output:
  runs: all
planners:
  - name: rrt_star_geom
    label: "RRT* (geom.)"
    config: ../planners/rrt_star_geometric.yaml
    overrides:
      global_planner: {max_iterations: 1500}
      local_repairer: {horizon_m: 1}
      hybrid: {epsilon: 10}
    paper: {success_pct: 64.7, path_length_m: [118.6, 14.3], cpu_ms: [47.2, 9.1]}
  - name: dstar_grid8
    label: "D* Lite (grid8) repair on RRT* (geom.)"
    config: ../planners/rrt_star_geometric.yaml
    overrides:
      global_planner: {max_iterations: 1500}
      local_repairer: {type: dstar_lite_grid8, horizon_m: 20, use_lethal_layer: false}
      hybrid: {epsilon: 10}
    paper: {success_pct: 71.9, path_length_m: [130.5, 18.7], cpu_ms: [22.4, 4.8]}
  - name: rrtx_static
    label: "RRTXstatic (OMPL)"
    config: ../planners/rrtx.yaml
    overrides:
      global_planner: {max_iterations: 1500}
      local_repairer: {horizon_m: 1}
      hybrid: {epsilon: 10}
    paper: {success_pct: 76.1, path_length_m: [121.2, 13.5], cpu_ms: [88.6, 15.4]}
  - name: hybrid
    label: "Hybrid VD-RRT* + VD-D* Lite"
    config: ../hybrid.yaml
    overrides:
      global_planner: {max_iterations: 10000}
      hybrid: {reseed_iterations: 5000}
    paper: {success_pct: 93.4, path_length_m: [117.9, 12.8], cpu_ms: [31.6, 6.3]}
