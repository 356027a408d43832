#include "soil_surface.hpp"

#include <cstdio>

#include "bekker_sinkage.hpp"
#include "soil_table.hpp"

namespace tp::cli {

namespace {

// Wide enough to hold every soil of the paper's Table I (pavement at 1e6, 1e7) inside the plot.
const hosts::LogAxis kKc{"k_c  [N·m⁻⁽ⁿ⁺¹⁾]", 1e2, 1e7};
const hosts::LogAxis kKphi{"k_φ  [N·m⁻⁽ⁿ⁺²⁾]", 1e4, 1e8};

const PluginSlot* soilSlot(const PipelineConfig& config) {
  for (const auto& slot : config.cost_terms)
    if (slot.type == "soil_bekker") return &slot;
  return nullptr;
}

std::string modelFormula(soil::SinkageModel model) {
  switch (model) {
    case soil::SinkageModel::paper:
      return "paper: z = [W / ((k_c/b + k_φ) b √(2R))]^(1/(n+½))";
    case soil::SinkageModel::bekker:
      return "bekker: z = [3W / ((3−n)(k_c + b k_φ) √D)]^(2/(2n+1))";
    case soil::SinkageModel::exact:
      return "exact: rim integral, I(n) = √π Γ(n+1) / (2 Γ(n+3/2)) in place of (3−n)/3";
  }
  return "";
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

void fillGrid(hosts::LogHeatMap& m, const soil::RigidWheel& wheel, soil::SinkageModel model,
              double sinkage_limit) {
  m.nx = hosts::kLogHeatMapPlotSize.width;
  m.ny = hosts::kLogHeatMapPlotSize.height;
  m.values.resize(std::size_t(m.nx) * m.ny);
  m.hatched.resize(m.values.size());
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const soil::BekkerSoil s{hosts::logAxisCentre(m.x, i, m.nx),
                               hosts::logAxisCentre(m.y, j, m.ny), 1.0};
      const double z = soil::sinkage(s, wheel, model);
      const std::size_t c = std::size_t(j) * m.nx + i;
      m.values[c] = soil::soilCost(z, wheel.radius);
      m.hatched[c] = z / wheel.radius >= sinkage_limit ? 1 : 0;
    }
}

void addTableSoils(hosts::LogHeatMap& m, const std::filesystem::path& table,
                   const soil::RigidWheel& wheel, soil::SinkageModel model) {
  for (const auto& [name, entry] : soil::loadSoilTable(table, wheel.width)) {
    const soil::BekkerSoil& s = entry.params;
    const double cost = soil::soilCost(soil::sinkage(s, wheel, model), wheel.radius);
    const std::string kc_zero = s.k_c <= 0 ? ", k_c = 0" : "";
    m.points.push_back({s.k_c, s.k_phi, cost,
                        name + format(" (n = %.2g", s.n) + kc_zero + format("): %.2f", cost)});
  }
}

}  // namespace

hosts::LogHeatMap soilSurface(const PipelineConfig& config) {
  const Vehicle& v = config.vehicle;
  const PluginSlot* slot = soilSlot(config);
  const std::string model_name = slot ? slot->params.string("model") : "bekker";
  const soil::SinkageModel model = *soil::sinkageModelFromString(model_name);
  const soil::RigidWheel wheel{v.wheelLoadN(), v.wheel_radius_m, v.tyre_width_m};

  hosts::LogHeatMap m;
  m.x = kKc;
  m.y = kKphi;
  m.title = "Soil cost over the Bekker moduli: " + v.name + ", n = 1";
  m.subtitle = modelFormula(model) + format(";  W = %.0f N per wheel, R = %.3g m, b = %.3g m",
                                            wheel.load, wheel.radius, wheel.width);
  m.value_label = "soil cost C_soil = min(1, z/R), nominal [1]";
  m.hatch_label = format("z/R ≥ sinkage_limit = %.2g: lethal for this vehicle", v.sinkage_limit);
  m.range = {0.0, 1.0};  // C_soil is bounded: a fixed scale compares vehicles and models
  fillGrid(m, wheel, model, v.sinkage_limit);
  if (slot) {
    std::filesystem::path table = slot->params.string("table");
    if (table.is_relative()) table = config.file.parent_path() / table;
    addTableSoils(m, table, wheel, model);
    m.note = "Points: the soils of " + table.filename().string() +
             " at their own (k_c, k_φ, n), labelled with their C_soil; k_c = 0 sits on the left "
             "edge. The surface is at n = 1.";
  } else {
    m.note = "The config has no soil_bekker cost term: no soil table to mark.";
  }
  return m;
}

}  // namespace tp::cli
