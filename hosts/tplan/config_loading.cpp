#include "commands.hpp"
#include "sim_settings.hpp"

namespace tp::cli {

PipelineConfig loadConfig(const std::string& file, PluginRegistry& registry) {
  return loadPipelineConfig(file, registry, sim::simSections());
}

}  // namespace tp::cli
