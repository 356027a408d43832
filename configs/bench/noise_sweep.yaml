# LiDAR height noise sweep (SPEC §7; the paper: "up to 5 cm RMS Gaussian noise on the synthetic
# LiDAR heights ... success rate drops by less than three percentage points"): the hybrid on
# the paper's kind of maps with 0-5 cm RMS of Gaussian noise on each point's height, on top of
# the LiDAR's 1 cm range noise. 20 maps x 10 pairs per variant (the paper gives no count);
# raise maps.count / pairs.per_map for the full 1000.
name: noise_sweep
base: ../default.yaml
maps:
  count: 20
  seed: 1000                # the first 20 maps of paper.yaml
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
  name: lidar_height_noise
  variants:
    - {name: noise_0cm, label: "0 cm", overrides: {lidar: {height_noise_sd_m: 0.00}}}
    - {name: noise_1cm, label: "1 cm", overrides: {lidar: {height_noise_sd_m: 0.01}}}
    - {name: noise_2cm, label: "2 cm", overrides: {lidar: {height_noise_sd_m: 0.02}}}
    - {name: noise_3cm, label: "3 cm", overrides: {lidar: {height_noise_sd_m: 0.03}}}
    - {name: noise_4cm, label: "4 cm", overrides: {lidar: {height_noise_sd_m: 0.04}}}
    - {name: noise_5cm, label: "5 cm", overrides: {lidar: {height_noise_sd_m: 0.05}}}
