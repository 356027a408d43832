#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bekker_sinkage.hpp"
#include "soil_table.hpp"
#include "tp/plugins/cost_term.hpp"

namespace tp::plugins {

// C_soil = min(1, z/R) from the Bekker rigid-wheel sinkage of the vehicle's wheel on the soil
// each cell's label names (paper §III, SPEC §3). Writes the nominal map `c_soil` and the
// fail-safe upper bound `c_soil_ucb` (the worst corner of the +-margin box); a cell is lethal
// when the UCB sinkage ratio reaches the vehicle's sinkage_limit. Because the cost depends only
// on (label, vehicle), it is computed once per label: a raster update is a table lookup.
class SoilBekkerCost final : public CostTerm {
 public:
  static ParamSchema schema();

  void configure(const PluginContext& context) override;
  CostTermLayers layers() const override;
  void update(TerrainMap& map, const CellRegion& region) override;
  std::vector<std::string> warnings() const override { return warnings_; }

 private:
  struct LabelCost {
    float nominal = 0.0f;
    float ucb = 0.0f;
    float lethal = 0.0f;
  };
  // Rebuilds the per-label lookup when the map's legend differs from the one it was built for.
  void buildLookup(const std::vector<std::string>& legend);
  LabelCost costOf(const std::string& label, const soil::SoilEntry& entry);

  std::filesystem::path table_file_;
  std::map<std::string, soil::SoilEntry> table_;
  soil::SinkageModel model_ = soil::SinkageModel::bekker;
  soil::SoilMargins margins_;
  soil::RigidWheel wheel_;
  double sinkage_limit_ = 0.5;
  bool plan_with_ucb_ = true;
  std::vector<std::string> legend_;
  std::vector<LabelCost> lookup_;  // by label value
  std::vector<std::string> warnings_;
};

}  // namespace tp::plugins
