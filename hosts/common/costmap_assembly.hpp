#pragma once

#include <functional>
#include <memory>

#include "tp/config/pipeline_config.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::hosts {

// The half of a pipeline that a cost map needs: the map and its cost model (no primitives, no
// planners). Unlike tp::assemblePipeline(), the host may change the map between building it and
// making the cost model, which checks at construction that the map provides every layer its
// terms read; a soil layer overlaid afterwards would come too late.
struct CostedMap {
  std::unique_ptr<TerrainMap> map;
  CostModel cost_model;
};

using MapEdit = std::function<void(TerrainMap&)>;

// Builds the map from its source, applies `edit` (if any), then makes and configures every cost
// term as assemblePipeline() does: a plugin that throws is reported as a PluginError with the
// position of its config section.
CostedMap assembleCostedMap(const PipelineConfig& config, const PluginRegistry& registry,
                            const MapEdit& edit = {});

}  // namespace tp::hosts
