# `tplan replay` of a log recorded by the simulator (`tplan run configs/default.yaml --record
# DIR`): the simulator's own config plus the replay: section. The log carries the prior, the
# loop rates, the start and the goal, so the replay makes the very calls the simulator made
# (hosts/rgator/README.md):
#   tplan run configs/default.yaml --record out/log --quiet
#   tplan replay out/log --config configs/rgator/replay.yaml --out out/replay
include: ../default.yaml
replay:
  rate_hz: 0                  # 0: simulation.rate_hz (100 Hz), the simulator's tick
  map_update_hz: 0            # 0: simulation.map_update_hz (2 Hz)
  stale_cloud_timeout_s: 1.0  # no cloud for 1 s (10 revolutions at 10 Hz): stop
  pose_jump_m: 2.0            # a 100 Hz pose never moves 2 m at the Jackal's 1 m/s
  pose_jump_rad: 1.0
  prior: auto                 # the log's prior.tpmap when it has one
