#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tp/config/pipeline_config.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::bench {

// The `maps:` section: `count` synthetic worlds, map i generated from seed `seed + i`, each
// with an obstacle density drawn uniformly in `obstacle_density` from its seed.
struct MapsSpec {
  int count = 1;
  std::uint64_t seed = 1;
  int cells_x = 1024, cells_y = 1024;
  double resolution_m = 0.1;
  double density_min = 0.02, density_max = 0.06;
  SourceMark where;  // the section, for the map fields the bench writes into each config

  static const ParamSchema& schema();
  static MapsSpec fromParams(const ParamValues& values);  // InputError: density range reversed
};

// The `pairs:` section: start-goal pairs per map, drawn from the map's seed.
struct PairsSpec {
  int per_map = 1;
  double min_distance_m = 75, max_distance_m = 100;
  double margin_m = 5;  // start and goal keep this far from the map's edge
  int max_attempts = 100000;

  static const ParamSchema& schema();
  static PairsSpec fromParams(const ParamValues& values);  // InputError: distances reversed
};

// The `trial:` section: the worker process's wall-clock limit, past which it is killed.
struct TrialLimits {
  double time_limit_s = 600;

  static const ParamSchema& schema();
  static TrialLimits fromParams(const ParamValues& values);
};

// The `output:` section: which trials keep runs/<trial>/ (summary.json, trajectory.csv).
struct OutputSpec {
  std::string runs = "all";  // all | failures | none

  static const ParamSchema& schema();
  static OutputSpec fromParams(const ParamValues& values);
};

// A planner's numbers in the paper's Table II (shown beside ours); absent when not given.
struct PaperNumbers {
  std::optional<double> success_pct;
  std::optional<std::vector<double>> path_length_m;  // mean, sd
  std::optional<std::vector<double>> cpu_ms;         // mean, sd

  static const ParamSchema& schema();
  static PaperNumbers fromParams(const ParamValues& values);
};

// One row of the results: a planner of `planners:`, in one variant of `sweep:`.
struct RowSpec {
  std::string name;  // "planner" or "planner@variant": the PLANNER of --trial and of runs/
  std::string label, planner, variant;
  PaperNumbers paper;
  PipelineConfig config;  // overrides applied; the bench sets map, seed, start and goal per trial
};

// A bench config file (docs/benchmarking.md), read with the pipeline config's machinery so
// that every problem is reported at once with FILE:LINE:COLUMN.
struct BenchConfig {
  std::filesystem::path file;
  std::string name;
  PipelineConfig base;  // draws the start-goal pairs: the same trials for every row
  MapsSpec maps;
  PairsSpec pairs;
  TrialLimits trial;
  OutputSpec output;
  std::string sweep;  // the sweep's name, "" without one
  std::vector<std::string> variants;
  std::vector<RowSpec> rows;  // variant-major, planners in file order
  std::string hash;           // of everything that decides the trials' results

  const RowSpec* findRow(const std::string& name) const;
  std::size_t trialCount() const {
    return std::size_t(maps.count) * std::size_t(pairs.per_map) * rows.size();
  }
};

// Reads and checks `file`; every row's pipeline config is loaded through loadPipelineConfig
// (with the simulator's sections) and its overrides applied. Throws InputError.
BenchConfig loadBenchConfig(const std::filesystem::path& file, PluginRegistry& registry);

}  // namespace tp::bench
