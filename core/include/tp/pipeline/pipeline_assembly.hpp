#pragma once

#include <memory>

#include "tp/config/pipeline_config.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/plugins/global_planner.hpp"
#include "tp/plugins/local_repairer.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// Everything a config wires together, made and configured. The plugin objects keep their
// libraries loaded, so this may outlive the registry that made them.
struct AssembledPipeline {
  std::unique_ptr<TerrainMap> map;  // heap-held: planners keep a pointer to it
  CostModel cost_model;
  std::shared_ptr<PrimitiveSet> primitives;
  std::shared_ptr<GlobalPlanner> global_planner;
  std::shared_ptr<LocalRepairer> local_repairer;
};

// Builds the map from its source, makes every plugin and calls configure() on it. A plugin that
// throws is reported with the config position of its section; nothing is left half-built.
AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry);

}  // namespace tp
