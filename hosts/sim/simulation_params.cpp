#include "simulation_params.hpp"

namespace tp::sim {

const ParamSchema& SimulationParams::schema() {
  const SimulationParams d;
  static const ParamSchema s{
      numberParam("rate_hz", d.rate_hz, "Hz", 1.0, 10000.0, "control and planner tick rate"),
      boolParam("perception", d.perception,
                "emulate the LiDAR and map the world; false: the planner keeps its prior"),
      numberParam("map_update_hz", d.map_update_hz, "Hz", 0.01, 10000.0,
                  "how often mapped changes are handed to the planner (a costmap update rate; "
                  "Nav2's global costmap: 1 Hz); the mapping itself takes every scan"),
      numberParam("soil_range_m", d.soil_range_m, "m", 0.0, 100.0,
                  "soil labels within this distance of the vehicle are observed at each scan"),
      numberParam("soil_confusion", d.soil_confusion, "1", 0.0, 1.0,
                  "probability that an observed soil label is a different (random) one"),
      boolParam("oracle", d.oracle, "search the true map's lattice for the best possible path"),
      numberParam("oracle_slack", d.oracle_slack, "1", 1.0, 100.0,
                  "the oracle searches states s with |start s| + |s goal| <= slack |start goal| "
                  "+ 10 m"),
      numberParam("progress_every_s", d.progress_every_s, "s", 0.0, 1e6,
                  "print a progress line every this many simulated seconds; 0 = never"),
      integerParam("initial_scans", d.initial_scans, 1, 1000,
                   "LiDAR revolutions the vehicle maps standing still before the first plan (a "
                   "robot lets its map settle before it sets off)"),
  };
  return s;
}

SimulationParams SimulationParams::fromParams(const ParamValues& v) {
  SimulationParams p;
  p.rate_hz = v.number("rate_hz");
  p.perception = v.boolean("perception");
  p.map_update_hz = v.number("map_update_hz");
  p.soil_range_m = v.number("soil_range_m");
  p.soil_confusion = v.number("soil_confusion");
  p.oracle = v.boolean("oracle");
  p.oracle_slack = v.number("oracle_slack");
  p.progress_every_s = v.number("progress_every_s");
  p.initial_scans = int(v.integer("initial_scans"));
  return p;
}

}  // namespace tp::sim
