#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tp/map/terrain_map.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp::hosts {

// What the paper's Fig. 6 shows of one query: the fused cost with the lethal cells hatched,
// the planner's sampled tree, the returned path, and the start and goal states; for a
// closed-loop run also the paths repairs replaced and the driven trajectory.
struct PlanFigure {
  std::string title;
  std::string caption;  // one line under the map: outcome, length, cost, time
  Pose2 start, goal;
  std::vector<Primitive> tree;
  Path path;
  // A closed-loop run (Figs. 7, 9, 11): the committed paths the seed and each repair replaced,
  // and the path the vehicle actually drove.
  std::vector<Path> superseded;
  Path driven;
};

void writePlanFigure(const TerrainMap& map, const PlanFigure& figure,
                     const std::filesystem::path& file);

}  // namespace tp::hosts
