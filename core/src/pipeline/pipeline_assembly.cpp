#include "tp/pipeline/pipeline_assembly.hpp"

#include <algorithm>

#include <chrono>

#include "tp/pipeline/plugin_factory.hpp"

namespace tp {

AssembledPipeline assemblePipeline(const PipelineConfig& config, const PluginRegistry& registry,
                                   const MapEdit& edit_map) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  AssembledPipeline p;
  p.vehicle = config.vehicle;
  const auto t_map = Clock::now();
  p.map = std::make_unique<TerrainMap>(buildMap(config.map, config.seed));
  p.timing_ms["map_build"] = ms(t_map);
  if (edit_map) edit_map(*p.map);
  std::vector<CostTermInstance> terms;
  for (const auto& slot : config.cost_terms) {
    auto term = makeConfiguredPlugin<CostTerm>(registry, slot, pluginContext(config, slot));
    const double fuse = slot.fuse_weight.value_or(term->layers().fuse_weight);
    terms.push_back({slot.name, slot.weight, fuse, std::move(term)});
  }
  const FusionParams fusion{config.cost_model.number("c_high"),
                            config.cost_model.number("unknown_cost")};
  p.cost_model = std::make_unique<CostModel>(std::move(terms), *p.map, fusion);
  const auto t_cost = Clock::now();
  p.cost_model->updateAll(*p.map);
  p.timing_ms["cost_update"] = ms(t_cost);
  p.evaluator = std::make_unique<EdgeEvaluator>(
      *p.map, *p.cost_model, config.vehicle,
      EdgeEvaluatorParams{int(config.cost_model.integer("quadrature_order"))});
  if (config.primitives)
    p.primitives = makeConfiguredPlugin<PrimitiveSet>(registry, *config.primitives,
                                                      pluginContext(config, *config.primitives));
  if (config.global_planner)
    p.global_planner = makeConfiguredPlugin<GlobalPlanner>(
        registry, *config.global_planner, plannerContext(config, p, *config.global_planner));
  if (config.local_repairer)
    p.local_repairer = makeConfiguredPlugin<LocalRepairer>(
        registry, *config.local_repairer, plannerContext(config, p, *config.local_repairer));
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

std::map<std::string, CellRegion> applyMapChanges(AssembledPipeline& p,
                                                  std::map<std::string, double>* timing_ms) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const auto t0 = Clock::now();
  auto changed = p.cost_model->update(*p.map);
  p.evaluator->onMapChanged(changed);
  const auto t1 = Clock::now();
  const std::vector<CellRegion> regions = distinctRegions(changed);
  if (!regions.empty()) {
    if (p.global_planner) p.global_planner->onMapUpdate(regions);
    if (p.local_repairer) p.local_repairer->onMapUpdate(regions);
  }
  if (timing_ms) {
    (*timing_ms)["fusion"] = ms(t1 - t0);
    (*timing_ms)["planner_update"] = ms(Clock::now() - t1);
  }
  return changed;
}

std::vector<CellRegion> distinctRegions(const std::map<std::string, CellRegion>& changed) {
  std::vector<CellRegion> out;
  for (const auto& [layer, region] : changed)
    if (!region.empty() && std::find(out.begin(), out.end(), region) == out.end())
      out.push_back(region);
  return out;
}

}  // namespace tp
