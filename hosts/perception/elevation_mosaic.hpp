#pragma once

#include <cmath>
#include <cstdint>

#include "tp/map/grid_geometry.hpp"
#include "tp/map/layer.hpp"

namespace tp::perception {

// The 2.5D elevation mosaic (SPEC §6): a height mean and variance per cell of the belief map,
// fused return by return with a 1-D Kalman update as elevation_mapping does (Fankhauser et al.,
// "Robot-centric elevation mapping with uncertainty estimates", 2014).
//
// It keeps the GROUND, the lowest consistent surface, because that is what the wheels and the
// cost terms need; obstacles are the octree's job. A return more than `gate` standard
// deviations (estimate and return combined) from the estimate is another surface:
//  - above (an obstacle's face or top, a branch): rejected, the estimate is kept;
//  - below: the estimate was resting on something (the first returns came off an obstacle's
//    face, or a low outlier sat there before): the cell restarts from this return.
// elevation_mapping instead keeps the highest return of a scan, since it maps the surface
// a legged robot steps on.
//
// It covers the belief map's own geometry rather than a window that rolls with the vehicle:
// the planner re-prices and re-seeds over the whole map, so what is behind the vehicle must
// stay, and a map of the operating area at 0.1 m is a few MB (8 bytes a cell).
class ElevationMosaic {
 public:
  enum class Fusion : std::uint8_t { initialised, fused, rejected_above, reset_below };

  ElevationMosaic(const GridGeometry& geometry, double gate);

  // One return of height z [m] with variance [m^2] in `cell` (which must be on the map).
  Fusion fuse(CellIndex cell, float z, float variance);

  const GridGeometry& geometry() const { return geometry_; }
  bool observed(CellIndex c) const { return !std::isnan(variance_[c]); }
  float mean(CellIndex c) const { return mean_[c]; }
  float variance(CellIndex c) const { return variance_[c]; }
  // NaN where never observed; for figures and for the mapper's ground estimate.
  const FloatLayer& meanLayer() const { return mean_; }
  const FloatLayer& varianceLayer() const { return variance_; }

 private:
  GridGeometry geometry_;
  double gate_squared_;
  FloatLayer mean_;
  FloatLayer variance_;
};

}  // namespace tp::perception
