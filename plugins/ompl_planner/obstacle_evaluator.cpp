#include "obstacle_evaluator.hpp"

namespace tp::plugins {

ObstacleEvaluator::ObstacleEvaluator(const TerrainMap& source, const Vehicle& vehicle)
    : map_(source.geometry()) {
  map_.addFloatLayer(layers::kOccupancy, 0.0f);
  map_.addFloatLayer(kLethalLayer, 0.0f);
  copyObstacles(source, source.geometry().full());
  evaluator_ = std::make_unique<EdgeEvaluator>(map_, model_, vehicle);
}

void ObstacleEvaluator::copyObstacles(const TerrainMap& source, const CellRegion& region) {
  FloatLayer& occ = map_.floatLayer(layers::kOccupancy);
  FloatLayer& lethal = map_.floatLayer(kLethalLayer);
  const CellRegion r = map_.geometry().clip(region);
  if (!source.hasFloatLayer(layers::kOccupancy)) return;  // no obstacles anywhere
  const FloatLayer& src = source.floatLayer(layers::kOccupancy);
  for (int iy = r.iy0; iy < r.iy1; ++iy)
    for (int ix = r.ix0; ix < r.ix1; ++ix) {
      // Unknown occupancy (NaN) is free here: the baseline knows only obstacles.
      const bool occupied = src(ix, iy) > 0.5f;
      occ(ix, iy) = occupied ? 1.0f : 0.0f;
      lethal(ix, iy) = occupied ? 1.0f : 0.0f;
    }
}

void ObstacleEvaluator::update(const TerrainMap& source, const std::vector<CellRegion>& changed) {
  RegionSet all;
  for (const CellRegion& r : changed) {
    copyObstacles(source, r);
    all.add(map_.geometry().clip(r));
  }
  if (!all.empty()) evaluator_->onMapChanged({{kLethalLayer, all}});
}

}  // namespace tp::plugins
