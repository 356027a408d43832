#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp {

namespace {

PluginContext contextFor(const PipelineConfig& config, const PluginSlot& slot) {
  PluginContext c;
  c.instance_name = slot.name;
  c.params = slot.params;
  c.vehicle = config.vehicle;
  c.seed = config.seed;
  return c;
}

// Runs one plugin step; turns whatever it throws into an InputError that says which section.
template <class F>
auto guarded(const PluginSlot& slot, const char* step, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    throw PluginError(slot.where.str() + ": " + toString(slot.kind) + " '" + slot.name + "' (" +
                      slot.type + ") " + step + " failed: " + e.what());
  }
}

template <class T, class Context>
std::shared_ptr<T> makePlugin(const PluginRegistry& registry, const PluginSlot& slot,
                              const Context& context) {
  auto object = guarded(slot, "construction", [&] { return registry.create<T>(slot.type); });
  guarded(slot, "configure", [&] { object->configure(context); return 0; });
  return object;
}

}  // namespace

AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry) {
  AssembledPipeline p;
  p.map = std::make_unique<TerrainMap>(buildMap(config.map, config.seed));
  std::vector<CostTermInstance> terms;
  for (const auto& slot : config.cost_terms)
    terms.push_back({slot.name, slot.weight,
                     makePlugin<CostTerm>(registry, slot, contextFor(config, slot))});
  p.cost_model = CostModel(std::move(terms), *p.map);
  if (config.primitives)
    p.primitives = makePlugin<PrimitiveSet>(registry, *config.primitives,
                                            contextFor(config, *config.primitives));
  auto plannerContext = [&](const PluginSlot& slot) {
    PlannerContext c;
    static_cast<PluginContext&>(c) = contextFor(config, slot);
    c.map = p.map.get();
    c.primitives = p.primitives.get();
    return c;
  };
  if (config.global_planner)
    p.global_planner = makePlugin<GlobalPlanner>(registry, *config.global_planner,
                                                 plannerContext(*config.global_planner));
  if (config.local_repairer)
    p.local_repairer = makePlugin<LocalRepairer>(registry, *config.local_repairer,
                                                 plannerContext(*config.local_repairer));
  return p;
}

}  // namespace tp
