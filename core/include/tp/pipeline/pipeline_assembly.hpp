#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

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
  Vehicle vehicle;
  std::unique_ptr<TerrainMap> map;  // heap-held: planners keep a pointer to it
  // Heap-held like the map: the evaluator and the planners point at it, and a pipeline is moved.
  std::unique_ptr<CostModel> cost_model;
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
// The same on a map the host made (the simulator's prior, or the true world for its oracle)
// instead of the config's map source.
AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry,
                                   TerrainMap map);

// The context a planner or repairer of `slot` is configured with: its parameters and the
// pipeline's map, primitives and evaluator (for a host that makes a second instance).
PlannerContext plannerContext(const PipelineConfig& config, const AssembledPipeline& pipeline,
                              const PluginSlot& slot);

// After the host changed map layers (and marked them dirty): recomputes the costs that depend on
// them, refreshes the evaluator, tells the global planner and the repairer (onMapUpdate with
// the distinct changed regions, which include the inputs pose terms read), and returns what
// changed per layer.
// `timing_ms`, if given, receives "fusion" (cost model and evaluator) and "planner_update"
// (the plugins' onMapUpdate; also split into "global_planner_update" and "repairer_update"),
// in ms.
RegionChanges applyMapChanges(AssembledPipeline& pipeline,
                              std::map<std::string, double>* timing_ms = nullptr);

// The rectangles of a per-layer change set, as one disjoint cover of every layer's.
std::vector<CellRegion> distinctRegions(const RegionChanges& changed);

}  // namespace tp
