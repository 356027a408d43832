#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "map_events.hpp"
#include "resident_memory.hpp"

namespace tp::soak {

// A long simulated patrol (tests/soak/README.md): the hybrid pipeline ticked at 100 Hz while
// the simulator's follower and kinematics drive the vehicle around the patrol's goals and
// MapEvents changes the map under it.
struct SoakOptions {
  std::filesystem::path config;  // the soak's world and pipeline (tests/soak/soak.yaml)
  long ticks = 1000000;
  std::uint64_t seed = 11;   // the config's seed (map, planner) and the events' stream
  long warmup_ticks = -1;    // -1: a tenth of the run, at least 5000 ticks
  long sample_every = 1000;  // ticks between resident-memory samples
  // Allowed growth after the warm-up of resident memory (plus ASan's quarantine under ASan) and
  // of the heap in use.
  long bound_kib = 32 * 1024;
  double stall_s = 120.0;      // no goal reached for this long (simulated): the run fails
  long progress_every = 0;     // ticks between progress lines on stderr (0: none)
  std::string samples_csv;     // non-empty: the memory samples are written there at the end
  bool unwrapped_yaw = false;  // hand the pipeline the odometry's unwrapped yaw, as hosts/sim does
  EventParams events;
};

struct SoakReport {
  long ticks = 0;
  double sim_time_s = 0;
  long goals_reached = 0, seeds = 0, repairs = 0, reseeds = 0, backtracks = 0;
  long repairing_ticks = 0;  // ticks on which a repair went on into the next tick
  long map_changes = 0, blockers_added = 0, blockers_removed = 0, placements_skipped = 0;
  long collisions = 0;           // episodes of the body overlapping a post
  long safe_stops = 0;           // the planner found no way out (walled in): waits, asks again
  long unexpected_stops = 0;     // any other stop of the pipeline
  long progress_mismatches = 0;  // episodes of the pipeline's progress > 0.5 m from the vehicle
  double progress_offset_max_m = 0;
  double cross_track_max_m = 0;          // the follower's largest distance from the committed path
  ResidentMemoryLog::Figures rss, heap;  // resident memory and the heap in use
  long rss_peak_kib = 0;                 // getrusage: the whole process, assembly included
  long warmup_ticks = 0, rss_samples = 0;
  long bound_kib = 0;       // on resident growth: the asked bound + the quarantine allowance
  long heap_bound_kib = 0;  // on heap growth: the asked bound
  bool asan = false;
  long quarantine_allowance_kib = 0;
  double wall_s = 0, tick_ms_mean = 0, tick_ms_max = 0;
  std::string digest;   // of the vehicle's poses: equal for equal seeds, bit for bit
  std::string failure;  // why the run ended early or broke a bound; empty when it passed
  std::string first_collision, first_safe_stop, first_unexpected_stop, first_progress_mismatch;
};

// Runs the soak; an unexpected stop of the pipeline, a collision, a stall (which ends the run)
// or resident growth beyond the bound fill `failure`. Throws InputError on a bad config.
SoakReport runSoak(const SoakOptions& options);

nlohmann::ordered_json toJson(const SoakReport& r);

}  // namespace tp::soak
