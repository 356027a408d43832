#pragma once

#include <optional>
#include <string>

namespace tp {

enum class PluginKind { cost_term, primitive_set, global_planner, local_repairer };

const char* toString(PluginKind k);  // "cost_term", ...
std::optional<PluginKind> pluginKindFromString(const std::string& s);

}  // namespace tp
