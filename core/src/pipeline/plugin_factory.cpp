#include "tp/pipeline/plugin_factory.hpp"

namespace tp {

PluginContext pluginContext(const PipelineConfig& config, const PluginSlot& slot) {
  PluginContext c;
  c.instance_name = slot.name;
  c.params = slot.params;
  c.vehicle = config.vehicle;
  c.seed = config.seed;
  // Relative file parameters resolve against the file that declares the slot, which may be an
  // included one (docs/configuration.md).
  c.config_dir = slot.where.file.empty() ? config.file.parent_path()
                                         : std::filesystem::path(slot.where.file).parent_path();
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
