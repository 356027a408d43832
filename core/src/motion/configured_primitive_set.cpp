#include "tp/motion/configured_primitive_set.hpp"

namespace tp {

std::shared_ptr<PrimitiveSet> makeConfiguredPrimitiveSet(const PipelineConfig& config,
                                                         const PluginRegistry& registry) {
  if (!config.primitives)
    throw InputError(config.file.string() +
                     ": no primitives: section; give one, e.g. primitives: {type: dubins}");
  const PluginSlot& slot = *config.primitives;
  auto fail = [&](const char* step, const std::exception& e) {
    return PluginError(slot.where.str() + ": primitive_set '" + slot.name + "' (" + slot.type +
                       ") " + step + " failed: " + e.what());
  };
  std::shared_ptr<PrimitiveSet> set;
  try {
    set = registry.create<PrimitiveSet>(slot.type);
  } catch (const std::exception& e) {
    throw fail("construction", e);
  }
  PluginContext c;
  c.instance_name = slot.name;
  c.params = slot.params;
  c.vehicle = config.vehicle;
  c.seed = config.seed;
  c.config_dir = config.file.parent_path();
  try {
    set->configure(c);
  } catch (const std::exception& e) {
    throw fail("configure", e);
  }
  return set;
}

}  // namespace tp
