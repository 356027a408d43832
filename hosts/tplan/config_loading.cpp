#include "commands.hpp"
#include "replay.hpp"
#include "ros_params.hpp"
#include "sim_settings.hpp"

namespace tp::cli {

PipelineConfig loadConfig(const std::string& file, PluginRegistry& registry) {
  std::vector<ConfigSection> sections = sim::simSections();
  sections.push_back(rgator::replaySection());
  sections.push_back(rgator::rosSection());
  PipelineConfig config = loadPipelineConfig(file, registry, sections);
  // The host sections' cross-field rules (a LiDAR's rays per scan, min < max) are checked here,
  // at load, so that `tplan validate` refuses what `tplan run` would.
  sim::SimSettings::fromConfig(config);
  rgator::RosParams::fromParams(config.hostSection("ros"));
  return config;
}

}  // namespace tp::cli
