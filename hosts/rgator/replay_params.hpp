#pragma once

#include <string>

#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::rgator {

// The `replay:` section: how `tplan replay` ticks a log and which sensor faults it reacts to
// (README.md). The mapping is the `mapping:` section, as in the simulator.
struct ReplayParams {
  // Ticks per second of log time; 0: the `simulation:` section's rate_hz, so that one config
  // drives the simulator and replays its logs alike.
  double rate_hz = 0.0;
  double map_update_hz = 0.0;  // deliveries of mapped changes to the planner; 0: simulation's
  // No usable cloud for longer than this (log time): the vehicle is commanded to stop and the
  // planner is not ticked, until a cloud arrives again.
  double stale_cloud_timeout_s = 1.0;
  // Consecutive poses farther apart than this (or turned by more than pose_jump_rad) are a
  // jump (a localisation reset): reported, and the planner re-seeds from the new pose.
  double pose_jump_m = 2.0;
  double pose_jump_rad = 1.0;
  // The planner's prior: "log" the prior the log carries (a simulator's log does), "map" the
  // config's map: source, "auto" the log's when it has one, else the map source.
  std::string prior = "auto";

  static const ParamSchema& schema();
  static ReplayParams fromParams(const ParamValues& v);
};

}  // namespace tp::rgator
