#pragma once

#include <memory>
#include <vector>

#include "tp/cost/cost_model.hpp"
#include "tp/cost/edge_evaluator.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::plugins {

// An edge evaluator that sees only obstacles, for geometric baselines (the paper's RRT* of
// Table II ignores soil and slope): the same footprint and body-collision test as the terrain
// evaluator, on a copy of the map whose lethal mask is the occupancy layer alone, with no cost
// terms, so J(e) = length(e). Reusing EdgeEvaluator keeps "collides" meaning exactly the same
// for every planner.
class ObstacleEvaluator {
 public:
  ObstacleEvaluator(const TerrainMap& source, const Vehicle& vehicle);

  const EdgeEvaluator& evaluator() const { return *evaluator_; }
  // Copies the obstacles of the changed regions from `source` (the pipeline's map).
  void update(const TerrainMap& source, const std::vector<CellRegion>& changed);

 private:
  void copyObstacles(const TerrainMap& source, const CellRegion& region);

  TerrainMap map_;
  CostModel model_;  // no terms: the integrand is 1
  std::unique_ptr<EdgeEvaluator> evaluator_;
};

}  // namespace tp::plugins
