#include "tp/pipeline/plugin_factory.hpp"

namespace tp {

PluginContext pluginContext(const PipelineConfig& config, const PluginSlot& slot) {
  PluginContext c;
  c.instance_name = slot.name;
  c.params = slot.params;
  c.vehicle = config.vehicle;
  c.seed = config.seed;
  c.config_dir = config.file.parent_path();
  return c;
}

void rethrowForSlot(const PluginSlot& slot, const char* step) {
  const std::string where = slot.where.str() + ": " + toString(slot.kind) + " '" + slot.name +
                            "' (" + slot.type + ") " + step + " failed: ";
  try {
    throw;
  } catch (const std::exception& e) {
    throw PluginError(where + e.what());
  } catch (...) {
    throw PluginError(where + "a non-standard exception");
  }
}

}  // namespace tp
