#include "tp/pipeline/pipeline_assembly.hpp"

#include <algorithm>

#include "tp/pipeline/plugin_factory.hpp"
#include "tp/plan/stopwatch.hpp"

namespace tp {

namespace {

// Everything after the map: cost terms, the fused raster, the evaluator and the plugins.
void assembleOn(AssembledPipeline& p, const PipelineConfig& config,
                const PluginRegistry& registry) {
  p.vehicle = config.vehicle;
  std::vector<CostTermInstance> terms;
  for (const auto& slot : config.cost_terms) {
    auto term = makeConfiguredPlugin<CostTerm>(registry, slot, pluginContext(config, slot));
    const double fuse = slot.fuse_weight.value_or(term->layers().fuse_weight);
    terms.push_back({slot.name, slot.weight, fuse, std::move(term)});
  }
  const FusionParams fusion{config.cost_model.number("c_high"),
                            config.cost_model.number("unknown_cost")};
  p.cost_model = std::make_unique<CostModel>(std::move(terms), *p.map, fusion);
  const auto t_cost = SteadyClock::now();
  p.cost_model->updateAll(*p.map);
  p.timing_ms["cost_update"] = msSince(t_cost);
  p.evaluator = std::make_unique<EdgeEvaluator>(
      *p.map, *p.cost_model, config.vehicle,
      EdgeEvaluatorParams{int(config.cost_model.integer("quadrature_order")),
                          config.cost_model.number("clearance_m")});
  if (config.primitives)
    p.primitives = makeConfiguredPlugin<PrimitiveSet>(registry, *config.primitives,
                                                      pluginContext(config, *config.primitives));
  if (config.global_planner)
    p.global_planner = makeConfiguredPlugin<GlobalPlanner>(
        registry, *config.global_planner, plannerContext(config, p, *config.global_planner));
  if (config.local_repairer)
    p.local_repairer = makeConfiguredPlugin<LocalRepairer>(
        registry, *config.local_repairer, plannerContext(config, p, *config.local_repairer));
}

// A plugin whose onMapUpdate threw holds a state that no longer matches the map: the caller
// must not plan with it, so the failure names it and goes up as a PluginError.
template <class Plugin>
void notify(Plugin& plugin, const std::vector<CellRegion>& regions, const char* what) {
  try {
    plugin.onMapUpdate(regions);
  } catch (const std::exception& e) {
    throw PluginError(std::string("the ") + what + "'s onMapUpdate failed: " + e.what());
  } catch (...) {
    throw PluginError(std::string("the ") + what +
                      "'s onMapUpdate failed: a non-standard exception");
  }
}

}  // namespace

AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry,
                                   const MapEdit& edit_map) {
  AssembledPipeline p;
  const auto t_map = SteadyClock::now();
  p.map = std::make_unique<TerrainMap>(buildMap(config.map, config.seed));
  p.timing_ms["map_build"] = msSince(t_map);
  if (edit_map) edit_map(*p.map);
  assembleOn(p, config, registry);
  return p;
}

AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry,
                                   TerrainMap map) {
  AssembledPipeline p;
  p.map = std::make_unique<TerrainMap>(std::move(map));
  assembleOn(p, config, registry);
  return p;
}

PlannerContext plannerContext(const PipelineConfig& config, const AssembledPipeline& p,
                              const PluginSlot& slot) {
  PlannerContext c;
  static_cast<PluginContext&>(c) = pluginContext(config, slot);
  c.map = p.map.get();
  c.primitives = p.primitives.get();
  c.evaluator = p.evaluator.get();
  return c;
}

RegionChanges applyMapChanges(AssembledPipeline& p, std::map<std::string, double>* timing_ms) {
  const auto t0 = SteadyClock::now();
  auto changed = p.cost_model->update(*p.map);
  p.evaluator->onMapChanged(changed);
  const double fusion_ms = msSince(t0);
  const auto t1 = SteadyClock::now();
  const std::vector<CellRegion> regions = distinctRegions(changed);
  double global_ms = 0.0, repairer_ms = 0.0;
  if (!regions.empty()) {
    if (p.global_planner) notify(*p.global_planner, regions, "global planner");
    global_ms = msSince(t1);
    const auto t2 = SteadyClock::now();
    if (p.local_repairer) notify(*p.local_repairer, regions, "local repairer");
    repairer_ms = msSince(t2);
  }
  if (timing_ms) {
    (*timing_ms)["fusion"] = fusion_ms;
    (*timing_ms)["planner_update"] = global_ms + repairer_ms;
    (*timing_ms)["global_planner_update"] = global_ms;
    (*timing_ms)["repairer_update"] = repairer_ms;
  }
  return changed;
}

std::vector<CellRegion> distinctRegions(const RegionChanges& changed) {
  RegionSet all;
  for (const auto& [layer, regions] : changed) all.add(regions);
  return all.regions();
}

}  // namespace tp
