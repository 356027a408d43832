# The embedded default scenario: a Jackal on a generated 1024 x 1024 world at 0.1 m.
# Needs no external file. `tplan run configs/default.yaml` runs it.
seed: 1
vehicle:
  include: vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 1024
  cells_y: 1024
  resolution_m: 0.1
  seed: -1                  # -1: the run's seed
cost_model:
  c_high: 1.0               # c_total >= c_high is lethal
cost_terms:
  - type: slope
    weight: 1.0
    tau_slope: 1.0
start: [6.0, 8.0, 0.7854]
goal: [70.0, 62.0, 0.7854]  # 83.7 m from the start: the paper's 75-100 m query
