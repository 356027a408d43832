#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "replay.hpp"

namespace tp::rgator {

// The fields of summary.json whose values are wall-clock times (they differ from run to run).
const std::vector<std::string>& measuredReplayFields();

// summary.json of a replay: the fields of `tplan run`'s where they apply (outcome,
// failure_where, path_length_m, planning_cpu_ms, wall_time_s, repairs, reseeds,
// repairs_per_100m, repair_failures, tick_ms with its modules, start, goal, commit), the log
// time instead of the simulated one, and the replay's own: clouds (counts, ingestion ms),
// faults, events, where the prior came from.
nlohmann::json replaySummary(const ReplayResult& r, const ReplayLog& log,
                             const std::string& commit);

// The committed path over time: every snapshot (seed, repair, re-seed) with its poses.
nlohmann::json plansJson(const ReplayResult& r);

// One row per tick: t_s, x_m, y_m, yaw_rad, command (drive/stop), action.
void writeTicksCsv(const ReplayResult& r, const std::filesystem::path& file);

// summary.json, plans.json, ticks.csv and the pictures (plans.png over the final belief with
// the poses driven, prior_elevation.png, mapped_elevation.png) into `dir`.
void writeReplayOutputs(const ReplayResult& r, const ReplayLog& log, const std::string& commit,
                        const std::filesystem::path& dir);

}  // namespace tp::rgator
