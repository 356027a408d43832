#pragma once

#include <string>

#include "test_support.hpp"
#include "tp/config/pipeline_config.hpp"

namespace tp::test {

// A minimal valid vehicle, written next to a config as vehicles/test.yaml.
inline const char* kTestVehicle = R"(name: testcar
drive: differential
mass_kg: 20.0
wheels: 4
wheel_radius_m: 0.1
tyre_width_m: 0.05
wheelbase_m: 0.3
track_m: 0.3
footprint_length_m: 0.5
footprint_width_m: 0.4
min_turning_radius_m: 0.5
speed_mps: 1.0
pitch_limit_rad: 0.5
roll_limit_rad: 0.4
sinkage_limit: 0.5
)";

inline const char* kSmallMap = R"(map:
  type: synthetic
  cells_x: 32
  cells_y: 32
  resolution_m: 0.5
)";

// Loads `text` as <tmp>/config.yaml (with the test vehicle beside it) against the build's
// plugins; returns the error text, or "" if it loaded.
inline std::string configErrors(const TempDir& dir, const std::string& text,
                                PipelineConfig* out = nullptr) {
  dir.write("vehicles/test.yaml", kTestVehicle);
  const auto file = dir.write("config.yaml", text);
  PluginRegistry registry;
  registry.addDirectory(pluginDir());
  try {
    auto c = loadPipelineConfig(file, registry);
    if (out) *out = std::move(c);
    return {};
  } catch (const InputError& e) {
    return e.what();
  }
}

}  // namespace tp::test
