#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "changing_world.hpp"
#include "tp/geometry/pose.hpp"
#include "tp/random/portable_draws.hpp"

namespace tp::soak {

// How the soak changes the map: every `period_s` one event, either a blocker taken away or a
// new one put on the committed path a few metres ahead of the vehicle (so that the pipeline
// repairs, and now and then re-seeds), or anywhere when the path ahead is too short.
struct EventParams {
  double period_s = 2.0;
  int max_blockers = 6;             // beyond this the oldest is taken away first
  double remove_probability = 0.3;  // an event takes a random blocker away instead of adding
  double sand_probability = 0.4;    // a new blocker is a sand patch, else a post
  double ahead_min_m = 4.0, ahead_max_m = 9.0;  // arc length ahead of the vehicle
  double lateral_m = 0.2;            // off the path's centre line by up to this (either side)
  double goal_clearance_m = 1.5;     // no blocker this close to a patrol goal (stays reachable)
  double vehicle_clearance_m = 2.5;  // ... nor to the vehicle (nothing appears on top of it)
};

class MapEvents {
 public:
  MapEvents(ChangingWorld& world, EventParams params, std::uint64_t seed, std::vector<Pose2> goals);

  // The next event's map changes (none when no place for a blocker was found).
  std::vector<MapChange> next(const Path& committed, std::size_t progress, const Pose2& vehicle);

  long added() const { return added_; }
  long removed() const { return removed_; }
  long skipped() const { return skipped_; }

 private:
  double draw() { return unitDraw(rng_); }
  bool placeAhead(const Path& committed, std::size_t progress, Blocker& b);
  bool placeAnywhere(Blocker& b);
  bool allowed(const Blocker& b, const Pose2& vehicle) const;

  ChangingWorld* world_;
  EventParams params_;
  std::mt19937_64 rng_;
  std::vector<Pose2> goals_;
  long added_ = 0, removed_ = 0, skipped_ = 0;
};

}  // namespace tp::soak
