#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "fusion_figure.hpp"
#include "layer_preview.hpp"
#include "layer_stats.hpp"
#include "output_directory.hpp"
#include "soil_surface.hpp"
#include "synthetic_soil.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/io/geotiff_io.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/plan/stopwatch.hpp"

namespace tp::cli {

namespace {

using Clock = SteadyClock;
using Json = nlohmann::json;

struct CostmapOptions {
  std::string config;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<std::uint64_t> soil_seed;  // --soil-from-synthetic
};

// The cost model checks that the map provides what its terms read; a bare DEM has no soil, and
// the core's message cannot know that this command has a way out.
[[noreturn]] void rethrowWithSoilHint(const InputError& e, const PipelineConfig& config) {
  const std::string what = e.what();
  if (what.find("'" + std::string(layers::kSoilLabel) + "'") == std::string::npos) throw;
  throw InputError(config.map.where.str() + ": " + what + "\nhint: the map has no soil " +
                   "labels; --soil-from-synthetic SEED overlays synthetic ones (docs/costmap.md)");
}

AssembledPipeline assemble(const CostmapOptions& o, const PipelineConfig& config,
                           const PluginRegistry& registry, Json& timing) {
  double soil_ms = 0;
  MapEdit edit;
  if (o.soil_seed)
    edit = [&](TerrainMap& map) {
      const auto ts = Clock::now();
      hosts::overlaySyntheticSoil(map, *o.soil_seed);
      soil_ms = msSince(ts);
    };
  try {
    AssembledPipeline costed = assemblePipeline(config, registry, edit);
    timing["map_build"] = costed.timing_ms.at("map_build");
    timing["soil_overlay"] = soil_ms;
    timing["cost_update"] = costed.timing_ms.at("cost_update");
    return costed;
  } catch (const InputError& e) {
    if (o.soil_seed) throw;
    rethrowWithSoilHint(e, config);
  }
}

// "C_total = 1.5·c_slope + 1·c_soil_ucb; lethal where C_total ≥ C_high = 1, ..."
std::string fusionFormula(const CostModel& model) {
  std::string sum;
  for (std::size_t i = 0; i < model.terms().size(); ++i) {
    const CostTermInstance& t = model.terms()[i];
    if (t.term->isPoseTerm() || model.layersOf(i).cost.empty()) continue;
    sum += (sum.empty() ? "" : " + ") + hosts::formatValue(t.fuse_weight) + "·" +
           model.layersOf(i).cost;
  }
  return "C_total = " + (sum.empty() ? std::string("0") : sum) +
         "; lethal where C_total ≥ C_high = " + hosts::formatValue(model.fusion().c_high) +
         ", a term's hard limit holds, or an obstacle";
}

// Panel (a) shows the soil layer the fusion uses: the nominal map when the term plans with it.
std::string fusedSoilLayer(const CostModel& model) {
  for (std::size_t i = 0; i < model.terms().size(); ++i)
    if (model.layersOf(i).cost == layers::kCSoil) return layers::kCSoil;
  return layers::kCSoilUcb;
}

std::string figureNote(const CostmapOptions& o, const PipelineConfig& config,
                       const TerrainMap& map) {
  const GridGeometry& g = map.geometry();
  std::string source = config.map.type;
  if (config.map.type == "files")
    source +=
        " " + std::filesystem::path(config.map.params.string("elevation")).filename().string();
  const std::string soil =
      o.soil_seed ? "synthetic (--soil-from-synthetic " + std::to_string(*o.soil_seed) + ")"
                  : "from the map";
  return "map: " + source + ", " + std::to_string(g.nx()) + " × " + std::to_string(g.ny()) +
         " cells of " + hosts::formatValue(g.resolution()) +
         " m;  vehicle: " + config.vehicle.name + ";  soil: " + soil +
         ";  config: " + config.file.filename().string();
}

// Every layer as GeoTIFF (floats) and PNG preview, then the two figures. Returns the file names.
std::vector<std::string> writeAll(const CostmapOptions& o, const PipelineConfig& config,
                                  const AssembledPipeline& c, const hosts::OutputDirectory& out,
                                  Json& timing) {
  std::vector<std::string> files;
  const TerrainMap& map = *c.map;
  auto t = Clock::now();
  for (const auto& name : map.layerNames()) {
    if (!map.hasFloatLayer(name)) continue;  // labels have no GeoTIFF writer; their PNG follows
    writeGeoTiff(map, name, out.path(name + ".tif"));
    files.push_back(name + ".tif");
  }
  timing["geotiff_write"] = msSince(t);
  t = Clock::now();
  for (const auto& name : map.layerNames()) {
    if (map.hasFloatLayer(name))
      hosts::writeFloatPreview(map, name, out.path(name + ".png"));
    else
      hosts::writeLabelPreview(map, name, out.path(name + ".png"));
    files.push_back(name + ".png");
  }
  timing["png_write"] = msSince(t);
  t = Clock::now();
  hosts::FusionFigure fig5;
  fig5.soil_layer = fusedSoilLayer(*c.cost_model);
  fig5.formula = fusionFormula(*c.cost_model);
  fig5.note = figureNote(o, config, map);
  hosts::writeFusionFigure(map, fig5, out.path("fig5_costs.png"));
  hosts::writeLogHeatMap(soilSurface(config), out.path("fig2_soil_surface.png"));
  files.insert(files.end(), {"fig5_costs.png", "fig2_soil_surface.png"});
  timing["figures"] = msSince(t);
  return files;
}

Json labelStats(const LabelLayer& labels) {
  std::vector<std::size_t> counts(labels.legend.size(), 0);
  std::size_t unknown = 0;
  for (std::int32_t v : labels.data()) {
    if (v >= 0 && std::size_t(v) < counts.size())
      ++counts[std::size_t(v)];
    else
      ++unknown;
  }
  Json fractions = Json::object();
  const double n = double(labels.data().size());
  for (std::size_t i = 0; i < counts.size(); ++i) fractions[labels.legend[i]] = counts[i] / n;
  return {{"class_fractions", fractions}, {"unknown_fraction", unknown / n}};
}

Json costmapSummary(const CostmapOptions& o, const PipelineConfig& config, const TerrainMap& map,
                    std::vector<std::string> files, Json timing) {
  const GridGeometry& g = map.geometry();
  Json layers = Json::object();
  for (const auto& name : map.layerNames())
    layers[name] = map.hasFloatLayer(name) ? hosts::layerStats(map.floatLayer(name))
                                           : labelStats(map.labelLayer(name));
  Json soil =
      o.soil_seed ? Json{{"source", "synthetic"}, {"seed", *o.soil_seed}} : Json{{"source", "map"}};
  std::sort(files.begin(), files.end());
  return {{"outcome", "success"},
          {"config", config.file.string()},
          {"out", std::filesystem::absolute(o.out).lexically_normal().string()},
          {"seed", config.seed},
          {"vehicle", config.vehicle.name},
          {"map", hosts::mapSummary(config.map.type, g)},
          {"soil", soil},
          {"layers", layers},
          {"files", files},
          {"timing_ms", timing}};
}

}  // namespace

Action addCostmapCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "costmap",
      "Compute a config's cost maps and draw them: every layer as GeoTIFF and PNG, the paper's "
      "cost-fusion figure (fig5_costs.png: soil + slope -> fused cost) and its Fig. 2 "
      "(fig2_soil_surface.png: soil cost over k_c, k_phi)");
  auto o = std::make_shared<CostmapOptions>();
  cmd->add_option("CONFIG", o->config, "Pipeline config (YAML)")->required();
  cmd->add_option("--out", o->out, "Write the GeoTIFFs and PNGs here (replaced as a whole)")
      ->required()
      ->type_name("DIR");
  cmd->add_option("--seed", o->seed, "Override the config's seed (synthetic maps with seed: -1)")
      ->type_name("N");
  cmd->add_option("--soil-from-synthetic", o->soil_seed,
                  "Overlay soil labels from the synthetic-world generator (this seed) onto the "
                  "map before the cost model runs, replacing any the map has: for a bare DEM "
                  "(docs/costmap.md)")
      ->type_name("SEED");
  cmd->footer("Exit codes: 0 ok, 1 the job failed, 2 bad input (nothing is written then).");
  return [o] {
    const auto t0 = Clock::now();
    PluginRegistry registry;
    registry.addDefaultDirectories();
    PipelineConfig config = loadConfig(o->config, registry);
    if (o->seed) config.seed = *o->seed;
    hosts::OutputDirectory out(o->out);  // before the work: an unwritable --out fails fast
    Json timing = Json::object();
    AssembledPipeline costed = assemble(*o, config, registry, timing);
    for (const auto& t : costed.cost_model->terms())
      for (const auto& w : t.term->warnings())
        std::cerr << "warning: " << t.name << ": " << w << "\n";
    std::vector<std::string> files = writeAll(*o, config, costed, out, timing);
    out.commit();
    timing["total"] = msSince(t0);
    std::cout << costmapSummary(*o, config, *costed.map, std::move(files), timing).dump(2) << "\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
