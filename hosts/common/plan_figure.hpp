#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tp/map/terrain_map.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp::hosts {

// What the paper's Fig. 6 shows of one query: the fused cost with the lethal cells hatched,
// the planner's sampled tree, the returned path, and the start and goal states.
struct PlanFigure {
  std::string title;
  std::string caption;  // one line under the map: outcome, length, cost, time
  Pose2 start, goal;
  std::vector<Primitive> tree;
  Path path;
};

void writePlanFigure(const TerrainMap& map, const PlanFigure& figure,
                     const std::filesystem::path& file);

}  // namespace tp::hosts
