#include "tp/pipeline/pipeline_assembly.hpp"

#include "tp/pipeline/plugin_factory.hpp"

namespace tp {

AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry,
                                   const MapEdit& edit_map) {
  AssembledPipeline p;
  p.map = std::make_unique<TerrainMap>(buildMap(config.map, config.seed));
  if (edit_map) edit_map(*p.map);
  std::vector<CostTermInstance> terms;
  for (const auto& slot : config.cost_terms) {
    auto term = makeConfiguredPlugin<CostTerm>(registry, slot, pluginContext(config, slot));
    const double fuse = slot.fuse_weight.value_or(term->layers().fuse_weight);
    terms.push_back({slot.name, slot.weight, fuse, std::move(term)});
  }
  const FusionParams fusion{config.cost_model.number("c_high"),
                            config.cost_model.number("unknown_cost")};
  p.cost_model = CostModel(std::move(terms), *p.map, fusion);
  p.cost_model.updateAll(*p.map);
  p.evaluator = std::make_unique<EdgeEvaluator>(
      *p.map, p.cost_model, config.vehicle,
      EdgeEvaluatorParams{int(config.cost_model.integer("quadrature_order"))});
  if (config.primitives)
    p.primitives = makeConfiguredPlugin<PrimitiveSet>(registry, *config.primitives,
                                                      pluginContext(config, *config.primitives));
  auto plannerContext = [&](const PluginSlot& slot) {
    PlannerContext c;
    static_cast<PluginContext&>(c) = pluginContext(config, slot);
    c.map = p.map.get();
    c.primitives = p.primitives.get();
    c.evaluator = p.evaluator.get();
    return c;
  };
  if (config.global_planner)
    p.global_planner = makeConfiguredPlugin<GlobalPlanner>(registry, *config.global_planner,
                                                           plannerContext(*config.global_planner));
  if (config.local_repairer)
    p.local_repairer = makeConfiguredPlugin<LocalRepairer>(registry, *config.local_repairer,
                                                           plannerContext(*config.local_repairer));
  return p;
}

std::map<std::string, CellRegion> applyMapChanges(AssembledPipeline& p) {
  auto changed = p.cost_model.update(*p.map);
  p.evaluator->onMapChanged(changed);
  return changed;
}

}  // namespace tp
