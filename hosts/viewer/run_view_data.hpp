#pragma once

#include <filesystem>

#include "simulation.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/vehicle.hpp"

namespace tp::viewer {

// What a run's view data is made of: the maps (the truth, the prior the planner started from,
// its belief at the end) and the trial.
struct RunViewInputs {
  const TerrainMap* truth = nullptr;   // needs elevation, soil_label, occupancy; true_k_* optional
  const TerrainMap* prior = nullptr;   // optional
  const TerrainMap* belief = nullptr;  // optional (RunResult::belief)
  const sim::RunResult* run = nullptr;
  Vehicle vehicle;
  double rate_hz = 100.0;  // the loop's tick rate: tick i is at t = i / rate_hz
  int max_side = 0;        // 0: kMaxStoredSide
};

// Writes `run_dir`/view/ (manifest.json, layers/*.u16|u8, paths.json, ticks.json: the format
// of docs/viewer.md) beside the run's summary.json and trajectory.csv, which it refers to.
void writeRunViewData(const RunViewInputs& in, const std::filesystem::path& run_dir);

// The same for a finished simulation: its truth and prior, the run's belief.
void writeRunViewData(const sim::Simulation& sim, const sim::RunResult& r, const Vehicle& vehicle,
                      const std::filesystem::path& run_dir);

}  // namespace tp::viewer
