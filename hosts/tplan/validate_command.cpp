#include <iostream>
#include <vector>

#include "commands.hpp"
#include "tp/config/pipeline_config.hpp"

namespace tp::cli {

Action addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check pipeline configs without running them");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("CONFIG", *files, "Pipeline configs (YAML); each is checked on its own")
      ->required();
  return [files] {
    // Every file is checked, so one run reports the problems of all of them; the exit code is
    // 2 if any has a problem.
    int code = kOk;
    for (const std::string& file : *files) {
      PluginRegistry registry;
      registry.addDefaultDirectories();
      try {
        loadConfig(file, registry);
        std::cout << file << ": ok\n";
      } catch (const InputError& e) {
        std::cerr << e.what() << "\n";
        code = kBadInput;
      }
    }
    return code;
  };
}

}  // namespace tp::cli
