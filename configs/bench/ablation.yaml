# Cost-term ablations (SPEC §7): the hybrid with each of the soil, slope and attitude terms
# removed in turn (from J(e), from c_total and from the lethal tests: the planner no longer
# knows about it; the judge still does), and the soil map's mean estimate instead of the
# fail-safe upper confidence bound. Path cost and the oracle's use the variant's own cost
# terms (the simulator prices with the config's), so compare success and failures across
# variants, cost ratios within one.
name: ablation
base: ../default.yaml
maps:
  count: 20
  seed: 1000
  cells_x: 1024
  cells_y: 1024
  resolution_m: 0.1
  obstacle_density: [0.02, 0.06]
pairs:
  per_map: 10
  min_distance_m: 75
  max_distance_m: 100
  margin_m: 5
trial:
  time_limit_s: 900
output:
  runs: failures
planners:
  - name: hybrid
    label: "Hybrid"
    config: ../hybrid.yaml
sweep:
  name: cost_terms
  variants:
    - {name: full, label: "all terms, soil UCB"}
    - {name: no_soil, label: "soil off", overrides: {cost_terms: {soil_bekker: off}}}
    - {name: no_slope, label: "slope off", overrides: {cost_terms: {slope: off}}}
    - {name: no_attitude, label: "attitude off", overrides: {cost_terms: {attitude: off}}}
    - name: soil_mean
      label: "soil mean (not UCB)"
      overrides: {cost_terms: {soil_bekker: {estimate: mean}}}
