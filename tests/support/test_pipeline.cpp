#include "test_pipeline.hpp"

namespace tp::test {

AssembledPipeline assembleTestPipeline(const TempDir& dir, const std::string& config_text,
                                       const MapEdit& edit) {
  dir.write("vehicle.yaml", kVehicle);
  const auto file = dir.write("config.yaml", config_text);
  PluginRegistry registry;
  registry.addDirectory(pluginDir());
  return assemblePipeline(loadPipelineConfig(file, registry), registry, edit);
}

}  // namespace tp::test
