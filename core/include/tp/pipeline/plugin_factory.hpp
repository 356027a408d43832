#pragma once

#include <memory>

#include "tp/config/pipeline_config.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {

// The context a plugin of `slot` is configured with: its validated parameters, the vehicle,
// the seed and the config's directory.
PluginContext pluginContext(const PipelineConfig& config, const PluginSlot& slot);

// Runs one step of making a plugin; whatever it throws becomes a PluginError that names the
// config section ("config.yaml:9:5: cost_term 'slope' (slope) configure failed: ...").
[[noreturn]] void rethrowForSlot(const PluginSlot& slot, const char* step);

// Makes the plugin a slot names and configures it with `context`; every failure names the
// section's position.
template <class T, class Context>
std::shared_ptr<T> makeConfiguredPlugin(const PluginRegistry& registry, const PluginSlot& slot,
                                        const Context& context) {
  std::shared_ptr<T> object;
  try {
    object = registry.create<T>(slot.type);
  } catch (...) {
    rethrowForSlot(slot, "construction");
  }
  try {
    object->configure(context);
  } catch (...) {
    rethrowForSlot(slot, "configure");
  }
  return object;
}

}  // namespace tp
