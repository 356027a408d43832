#pragma once

// Small helpers shared by the true-world tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "expect_input_error.hpp"
#include "sim_world.hpp"
#include "tp/config/schema_validation.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace tp::test {

inline std::filesystem::path paperTable() {
  return std::filesystem::path(TP_SOURCE_DIR) / "configs/soils/paper.yaml";
}

// A small generated world with every obstacle kind.
inline SyntheticTerrainParams smallWorld(std::uint64_t seed, int nx = 203, int ny = 151) {
  SyntheticTerrainParams p;
  p.cells_x = nx;
  p.cells_y = ny;
  p.seed = seed;
  p.origin = {-5.0, 12.0};
  p.wavelength_m = 8.0;
  p.soil_wavelength_m = 3.0;
  p.obstacle_density = 0.04;
  p.obstacle_mix = {0.3, 0.3, 0.2, 0.2};
  return p;
}

inline sim::SimWorld makeWorld(const SyntheticTerrainParams& p, std::uint64_t seed,
                               sim::WorldParams params = {}) {
  std::vector<SyntheticObstacle> obstacles;
  TerrainMap map = generateSyntheticTerrain(p, obstacles);
  return sim::SimWorld(std::move(map), sim::readSoilTable(paperTable()), params, seed, obstacles);
}

// A config section's values as the config loader would validate them (errors collected).
inline ParamValues section(const std::string& yaml, const ParamSchema& schema, Diagnostics& diags) {
  const YamlNode root{YAML::Load(yaml), std::make_shared<const std::filesystem::path>("c.yaml")};
  return validateSection(mappingEntries(root, "section", diags), schema, root.mark(), "section",
                         diags);
}

}  // namespace tp::test
