#pragma once

#include <set>
#include <string>

#include "tp/config/pipeline_config.hpp"
#include "tp/config/yaml_source.hpp"

namespace tp::bench {

// Keys of the `map:` section that the bench itself writes per map (maps:), so an override may
// not set them.
const std::set<std::string>& benchMapKeys();

// Applies an `overrides:` mapping of a bench file to a loaded pipeline config, key by key:
//   a flat section (vehicle, map, cost_model, hybrid, world, lidar, judge, ...): each key is
//     converted and range-checked against the section's schema;
//   primitives / global_planner / local_repairer: `type:` naming another plugin replaces the
//     slot (all its parameters from the override, defaults for the rest); without `type:` (or
//     the same type) the keys override the slot's parameters;
//   cost_terms: a mapping from term name to `off` (the term is removed) or to keys overriding
//     the term's parameters (weight and fuse_weight included).
// Every problem goes into `diags` at the override's FILE:LINE:COLUMN; `what` names the
// override in messages ("planners[2].overrides").
void applyOverrides(PipelineConfig& config, const YamlNode& overrides, const std::string& what,
                    const PluginRegistry& registry, Diagnostics& diags);

}  // namespace tp::bench
