#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "plugin_listing.hpp"
#include "tp/config/pipeline_config.hpp"

namespace tp::cli {

namespace {

void printTable(const PluginRegistry& registry) {
  for (const PluginDescriptor* d : registry.plugins()) {
    std::cout << std::left << std::setw(16) << toString(d->kind()) << std::setw(22) << d->type
              << d->version << "  " << d->summary << "\n";
    for (const auto& p : d->params.specs()) {
      std::cout << "    " << std::setw(24) << p.name << std::setw(12) << toString(p.type)
                << std::setw(14)
                << (p.default_value ? formatParamValue(*p.default_value) : std::string("required"))
                << std::setw(20) << p.allowedRange() << "  " << p.doc << "\n";
    }
  }
}

}  // namespace

Action addPluginsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins", "List the plugins found in the plugin directories");
  auto json = std::make_shared<bool>(false);
  auto dirs = std::make_shared<std::vector<std::string>>();
  cmd->add_flag("--json", *json,
                "Print a JSON list of {type, kind, version, interface_version, params}");
  cmd->add_option("--plugin-dir", *dirs, "Also search this directory (after the defaults)");
  return [json, dirs] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    for (const auto& d : *dirs) registry.addDirectory(d);
    for (const auto& p : registry.problems()) std::cerr << "warning: " << p.str() << "\n";
    if (*json)
      std::cout << hosts::pluginsToJson(registry).dump(2) << "\n";
    else
      printTable(registry);
    return int(kOk);
  };
}

}  // namespace tp::cli
