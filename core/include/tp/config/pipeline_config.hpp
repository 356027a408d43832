#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tp/diagnostics.hpp"
#include "tp/geometry/pose.hpp"
#include "tp/io/map_source.hpp"
#include "tp/params/param_values.hpp"
#include "tp/plugins/plugin_kind.hpp"
#include "tp/plugins/plugin_registry.hpp"
#include "tp/vehicle.hpp"

namespace tp {

// One plugin as the config names it (Nav2's `plugin:` convention, spelled `type:` here).
struct PluginSlot {
  PluginKind kind = PluginKind::cost_term;
  std::string type;
  std::string name;                   // instance name; defaults to the type
  double weight = 1.0;                // lambda of a cost term in J(e); unused for other kinds
  std::optional<double> fuse_weight;  // overrides the term's declared factor in c_total
  ParamValues params;                 // validated against the plugin's schema
  SourceMark where;
};

// A pipeline config after every check has passed (see docs/configuration.md).
struct PipelineConfig {
  std::filesystem::path file;
  std::vector<std::filesystem::path> plugin_dirs;  // absolute
  std::uint64_t seed = 1;
  Vehicle vehicle;
  ParamValues vehicle_params;
  MapSourceSpec map;
  ParamValues cost_model;  // c_high, unknown_cost, quadrature_order
  ParamValues hybrid;      // the hybrid pipeline's triggers and budgets (hybridSchema)
  std::vector<PluginSlot> cost_terms;
  std::optional<PluginSlot> primitives;
  std::optional<PluginSlot> global_planner;
  std::optional<PluginSlot> local_repairer;
  std::optional<Pose2> start;
  std::optional<Pose2> goal;
  // The sections a host declared (ConfigSection), validated; defaults where the file has none.
  std::map<std::string, ParamValues> host_sections;

  // Throws std::out_of_range naming the section when the host did not declare it.
  const ParamValues& hostSection(const std::string& name) const;
};

// A flat section a host adds to the config language (the simulator's `lidar:`, `judge:`, ...):
// core validates it like its own sections, so every host reports bad input the same way.
struct ConfigSection {
  std::string name;
  const ParamSchema* schema = nullptr;
};

// The schemas of the `cost_model:` and `hybrid:` sections.
const ParamSchema& costModelSchema();
const ParamSchema& hybridSchema();

// Reads `file`, follows includes, adds the config's plugin_dirs to `registry`, and validates
// every section and every plugin's parameters against the plugin's schema. Every problem of the
// file is reported at once as `FILE:LINE:COLUMN: message` lines in one InputError.
// `host_sections` are accepted and validated in addition to core's.
PipelineConfig loadPipelineConfig(const std::filesystem::path& file, PluginRegistry& registry,
                                  const std::vector<ConfigSection>& host_sections = {});

}  // namespace tp
