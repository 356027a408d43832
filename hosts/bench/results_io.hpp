#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench_meta.hpp"
#include "trial_row.hpp"

namespace tp::bench {

// The results of one run (or shard, or merge) of a bench.
struct Results {
  BenchMeta meta;
  RunInfo run;
  std::vector<TrialRow> rows;  // in trial order
  std::filesystem::path dir;   // where they were read from
};

// Writes trials.csv, trials.jsonl (the rows in full, what bench-merge reads), summary.json,
// summary.md, ompl.log and the plots into `dir`, rows in trial order whatever order they came
// in. Returns summary.json's content.
nlohmann::json writeResults(const std::filesystem::path& dir, const BenchMeta& meta,
                            const RunInfo& run, std::vector<TrialRow> rows);

// Reads summary.json and trials.jsonl back; InputError naming the file and line when they are
// missing or are not a bench's results.
Results readResults(const std::filesystem::path& dir);

// What differs between two results directories in trials.csv, trials.jsonl and summary.json,
// leaving out the run-specific fields (measured times, machine, date); empty when they agree.
std::vector<std::string> compareResults(const std::filesystem::path& a,
                                        const std::filesystem::path& b);

}  // namespace tp::bench
