# The paper's synthetic-terrain protocol (SPEC §7, the paper's Table II): 50 octave-summed Perlin
# maps of 1024 x 1024 cells at 0.1 m, obstacle density U(2 %, 6 %) per map, 20 start-goal pairs
# per map 75-100 m apart, the four planners of Table II on the same 1000 trials, every trial
# closed loop through the simulator (prior map, LiDAR, mapping, follower) and judged on the
# true world. `tplan bench configs/bench/paper.yaml --jobs 2` runs it; docs/benchmarking.md
# shows how to shard it over machines (GNU parallel, Slurm).
name: paper
base: ../default.yaml       # the Jackal, the cost terms, the world and sensors of every row
maps:
  count: 50
  seed: 1000                # map i: seed 1000 + i (the map source's and the world's)
  cells_x: 1024
  cells_y: 1024
  resolution_m: 0.1
  obstacle_density: [0.02, 0.06]
pairs:
  per_map: 20
  min_distance_m: 75
  max_distance_m: 100
  margin_m: 5               # start and goal stay 5 m inside the map
trial:
  time_limit_s: 900         # a worker still running after 15 min is killed: outcome `timeout`
output:
  runs: failures            # runs/<trial>/ for the failures only (all 4000 would be ~10 GB);
                            # `tplan bench ... --trial MAP:PAIR:PLANNER --out DIR` redoes any
# The rows of Table II. `paper:` holds the paper's own numbers (Table II, tab:synthetic_stats in
# the paper's source), printed beside ours. What each row really runs: docs/benchmarking.md.
planners:
  - name: rrt_star_geom
    label: "RRT* (geom.)"
    # OMPL RRTstar, Dubins steering, path length, obstacles only. The simulator drives every
    # planner through the hybrid pipeline; a 1 m repair window leaves no room for a detour, so
    # a blocked path is replanned from scratch (the paper's pure RRT* regrows its tree), and a
    # geometric planner ignores cost rises (epsilon 10).
    config: ../planners/rrt_star_geometric.yaml
    overrides:
      local_repairer: {horizon_m: 1}
      hybrid: {epsilon: 10}
    paper: {success_pct: 64.7, path_length_m: [118.6, 14.3], cpu_ms: [47.2, 9.1]}
  - name: dstar_grid8
    label: "D* Lite (grid8) repair on RRT* (geom.)"
    # Not the paper's planner: the 8-connected grid D* Lite exists only as a local repairer,
    # and the hybrid's splice rejects its cell-centre detours (they start off the lattice), so
    # every repair ends in a geometric RRT* re-seed (docs/benchmarking.md, "Baselines").
    config: ../planners/rrt_star_geometric.yaml
    overrides:
      local_repairer: {type: dstar_lite_grid8, horizon_m: 20, use_lethal_layer: false}
      hybrid: {epsilon: 10}
    paper: {success_pct: 71.9, path_length_m: [130.5, 18.7], cpu_ms: [22.4, 4.8]}
  - name: rrtx_static
    label: "RRTXstatic (OMPL)"
    # OMPL 1.5 has no dynamic RRTX: RRTXstatic, replanned from scratch when its path is blocked.
    config: ../planners/rrtx.yaml
    overrides:
      local_repairer: {horizon_m: 1}
      hybrid: {epsilon: 10}
    paper: {success_pct: 76.1, path_length_m: [121.2, 13.5], cpu_ms: [88.6, 15.4]}
  - name: hybrid
    label: "Hybrid VD-RRT* + VD-D* Lite"
    config: ../hybrid.yaml
    paper: {success_pct: 93.4, path_length_m: [117.9, 12.8], cpu_ms: [31.6, 6.3]}
