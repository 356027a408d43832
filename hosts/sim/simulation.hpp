#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "judge.hpp"
#include "lidar_emulator.hpp"
#include "plan_snapshot.hpp"
#include "sim_settings.hpp"
#include "sim_world.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/geometry/pose.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp::sim {

// One control cycle of the vehicle as it was driven (the trajectory CSV).
struct TrajectorySample {
  double t = 0;
  Pose2 pose;
  double speed_mps = 0, curvature = 0;
  double z = 0, pitch = 0, roll = 0;  // settled on the true terrain
  double cross_track_m = 0;           // from the committed path
};

// The committed path after the seed and after every repair or re-seed (Figs. 7, 9, 11).
using PlanSnapshot = onboard::PlanSnapshot;

// What a closed-loop trial produced (summary.json; docs/simulation.md).
struct RunResult {
  Outcome outcome = Outcome::success;
  std::optional<Violation> failure;  // collision / attitude / immobilized: what and where
  std::string reason;                // planner_failed / timeout: why
  double path_length_m = 0;          // driven
  std::optional<double> path_cost;   // J of the driven path on the TRUE map; none if inadmissible
  double planning_cpu_ms = 0;        // seed + repairs + re-seeds + triggers + planner updates
  double sim_time_s = 0, wall_time_s = 0;
  int repairs = 0, reseeds = 0;
  std::map<std::string, int> repair_failures;  // why a triggered repair was not used, and how often
  // Per tick, ms: the planner's modules (TickResult timing_ms keys, "total" = the planner's own
  // tick) and the host's "lidar" (emulation) and "mapping" (clouds to the belief).
  std::map<std::string, std::vector<double>> tick_ms;
  std::optional<double> oracle_cost;
  bool feasible = false;
  bool oracle_run = false;
  std::vector<TrajectorySample> trajectory;
  std::vector<PlanSnapshot> plans;
  std::uint64_t seed = 0;
  Pose2 start, goal;
  // The planner's belief when the trial ended (costs included), for the figures.
  std::shared_ptr<TerrainMap> belief;
};

// Progress of a long run: sim time, distance to the goal.
using ProgressFn = std::function<void(double t, double to_goal_m, int repairs)>;

struct RunOptions {
  ProgressFn progress;
  // Non-empty: the run's sensor data (every LiDAR scan as PCD, the vehicle's pose each tick, the
  // soil sightings) is logged there (hosts/perception/sensor_log.hpp), so that a host can replay
  // it. The directory must not exist or be empty; it appears only once the run has ended.
  std::filesystem::path record_dir;
  nlohmann::json record_meta;  // what the log's manifest says about the run (config, seed, ...)
};

// The paper's evaluation loop (SPEC §6): a vehicle drives the TRUE world with the hybrid
// pipeline, which starts from the prior and learns the world through the emulated LiDAR and the
// mapping; a judge that sees only the truth decides how the trial ended.
class Simulation {
 public:
  // Builds the truth from the config's map source and the prior from it. Throws InputError.
  Simulation(const PipelineConfig& config, const PluginRegistry& registry);
  // The same on a true world the host made (a scenario, a real DEM with its obstacles).
  Simulation(const PipelineConfig& config, const PluginRegistry& registry, TerrainMap truth);
  ~Simulation();

  const SimWorld& world() const { return *world_; }
  const TerrainMap& prior() const { return prior_; }
  const SimSettings& settings() const { return settings_; }

  // A fresh pipeline on a copy of the prior for each run: runs are independent.
  RunResult run(const Pose2& start, const Pose2& goal, std::uint64_t seed,
                const ProgressFn& progress = {}) const;
  RunResult run(const Pose2& start, const Pose2& goal, std::uint64_t seed,
                const RunOptions& options) const;

 private:
  class Trial;
  const PipelineConfig* config_;
  const PluginRegistry* registry_;
  SimSettings settings_;
  std::unique_ptr<SimWorld> world_;
  TerrainMap prior_;
  std::unique_ptr<LidarEmulator> lidar_;
};

}  // namespace tp::sim
