#include "tp/motion/configured_primitive_set.hpp"

#include "tp/pipeline/plugin_factory.hpp"

namespace tp {

std::shared_ptr<PrimitiveSet> makeConfiguredPrimitiveSet(const PipelineConfig& config,
                                                         const PluginRegistry& registry) {
  if (!config.primitives)
    throw InputError(config.file.string() +
                     ": no primitives: section; give one, e.g. primitives: {type: dubins}");
  const PluginSlot& slot = *config.primitives;
  return makeConfiguredPlugin<PrimitiveSet>(registry, slot, pluginContext(config, slot));
}

}  // namespace tp
