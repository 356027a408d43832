#pragma once

#include "tp/plugins/cost_term.hpp"

namespace tp::plugins {

// C_slope = min(|grad h|, tau_slope) from centred differences of the elevation (paper §III,
// SPEC §3); one-sided at the map border and next to unknown cells. A cell is lethal when its
// slope angle atan|grad h| exceeds `lethal_slope_rad`. Unknown elevation gives unknown cost.
// With `fit_window_cells` set, grad h is the least-squares plane's over a window about the
// vehicle's size instead: the slope a vehicle of that size feels, not the centimetre noise of a
// LiDAR elevation mosaic, which centred differences over two cells turn into false lethal slopes.
class SlopeCost final : public CostTerm {
 public:
  static ParamSchema schema();

  void configure(const PluginContext& context) override;
  CostTermLayers layers() const override;
  int reach() const override { return window_; }
  void update(TerrainMap& map, const CellRegion& region) override;

 private:
  // The exact rule for one cell: one-sided next to the border and to unknown cells.
  void updateCell(const FloatLayer& h, int ix, int iy, double step, FloatLayer& cost,
                  FloatLayer& lethal) const;

  // The plane fit over the known cells of the (2 window + 1)^2 window around a cell.
  void fitCell(const FloatLayer& h, int ix, int iy, double step, FloatLayer& cost,
               FloatLayer& lethal) const;
  void fitRegion(const FloatLayer& h, const CellRegion& region, double step, FloatLayer& cost,
                 FloatLayer& lethal) const;
  void write(double g2, bool unknown, float& cost, float& lethal) const;

  double tau_ = 1.0;
  double lethal_gradient_ = 0.0;  // tan(lethal_slope_rad)
  int window_ = 1;                // half-width in cells; 1 with baseline 0: centred differences
  bool fit_ = false;
};

}  // namespace tp::plugins
