#pragma once

#include <array>

#include "tp/geometry/pose.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/vehicle.hpp"

namespace tp::sim {

// The vehicle settled on a height field: its four wheel contacts (front-left, front-right,
// rear-left, rear-right at +-L/2, +-T/2 in the body frame) and the plane through them.
// Pitch and roll are ZYX angles (REP-103): pitch > 0 is nose down, roll > 0 is left side up.
struct TerrainContact {
  std::array<Eigen::Vector2d, 4> wheels;
  std::array<double, 4> wheel_z;
  double z = 0.0;  // the plane's height under the body centre
  double pitch = 0.0;
  double roll = 0.0;
  bool known = false;  // false when a contact is off the map or on an unknown (NaN) cell
};

// The judge's own settle (SPEC §3 attitude), on the TRUE elevation: independent of the
// planner's attitude term, which sees only the belief map.
TerrainContact settle(const TerrainMap& map, const std::string& elevation_layer,
                      const Vehicle& vehicle, const Pose2& pose);

}  // namespace tp::sim
