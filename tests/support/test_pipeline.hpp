#pragma once

#include <string>

#include "test_support.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp::test {

// Writes kVehicle as vehicle.yaml and `config_text` as config.yaml into `dir`, and assembles
// that pipeline with the build's plugins.
AssembledPipeline assembleTestPipeline(const TempDir& dir, const std::string& config_text,
                                       const MapEdit& edit = {});

// The planners' outcome tests' map edit: a closed box of obstacle cells (180 to 260 on both
// axes) around their goal, and one obstacle cell at (50, 50) for a start inside an obstacle.
void boxInTheGoal(TerrainMap& m);

}  // namespace tp::test
