#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "tp/params/param_values.hpp"
#include "tp/vehicle.hpp"

namespace tp {

class TerrainMap;
class PrimitiveSet;
class EdgeEvaluator;

// What every plugin receives when it is configured: its validated parameters (checked against
// its own schema before configure() is called), the vehicle, and the run's seed.
struct PluginContext {
  std::string instance_name;  // the config's `name:` or the type name
  ParamValues params;
  Vehicle vehicle;
  std::uint64_t seed = 0;
  // Directory of the config file that configured the plugin: relative file parameters (a soil
  // table, a primitive file) resolve against it.
  std::filesystem::path config_dir;
};

// Planners and repairers also see the map, the primitive set and the edge evaluator they share
// with the rest of the pipeline. The pointers are owned by the host and outlive the planner.
struct PlannerContext : PluginContext {
  const TerrainMap* map = nullptr;
  const PrimitiveSet* primitives = nullptr;
  const EdgeEvaluator* evaluator = nullptr;
};

}  // namespace tp
