#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench_config.hpp"
#include "trial_list.hpp"
#include "trial_row.hpp"
#include "worker_pool.hpp"

namespace tp::bench {

struct BenchRunOptions {
  std::filesystem::path config;  // the bench file, as given
  std::filesystem::path out;     // the results directory (replaced atomically)
  Shard shard;
  int jobs = 1;
  std::filesystem::path tplan;  // the program the workers run: `tplan bench ... --trial ...`
  std::string commit;
  bool quiet = false;
};

// The parent of a bench: draws the maps and the start-goal pairs, runs every trial of its
// shard in a worker process of its own (`tplan bench CONFIG --trial MAP:PAIR:PLANNER --poses
// ... --worker-out DIR --config-hash H`: a worker that finds the config changed since the run
// started refuses, and the trial is a `crash` saying so), `jobs` at a time, records a worker that
// dies as `crash` and one past the trial's wall-clock limit as `timeout`, and writes the results
// into `out`, which appears complete or not at all. Returns summary.json. The row of a trial whose
// worker ended with `exit`: the one it wrote into `dir`/row.json, or `timeout` (killed at the
// limit), or `crash` (killed by a signal, a non-zero exit, no row), the reason ending with the last
// line of its stderr.
TrialRow workerRow(const std::string& planner, const TrialSpec& trial, const WorkerExit& exit,
                   const std::filesystem::path& dir);

nlohmann::json runBench(const BenchConfig& bench, const PluginRegistry& registry,
                        const BenchRunOptions& options);

}  // namespace tp::bench
