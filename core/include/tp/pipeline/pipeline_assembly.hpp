#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "tp/config/pipeline_config.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/cost/edge_evaluator.hpp"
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
  std::unique_ptr<EdgeEvaluator> evaluator;  // prices and checks motion for every planner
  std::shared_ptr<PrimitiveSet> primitives;
  std::shared_ptr<GlobalPlanner> global_planner;
  std::shared_ptr<LocalRepairer> local_repairer;
  // Wall time of the assembly's steps in ms: "map_build" (the map source) and "cost_update"
  // (the first full rebuild of every cost layer), for the hosts' summaries.
  std::map<std::string, double> timing_ms;
};

// Builds the map from its source, computes every cost layer, makes every plugin and calls
// configure() on it. A plugin that throws is reported with the config position of its section;
// nothing is left half-built.
// `edit_map`, if given, changes the map after it is built and before the cost terms see it
// (e.g. a host overlaying soil labels from another source).
using MapEdit = std::function<void(TerrainMap&)>;
AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry,
                                   const MapEdit& edit_map = {});

// After the host changed map layers (and marked them dirty): recomputes the costs that depend on
// them, refreshes the evaluator, and returns what changed (for the repairer).
std::map<std::string, CellRegion> applyMapChanges(AssembledPipeline& pipeline);

}  // namespace tp
