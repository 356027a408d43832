#pragma once

#include <string>

#include "test_support.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp::test {

// Writes kVehicle as vehicle.yaml and `config_text` as config.yaml into `dir`, and assembles
// that pipeline with the build's plugins.
AssembledPipeline assembleTestPipeline(const TempDir& dir, const std::string& config_text,
                                       const MapEdit& edit = {});

}  // namespace tp::test
