#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "bench_config.hpp"
#include "trial_list.hpp"
#include "trial_row.hpp"

namespace tp::bench {

// The trial `key` names: its map, its pair (drawn on the map's truth unless `poses` are
// given, as the parent passes them to its workers) and its sensors' seed.
TrialSpec trialFor(const BenchConfig& bench, const TrialKey& key, const PluginRegistry& registry,
                   const std::optional<PosePair>& poses = std::nullopt);

// What a trial writes into its run directory besides summary.json and trajectory.csv.
enum class RunFiles {
  summary,     // summary.json, trajectory.csv
  with_views,  // and the figures and the viewer's data, as `tplan run --out` writes them
};

// One trial closed loop through the simulator, in this process. With `run_dir` (which must
// exist) it also writes the run's files there.
TrialRow runTrial(const BenchConfig& bench, const TrialSpec& trial, const PluginRegistry& registry,
                  const std::string& commit, const std::filesystem::path& run_dir = {},
                  RunFiles files = RunFiles::summary);

// "x,y,yaw,x,y,yaw" with every double exact, and back (InputError when malformed).
std::string posesText(const PosePair& p);
PosePair parsePoses(const std::string& text);

}  // namespace tp::bench
