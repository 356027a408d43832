#pragma once

#include <memory>

#include "tp/config/pipeline_config.hpp"
#include "tp/plugins/plugin_registry.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// The primitive set a pipeline config names, made and configured as assemblePipeline() would,
// without building the map (tplan steer and tplan primitives need only the motion model).
// Throws InputError when the config has no primitives: section, and PluginError (naming the
// section's position) when the plugin cannot be made or its configure() throws.
std::shared_ptr<PrimitiveSet> makeConfiguredPrimitiveSet(const PipelineConfig& config,
                                                         const PluginRegistry& registry);

}  // namespace tp
