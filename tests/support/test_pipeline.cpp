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

void boxInTheGoal(TerrainMap& m) {
  auto& occ = m.floatLayer(layers::kOccupancy);
  for (int i = 180; i <= 260; ++i) occ(i, 180) = occ(i, 260) = occ(180, i) = occ(260, i) = 1.0f;
  occ(50, 50) = 1.0f;
}

}  // namespace tp::test
