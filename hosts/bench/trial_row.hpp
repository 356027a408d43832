#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "simulation.hpp"
#include "tp/geometry/pose.hpp"
#include "trial_list.hpp"

namespace tp::bench {

// What one trial produced: a line of trials.csv and trials.jsonl. `outcome` is the judge's
// (success, collision, attitude, immobilized, timeout, planner_failed) or the bench's own:
// `crash` (the worker died or exited without a result) and `timeout` (the worker ran past the
// trial's wall-clock limit and was killed).
struct TrialRow {
  std::size_t trial = 0;
  int map = 0;
  std::uint64_t map_seed = 0;
  double obstacle_density = 0;
  int pair = 0;
  std::string planner;  // the row's name
  std::uint64_t run_seed = 0;
  Pose2 start, goal;
  std::string outcome, failure_reason;
  double path_length_m = 0;
  std::optional<double> path_cost;
  double planning_cpu_ms = 0;
  int repairs = 0, reseeds = 0;
  double tick_p99_ms = 0;
  std::optional<double> oracle_cost;
  std::optional<bool> feasible;  // none: the oracle did not run (off, or the worker died)
  double sim_time_s = 0, wall_time_s = 0;
  std::size_t ticks = 0;                      // control ticks, the seed's included
  std::vector<double> repair_ms;              // the repairer's time in each tick it ran
  std::map<std::string, double> tick_sum_ms;  // per module over the ticks after the seed's
                                              // (Table III)

  bool success() const { return outcome == "success"; }
  // The closed loop ran and measured something (not a worker the bench had to give up on).
  bool ran() const { return ticks > 0; }
  std::optional<double> costRatio() const;  // path_cost / oracle_cost of a success
};

// The fields that are measured wall-clock times: they differ from run to run, every other
// field is the same for the same config, bit for bit.
const std::vector<std::string>& measuredRowFields();

nlohmann::json toJson(const TrialRow& row);
TrialRow rowFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception

// The row of a finished closed-loop run.
TrialRow rowFromRun(const TrialSpec& trial, const std::string& planner, const sim::RunResult& r);
// A trial the bench recorded without a result: `crash` or `timeout`, and why.
TrialRow failedRow(const TrialSpec& trial, const std::string& planner, const std::string& outcome,
                   const std::string& reason);

// trials.csv: the header names the columns; measured columns are planning_cpu_ms, tick_p99_ms
// and wall_time_s. Doubles are printed exactly (%.17g), text quoted as RFC 4180 says.
std::string csvHeader();
std::string csvLine(const TrialRow& row);

}  // namespace tp::bench
