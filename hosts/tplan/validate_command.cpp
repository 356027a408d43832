#include <iostream>

#include "commands.hpp"
#include "tp/config/pipeline_config.hpp"

namespace tp::cli {

Action addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a pipeline config without running it");
  auto file = std::make_shared<std::string>();
  cmd->add_option("CONFIG", *file, "Pipeline config (YAML)")->required();
  return [file] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    loadPipelineConfig(*file, registry);  // throws InputError listing every problem
    std::cout << *file << ": ok\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
