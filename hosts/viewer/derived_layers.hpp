#pragma once

#include "tp/map/terrain_map.hpp"
#include "tp/vehicle.hpp"

// Layers the viewer derives for reading a cell (docs/viewer.md); no planner uses them.
namespace tp::layers {
inline constexpr const char* kSlopeAngle = "slope";          // rad, from `elevation`
inline constexpr const char* kTrueSinkage = "true_sinkage";  // z/R on the true soil
}  // namespace tp::layers

namespace tp::viewer {

// The steepest-descent angle atan|∇h| of `elevation` by central differences (one-sided at the
// map's edges); NaN on unknown cells and where a difference needs one.
FloatLayer slopeAngle(const TerrainMap& map);

// The judge's sinkage ratio z/R of the vehicle's wheels on the TRUE soil (the world's
// true_k_c, true_k_phi, true_n layers, hosts/sim/rigid_wheel_sinkage.hpp); +inf outside the
// model's domain, NaN where a parameter is unknown.
FloatLayer trueSinkageRatio(const TerrainMap& truth, const Vehicle& vehicle);

}  // namespace tp::viewer
