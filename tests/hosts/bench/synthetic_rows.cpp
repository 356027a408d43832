#include "synthetic_rows.hpp"

namespace tp::test {

bench::BenchMeta syntheticMeta() {
  bench::BenchMeta m;
  m.name = "synthetic";
  m.config_hash = "0123456789abcdef";
  m.commit = "abc";
  bench::PaperNumbers paper;
  paper.success_pct = 64.7;
  paper.cpu_ms = std::vector<double>{47.2, 9.1};
  m.rows = {{"a", "Planner A", "a", "", paper}, {"b", "Planner B", "b", "", {}}};
  m.maps = {{0, 5, 0.03}};
  m.pairs_per_map = 3;
  m.total_trials = 6;
  m.trial_time_limit_s = 60;
  return m;
}

namespace {

bench::TrialRow row(std::size_t trial, const std::string& planner, const std::string& outcome,
                    double length, double cpu, std::optional<bool> feasible) {
  bench::TrialRow r;
  r.trial = trial;
  r.map = 0;
  r.map_seed = 5;
  r.pair = int(trial / 2);
  r.planner = planner;
  r.outcome = outcome;
  r.failure_reason = outcome == "success" ? "" : "why " + outcome;
  r.path_length_m = length;
  r.planning_cpu_ms = cpu;
  r.feasible = feasible;
  r.ticks = 10;
  r.tick_sum_ms = {{"total", 20.0}, {"fusion", 5.0}};
  return r;
}

}  // namespace

// Trials: pair 0 (a: 0, b: 1), pair 1 (a: 2, b: 3), pair 2 (a: 4, b: 5).
std::vector<bench::TrialRow> syntheticRows() {
  std::vector<bench::TrialRow> rows;
  bench::TrialRow a0 = row(0, "a", "success", 10, 2, true);
  a0.path_cost = 12, a0.oracle_cost = 10, a0.repair_ms = {1, 3};
  bench::TrialRow b1 = row(1, "b", "success", 14, 4, true);
  b1.path_cost = 15, b1.oracle_cost = 12, b1.repair_ms = {2};
  bench::TrialRow a2 = row(2, "a", "collision", 3, 6, true);
  a2.ticks = 5;
  a2.tick_sum_ms = {{"total", 10.0}};
  bench::TrialRow b3 = row(3, "b", "planner_failed", 0, 8, false);
  b3.ticks = 1;
  b3.tick_sum_ms = {{"total", 1.0}};
  // A crashed worker: no measurement, no verdict of its own (b's row of pair 2 has one).
  bench::TrialRow a4 = row(4, "a", "crash", 0, 0, std::nullopt);
  a4.ticks = 0;
  a4.tick_sum_ms = {};
  bench::TrialRow b5 = row(5, "b", "success", 20, 10, true);
  b5.path_cost = 22, b5.oracle_cost = 20;
  return {a0, b1, a2, b3, a4, b5};
}

}  // namespace tp::test
