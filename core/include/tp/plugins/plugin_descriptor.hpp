#pragma once

#include <functional>
#include <memory>
#include <string>
#include <variant>

#include "tp/params/param_schema.hpp"
#include "tp/plugins/cost_term.hpp"
#include "tp/plugins/global_planner.hpp"
#include "tp/plugins/local_repairer.hpp"
#include "tp/plugins/plugin_kind.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

template <class T>
using PluginFactory = std::function<std::unique_ptr<T>()>;

// What a plugin library exports (through TP_PLUGIN): its identity, its parameter schema and a
// typed factory. The factory's type is the plugin's kind, so a host never casts.
struct PluginDescriptor {
  std::string type;     // the name configs use: "soil_bekker", "dubins", ...
  std::string version;  // the plugin's own version, "1.0.0"
  int interface_version = 0;
  std::string summary;  // one line
  ParamSchema params;
  std::variant<PluginFactory<CostTerm>, PluginFactory<PrimitiveSet>, PluginFactory<GlobalPlanner>,
               PluginFactory<LocalRepairer>>
      factory;

  PluginKind kind() const { return static_cast<PluginKind>(factory.index()); }
};

template <class T>
constexpr PluginKind kindOf();
template <>
constexpr PluginKind kindOf<CostTerm>() {
  return PluginKind::cost_term;
}
template <>
constexpr PluginKind kindOf<PrimitiveSet>() {
  return PluginKind::primitive_set;
}
template <>
constexpr PluginKind kindOf<GlobalPlanner>() {
  return PluginKind::global_planner;
}
template <>
constexpr PluginKind kindOf<LocalRepairer>() {
  return PluginKind::local_repairer;
}

}  // namespace tp
