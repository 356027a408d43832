#pragma once

#include <cstdint>

#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp::sim {

// The `simulation:` section: the loop itself (SPEC §6).
struct SimulationParams {
  double rate_hz = 100.0;         // control and planner tick rate (simulated time)
  bool perception = true;         // emulate the LiDAR and map; false: plan on the prior alone
  double map_update_hz = 2.0;     // how often the mapped changes reach the planner's costs
  double soil_range_m = 4.0;      // soil labels of the cells this close are observed per scan
  double soil_confusion = 0.05;   // probability that an observed label is another one
  bool oracle = true;             // run the feasibility oracle on the true map
  double oracle_slack = 1.5;      // oracle region: start-to-goal ellipse of this distance ratio
  double progress_every_s = 0.0;  // a progress line every this many sim seconds; 0: none
  int initial_scans = 10;         // LiDAR revolutions the vehicle takes standing, before it plans

  static const ParamSchema& schema();
  static SimulationParams fromParams(const ParamValues& v);
};

}  // namespace tp::sim
