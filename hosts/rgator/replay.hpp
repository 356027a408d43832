#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mapping_params.hpp"
#include "onboard_record.hpp"
#include "replay_log.hpp"
#include "replay_params.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp::rgator {

// The config sections a replay reads: `replay:` beside the simulator's (whose `mapping:` and
// `simulation:` it shares), for loadPipelineConfig.
const ConfigSection& replaySection();

// Everything a replay takes from a loaded config.
struct ReplaySettings {
  ReplayParams replay;
  perception::MappingParams mapping;
  double rate_hz = 100, map_update_hz = 2;  // resolved: replay's, else simulation's

  // The config must have been loaded with replaySection() and the simulator's sections.
  static ReplaySettings fromConfig(const PipelineConfig& config);
};

// Something the replay noticed about its inputs (a sensor fault, a stop, a skipped cloud).
struct ReplayEvent {
  double t = 0;        // log time of the tick that noticed it
  std::string kind;    // stale_clouds, clouds_resumed, pose_jump, bad_cloud, empty_cloud,
                       // non_finite_points
  std::string detail;  // one line, naming the file and stamp
};

// The vehicle's state at one tick as the replay commanded it.
struct ReplayTick {
  double t = 0;
  Pose2 pose;
  bool stop = false;   // commanded to stop (stale clouds) or the pipeline stopped
  std::string action;  // HybridAction of the tick; "paused" while stopped for stale clouds
};

struct CloudCounts {
  std::size_t delivered = 0, integrated = 0, bad = 0, empty = 0;
  std::size_t points = 0, non_finite = 0;  // of the integrated clouds; non_finite were dropped
  std::vector<double> ingest_ms;           // per integrated cloud: load + mapping
};

struct ReplayResult {
  std::string outcome = "completed";  // completed (the log ended) or planner_failed
  std::string reason;
  onboard::OnboardRecord record;  // plans, repairs, per-tick figures
  std::vector<ReplayEvent> events;
  std::vector<ReplayTick> ticks;
  CloudCounts clouds;
  int pose_jumps = 0, stale_stops = 0;
  double stopped_s = 0;      // log time commanded to stop for stale clouds
  double path_length_m = 0;  // along the logged poses the ticks used
  double log_time_s = 0, wall_time_s = 0;
  // Set when the run forgot its older figures (ReplayRun::forgetBefore): ticks, timings and
  // plans cover only what came after it; the counts cover the whole run.
  std::optional<double> forgotten_before_s;
  std::size_t events_forgotten = 0;  // dropped from the front of events
  Pose2 start, goal;
  std::string prior;  // where the prior came from: "log" or "map"
  std::shared_ptr<const TerrainMap> prior_map, belief;
};

struct ReplayOptions {
  bool realtime = false;  // pace the ticks to wall time
};

// Runs the config's pipeline on a log's inputs (README.md): the clouds and soil sightings
// stamped up to a tick are mapped before it, the changes are delivered at map_update_hz, and
// the planner ticks at rate_hz in log time with the last pose logged before the tick. With the
// log of a simulator run (its prior, rates, start and goal in the log) that is the very
// sequence of calls the simulator made, so the plans come out the same, bit for bit.
class Replay {
 public:
  Replay(const PipelineConfig& config, const PluginRegistry& registry, ReplayLog log);

  // Throws InputError for a log without a goal when the config has none, a prior the log
  // lacks (replay.prior: log), or a config the pipeline cannot be assembled from.
  ReplayResult run(const ReplayOptions& options = {});

 private:
  const PipelineConfig* config_;
  const PluginRegistry* registry_;
  ReplaySettings settings_;
  ReplayLog log_;
};

}  // namespace tp::rgator
