# Lattice heading resolution (SPEC §4: 16 headings, up to 32): the hybrid with 16 and with 32
# heading bins on the 0.5 m lattice, on the first 20 maps of paper.yaml.
name: headings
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
  name: lattice_headings
  variants:
    - {name: h16, label: "16 headings", overrides: {primitives: {heading_bins: 16}}}
    - {name: h32, label: "32 headings", overrides: {primitives: {heading_bins: 32}}}
