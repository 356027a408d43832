#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "trial_list.hpp"

namespace tp::bench {

// What the results need to know about the config they came from; it travels in summary.json,
// so that bench-merge can write the same files without the config.
struct RowMeta {
  std::string name, label, planner, variant;
  PaperNumbers paper;
};

struct BenchMeta {
  std::string name, config_hash, commit, sweep;
  std::vector<std::string> variants;
  std::vector<RowMeta> rows;
  std::vector<MapDraw> maps;
  int pairs_per_map = 0;
  std::size_t total_trials = 0;  // of the whole protocol, every shard together
  double trial_time_limit_s = 0;
  Shard shard;

  static BenchMeta of(const BenchConfig& config, const std::string& commit, const Shard& shard);
};

nlohmann::json toJson(const PaperNumbers& paper);  // {success_pct, path_length_m {mean, sd}, ...}
nlohmann::json toJson(const BenchMeta& meta);
BenchMeta metaFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception

// What differs from one run of the same config to the next: where and when it ran, how long
// it took, with how many workers; summary.json keeps it under "run".
struct RunInfo {
  std::string config_file;
  std::string date;  // ISO 8601, UTC
  double wall_time_s = 0;
  int jobs = 1;
  nlohmann::json machine = nlohmann::json::object();  // hostname, cpu, cores, os
  std::vector<std::string> merged_from;               // bench-merge: the shard directories
};

nlohmann::json toJson(const RunInfo& run);
RunInfo runFromJson(const nlohmann::json& j);

// This machine: hostname, CPU model, logical cores, kernel (uname).
nlohmann::json machineInfo();
std::string isoDateUtc();

}  // namespace tp::bench
