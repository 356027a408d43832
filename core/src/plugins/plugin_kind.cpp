#include "tp/plugins/plugin_kind.hpp"

namespace tp {

const char* toString(PluginKind k) {
  switch (k) {
    case PluginKind::cost_term:
      return "cost_term";
    case PluginKind::primitive_set:
      return "primitive_set";
    case PluginKind::global_planner:
      return "global_planner";
    case PluginKind::local_repairer:
      return "local_repairer";
  }
  return "?";
}

std::optional<PluginKind> pluginKindFromString(const std::string& s) {
  for (PluginKind k : {PluginKind::cost_term, PluginKind::primitive_set, PluginKind::global_planner,
                       PluginKind::local_repairer})
    if (s == toString(k)) return k;
  return std::nullopt;
}

}  // namespace tp
