#pragma once

#include <optional>
#include <string>

#include "terrain_contact.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"
#include "tp/vehicle.hpp"

namespace tp::sim {

// How a trial ended (the `outcome` of summary.json).
enum class Outcome { success, collision, attitude, immobilized, timeout, planner_failed };
const char* toString(Outcome o);

// The `judge:` section (SPEC §6 limits; the vehicle's pitch/roll/sinkage limits are its own).
struct JudgeParams {
  double sim_time_factor = 3.0;         // timeout: sim time > factor * straight-line / speed
  double planning_time_limit_s = 30.0;  // timeout: total planning wall time

  static const ParamSchema& schema();
  static JudgeParams fromParams(const ParamValues& v);
};

// What the judge saw go wrong, and where.
struct Violation {
  Outcome outcome = Outcome::collision;
  Eigen::Vector2d where{0.0, 0.0};
  std::string detail;  // e.g. "pitch 0.61 rad > limit 0.52 rad"
};

// The referee of a trial (SPEC §6). It sees only the TRUE world — `elevation`, `occupancy` and
// the true soil parameters `true_k_c`, `true_k_phi`, `true_n` — never the planner's belief,
// and uses its own geometry and soil mechanics (exact rigid-wheel sinkage).
class Judge {
 public:
  Judge(const TerrainMap& truth, const Vehicle& vehicle, JudgeParams params);

  // Collision, attitude or immobilisation at `pose`, the first found in that order.
  std::optional<Violation> check(const Pose2& pose) const;
  TerrainContact contact(const Pose2& pose) const;
  // The sim-time horizon of a trial from `start` to `goal`.
  double simTimeLimit(const Pose2& start, const Pose2& goal) const;
  const JudgeParams& params() const { return params_; }

 private:
  std::optional<Violation> collision(const Pose2& pose) const;
  std::optional<Violation> attitude(const Pose2& pose, const TerrainContact& c) const;
  std::optional<Violation> sinkage(const TerrainContact& c) const;

  const TerrainMap* truth_;
  Vehicle vehicle_;
  JudgeParams params_;
  const FloatLayer* occupancy_;
  const FloatLayer *k_c_, *k_phi_, *n_;
};

}  // namespace tp::sim
