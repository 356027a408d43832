#include "soil_bekker_cost.hpp"

#include <cmath>

#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

namespace {
constexpr const char* kLethalLayer = "lethal_soil";
}

ParamSchema SoilBekkerCost::schema() {
  return {
      stringParam("table", std::string("soils/paper.yaml"),
                  "soil lookup table (YAML), relative to the config file"),
      stringParam("model", std::string("bekker"), "sinkage model (SPEC §3)",
                  {"bekker", "paper", "exact"}),
      stringParam("estimate", std::string("ucb"),
                  "which map enters J(e) and c_total: fail-safe upper bound or nominal",
                  {"ucb", "mean"}),
      numberParam("margin_k_c", 0.2, "1", 0.0, 0.9, "relative +- margin on k_c"),
      numberParam("margin_k_phi", 0.2, "1", 0.0, 0.9, "relative +- margin on k_phi"),
      numberParam("margin_n", 0.2, "1", 0.0, 0.9, "relative +- margin on n"),
  };
}

void SoilBekkerCost::configure(const PluginContext& c) {
  table_file_ = c.params.string("table");
  if (table_file_.is_relative()) table_file_ = c.config_dir / table_file_;
  model_ = *soil::sinkageModelFromString(c.params.string("model"));
  plan_with_ucb_ = c.params.string("estimate") == "ucb";
  margins_ = {c.params.number("margin_k_c"), c.params.number("margin_k_phi"),
              c.params.number("margin_n")};
  wheel_ = {c.vehicle.wheelLoadN(), c.vehicle.wheel_radius_m, c.vehicle.tyre_width_m};
  sinkage_limit_ = c.vehicle.sinkage_limit;
  table_ = soil::loadSoilTable(table_file_, wheel_.width);
}

CostTermLayers SoilBekkerCost::layers() const {
  return {{layers::kSoilLabel},
          {layers::kCSoil, layers::kCSoilUcb, kLethalLayer},
          kLethalLayer,
          plan_with_ucb_ ? layers::kCSoilUcb : layers::kCSoil,
          1.0};
}

SoilBekkerCost::LabelCost SoilBekkerCost::costOf(const std::string& label,
                                                 const soil::SoilEntry& entry) {
  const double z = soil::sinkage(entry.params, wheel_, model_);
  const double z_ucb = soil::worstCaseSinkage(entry.params, wheel_, model_, margins_);
  if (z_ucb > 2.0 * wheel_.radius / 6.0)
    warnings_.push_back("soil '" + label + "': worst-case sinkage " + std::to_string(z_ucb) +
                        " m exceeds D/6 = " + std::to_string(wheel_.radius / 3.0) +
                        " m, outside the small-sinkage range of the rigid-wheel model");
  return {float(soil::soilCost(z, wheel_.radius)), float(soil::soilCost(z_ucb, wheel_.radius)),
          z_ucb / wheel_.radius >= sinkage_limit_ ? 1.0f : 0.0f};
}

void SoilBekkerCost::buildLookup(const std::vector<std::string>& legend) {
  if (legend == legend_ && lookup_.size() == legend.size()) return;
  std::vector<LabelCost> lookup;
  warnings_.clear();
  for (const auto& label : legend) {
    auto it = table_.find(label);
    if (it == table_.end()) {
      std::string known;
      for (const auto& [name, _] : table_) known += (known.empty() ? "" : ", ") + name;
      throw InputError("soil_bekker: the map's soil label '" + label + "' is not in the soil " +
                       "table " + table_file_.string() + " (labels there: " + known + ")");
    }
    lookup.push_back(costOf(label, it->second));
  }
  legend_ = legend;
  lookup_ = std::move(lookup);
}

void SoilBekkerCost::update(TerrainMap& map, const CellRegion& region) {
  const LabelLayer& labels = map.labelLayer(layers::kSoilLabel);
  buildLookup(labels.legend);
  FloatLayer& nominal = map.addFloatLayer(layers::kCSoil);
  FloatLayer& ucb = map.addFloatLayer(layers::kCSoilUcb);
  FloatLayer& lethal = map.addFloatLayer(kLethalLayer, 0.0f);
  const int count = int(lookup_.size());
  for (int iy = region.iy0; iy < region.iy1; ++iy) {
    const std::int32_t* in = labels.row(iy);
    float *out_n = nominal.row(iy), *out_u = ucb.row(iy), *out_l = lethal.row(iy);
    for (int ix = region.ix0; ix < region.ix1; ++ix) {
      const std::int32_t v = in[ix];
      if (v < 0 || v >= count) {  // unknown soil stays unknown
        out_n[ix] = out_u[ix] = kUnknown;
        out_l[ix] = 0.0f;
        continue;
      }
      const LabelCost& c = lookup_[v];
      out_n[ix] = c.nominal, out_u[ix] = c.ucb, out_l[ix] = c.lethal;
    }
  }
}

}  // namespace tp::plugins

TP_PLUGIN(tp::CostTerm, tp::plugins::SoilBekkerCost, "soil_bekker", "1.0.0",
          "Bekker rigid-wheel sinkage cost, nominal and upper confidence bound")
