#pragma once

#include "tp/plugins/cost_term.hpp"

namespace tp::plugins {

// C_slope = min(|grad h|, tau_slope) from centred differences of the elevation (paper §III,
// SPEC §3); one-sided at the map border and next to unknown cells. A cell is lethal when its
// slope angle atan|grad h| exceeds `lethal_slope_rad`. Unknown elevation gives unknown cost.
class SlopeCost final : public CostTerm {
 public:
  static ParamSchema schema();

  void configure(const PluginContext& context) override;
  CostTermLayers layers() const override;
  int reach() const override { return 1; }
  void update(TerrainMap& map, const CellRegion& region) override;

 private:
  // The exact rule for one cell: one-sided next to the border and to unknown cells.
  void updateCell(const FloatLayer& h, int ix, int iy, double step, FloatLayer& cost,
                  FloatLayer& lethal) const;

  double tau_ = 1.0;
  double lethal_gradient_ = 0.0;  // tan(lethal_slope_rad)
};

}  // namespace tp::plugins
