#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tp/geometry/pose.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"

namespace tp::soak {

// Something the soak puts on the map and later takes away: a post (occupied cells) or a patch
// of sand (soil labels; lethal for the Jackal on the UCB estimate).
struct Blocker {
  enum class Kind { post, sand };
  Kind kind = Kind::post;
  Eigen::Vector2d centre{0.0, 0.0};
  double radius_m = 0.0;
};

// The soak's map changes, written into the planner's map the way a host's mapping writes it
// and handed to the pipeline as MapChanges (its normal map-change path). The map is both the
// planner's belief and the truth here: no sensor stands between them.
class ChangingWorld {
 public:
  explicit ChangingWorld(TerrainMap& map);

  MapChange add(const Blocker& b);
  // Takes blocker `i` away; the cells it covered get what the remaining blockers and the
  // original map say.
  MapChange remove(std::size_t i);
  const std::vector<Blocker>& blockers() const { return blockers_; }
  const GridGeometry& geometry() const { return map_->geometry(); }

  // Whether the vehicle's body (length x width, centred on `pose`) overlaps an occupied cell.
  bool collides(const Pose2& pose, double length, double width) const;
  // How far that body is from the nearest occupied cell, up to `max_m` (to 1 mm); 0 when it
  // collides.
  double clearance(const Pose2& pose, double length, double width, double max_m) const;

 private:
  CellRegion cellsOf(const Blocker& b) const;
  bool covers(const Blocker& b, CellIndex c) const;
  void redraw(Blocker::Kind kind, const CellRegion& region);

  TerrainMap* map_;
  std::vector<float> original_occupancy_;
  std::vector<std::int32_t> original_labels_;
  std::int32_t sand_;
  std::vector<Blocker> blockers_;
};

}  // namespace tp::soak
