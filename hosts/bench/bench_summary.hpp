#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench_meta.hpp"
#include "trial_row.hpp"

namespace tp::bench {

// Mean and sample standard deviation (n - 1 in the denominator; 0 for one value).
struct Moments {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
Moments moments(const std::vector<double>& values);

// The per-planner statistics of summary.json's `planners` list, in the rows' order:
//   trials, successes, success_pct; feasible_trials and success_feasible_pct (successes among
//   the trials the oracle found feasible; a trial without an oracle verdict, e.g. a crashed
//   worker, takes the verdict of another row on the same map, pair and sweep variant);
//   path_length_m {mean, sd, n} over successes; cpu_ms {mean, sd, n} (planning CPU per trial)
//   over the trials that ran; repair_ms {p50, p99, n} over every tick a repair ran;
//   cost_ratio {mean, p95, n} = path_cost / oracle_cost over successes; failures by outcome;
//   tick_ms: mean per control tick after the seed's of each module (Table III), over `ticks`
//   such ticks; paper: the paper's numbers.
nlohmann::json plannerSummaries(const BenchMeta& meta, const std::vector<TrialRow>& rows);

// summary.json: the meta, the run, the planners.
nlohmann::json benchSummary(const BenchMeta& meta, const RunInfo& run,
                            const std::vector<TrialRow>& rows);

// Keys of summary.json that differ between runs of the same config (measured times, the
// machine, the date): removed at any depth by withoutRunSpecific, for comparisons.
const std::vector<std::string>& runSpecificSummaryFields();
nlohmann::json withoutRunSpecific(nlohmann::json j, const std::vector<std::string>& fields);

}  // namespace tp::bench
