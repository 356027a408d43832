#pragma once

#include <vector>

#include "judge.hpp"
#include "lidar_params.hpp"
#include "mapping_params.hpp"
#include "path_follower.hpp"
#include "prior_map.hpp"
#include "simulation_params.hpp"
#include "tp/config/pipeline_config.hpp"
#include "world_params.hpp"

namespace tp::sim {

// The config sections the simulator adds to a pipeline config: world:, prior:, lidar:,
// mapping:, follower:, judge:, simulation: (docs/simulation.md).
const std::vector<ConfigSection>& simSections();

// Every simulator section of a loaded config, converted.
struct SimSettings {
  WorldParams world;
  PriorParams prior;
  LidarParams lidar;
  perception::MappingParams mapping;
  FollowerParams follower;
  JudgeParams judge;
  SimulationParams simulation;

  static SimSettings fromConfig(const PipelineConfig& config);
};

}  // namespace tp::sim
