#include "replay_params.hpp"

namespace tp::rgator {

const ParamSchema& ReplayParams::schema() {
  const ReplayParams d;
  static const ParamSchema s{
      numberParam("rate_hz", d.rate_hz, "Hz", 0.0, 10000.0,
                  "planner ticks per second of log time; 0 = simulation.rate_hz"),
      numberParam("map_update_hz", d.map_update_hz, "Hz", 0.0, 10000.0,
                  "how often mapped changes are handed to the planner; 0 = "
                  "simulation.map_update_hz"),
      numberParam("stale_cloud_timeout_s", d.stale_cloud_timeout_s, "s", 0.001, 3600.0,
                  "no usable LiDAR cloud for longer than this: command a stop and pause planning "
                  "until clouds return"),
      numberParam("pose_jump_m", d.pose_jump_m, "m", 0.001, 1e6,
                  "consecutive poses farther apart than this are a jump: reported, and the "
                  "planner re-seeds from the new pose instead of splicing from the old one"),
      numberParam("pose_jump_rad", d.pose_jump_rad, "rad", 0.001, 3.15,
                  "consecutive poses whose heading differs by more than this are a jump"),
      stringParam("prior", d.prior,
                  "the planner's prior: the log's (a simulator log carries one), the config's "
                  "map: source, or auto (the log's when it has one)",
                  {"auto", "log", "map"}),
  };
  return s;
}

ReplayParams ReplayParams::fromParams(const ParamValues& v) {
  ReplayParams p;
  p.rate_hz = v.number("rate_hz");
  p.map_update_hz = v.number("map_update_hz");
  p.stale_cloud_timeout_s = v.number("stale_cloud_timeout_s");
  p.pose_jump_m = v.number("pose_jump_m");
  p.pose_jump_rad = v.number("pose_jump_rad");
  p.prior = v.string("prior");
  return p;
}

}  // namespace tp::rgator
