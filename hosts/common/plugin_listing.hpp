#pragma once

#include <nlohmann/json.hpp>

#include "tp/params/param_schema.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp::hosts {

// The JSON shape of `tplan plugins --json`: a list of {type, kind, version, interface_version,
// summary, file, params: [{name, type, default, unit, min, max, doc, choices?}]}.
nlohmann::json schemaToJson(const ParamSchema& schema);
nlohmann::json pluginsToJson(const PluginRegistry& registry);
nlohmann::json paramValueToJson(const ParamValue& value);

}  // namespace tp::hosts
