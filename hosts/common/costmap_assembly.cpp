#include "costmap_assembly.hpp"

#include "tp/plugins/cost_term.hpp"

namespace tp::hosts {

namespace {

// The same context and error wording as tp::assemblePipeline(), so that a bad plugin reads the
// same in `tplan run` and `tplan costmap`.
std::shared_ptr<CostTerm> makeCostTerm(const PipelineConfig& config,
                                       const PluginRegistry& registry, const PluginSlot& slot) {
  auto fail = [&](const char* step, const std::exception& e) {
    return PluginError(slot.where.str() + ": " + toString(slot.kind) + " '" + slot.name + "' (" +
                       slot.type + ") " + step + " failed: " + e.what());
  };
  std::shared_ptr<CostTerm> term;
  try {
    term = registry.create<CostTerm>(slot.type);
  } catch (const std::exception& e) {
    throw fail("construction", e);
  }
  PluginContext context;
  context.instance_name = slot.name;
  context.params = slot.params;
  context.vehicle = config.vehicle;
  context.seed = config.seed;
  context.config_dir = config.file.parent_path();
  try {
    term->configure(context);
  } catch (const std::exception& e) {
    throw fail("configure", e);
  }
  return term;
}

}  // namespace

CostedMap assembleCostedMap(const PipelineConfig& config, const PluginRegistry& registry,
                            const MapEdit& edit) {
  CostedMap out;
  out.map = std::make_unique<TerrainMap>(buildMap(config.map, config.seed));
  if (edit) edit(*out.map);
  std::vector<CostTermInstance> terms;
  for (const auto& slot : config.cost_terms) {
    auto term = makeCostTerm(config, registry, slot);
    const double fuse = slot.fuse_weight.value_or(term->layers().fuse_weight);
    terms.push_back({slot.name, slot.weight, fuse, std::move(term)});
  }
  const FusionParams fusion{config.cost_model.number("c_high"),
                            config.cost_model.number("unknown_cost")};
  out.cost_model = CostModel(std::move(terms), *out.map, fusion);
  return out;
}

}  // namespace tp::hosts
