#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "layer_stats.hpp"
#include "output_directory.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/io/geotiff_io.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp::cli {

namespace {

using nlohmann::json;

json summarize(const PipelineConfig& config, const AssembledPipeline& p) {
  const GridGeometry& g = p.map->geometry();
  json layers = json::object();
  for (const auto& name : p.map->layerNames())
    if (p.map->hasFloatLayer(name)) layers[name] = hosts::layerStats(p.map->floatLayer(name));
  json terms = json::array();
  for (const auto& t : p.cost_model->terms())
    terms.push_back({{"name", t.name}, {"weight", t.weight}});
  return {{"outcome", "success"},
          {"config", config.file.string()},
          {"seed", config.seed},
          {"vehicle", config.vehicle.name},
          {"map", hosts::mapSummary(config.map.type, g)},
          {"layers", layers},
          {"cost_terms", terms},
          {"timing_ms", p.timing_ms}};
}

void writeOutputs(const std::string& dir, const AssembledPipeline& p, const json& summary) {
  hosts::OutputDirectory out(dir);
  for (const auto& name : p.map->layerNames())
    if (p.map->hasFloatLayer(name)) writeGeoTiff(*p.map, name, out.path(name + ".tif"));
  std::ofstream(out.path("summary.json")) << summary.dump(2) << "\n";
  out.commit();
}

}  // namespace

Action addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run the pipeline a config describes");
  struct Options {
    std::string config;
    std::string out;
    std::optional<std::uint64_t> seed;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("CONFIG", o->config, "Pipeline config (YAML)")->required();
  cmd->add_option("--out", o->out, "Write summary.json and the map layers (GeoTIFF) here");
  cmd->add_option("--seed", o->seed, "Override the config's seed");
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    PipelineConfig config = loadPipelineConfig(o->config, registry);
    if (o->seed) config.seed = *o->seed;
    AssembledPipeline p = assemblePipeline(config, registry);
    for (const auto& t : p.cost_model->terms())
      for (const auto& w : t.term->warnings())
        std::cerr << "warning: " << t.name << ": " << w << "\n";
    const json summary = summarize(config, p);
    if (!o->out.empty()) writeOutputs(o->out, p, summary);
    std::cout << summary.dump(2) << "\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
