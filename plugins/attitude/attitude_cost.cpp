#include "attitude_cost.hpp"

#include "wheel_contact_attitude.hpp"

#include <cmath>
#include <sstream>

#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

ParamSchema AttitudeCost::schema() {
  return {
      numberParam("penalty_start", 0.6, "1", 0.01, 1.0,
                  "alpha_max, beta_max as a fraction of the vehicle's pitch/roll limits"),
      boolParam("unknown_is_lethal", true,
                "a pose with a wheel on unknown elevation is lethal (else it costs nothing)"),
  };
}

void AttitudeCost::configure(const PluginContext& c) {
  half_wheelbase_ = 0.5 * c.vehicle.wheelbase_m;
  half_track_ = 0.5 * c.vehicle.track_m;
  pitch_limit_ = c.vehicle.pitch_limit_rad;
  roll_limit_ = c.vehicle.roll_limit_rad;
  const double start = c.params.number("penalty_start");
  alpha_max_ = start * pitch_limit_;
  beta_max_ = start * roll_limit_;
  tan_alpha_max_ = std::tan(alpha_max_);
  tan_beta_max_ = std::tan(beta_max_);
  unknown_is_lethal_ = c.params.boolean("unknown_is_lethal");
}

CostTermLayers AttitudeCost::layers() const { return {{layers::kElevation}, {}, "", "", 0.0}; }

void AttitudeCost::bindMap(const TerrainMap& map) {
  bound_map_ = &map;
  elevation_ = &map.floatLayer(layers::kElevation);
}

PoseTermResult AttitudeCost::evaluatePose(const TerrainMap& map, const OrientedPose& pose) const {
  const FloatLayer& h = &map == bound_map_ ? *elevation_ : map.floatLayer(layers::kElevation);
  const attitude::Attitude tangent =
      attitude::settledAttitudeTangents(h, map.geometry(), pose, half_wheelbase_, half_track_);
  PoseTermResult r;
  if (std::isnan(tangent.pitch) || std::isnan(tangent.roll)) {
    r.lethal = unknown_is_lethal_;
    if (r.lethal) r.reason = "a wheel contact is on unknown elevation";
    return r;
  }
  // Most poses are below the penalty start: compare tangents (atan is monotone) first.
  if (tangent.pitch <= tan_alpha_max_ && tangent.roll <= tan_beta_max_) return r;
  const attitude::Attitude a{std::atan(tangent.pitch), std::atan(tangent.roll)};
  r.cost = std::max(0.0, (a.pitch - alpha_max_) / alpha_max_) +
           std::max(0.0, (a.roll - beta_max_) / beta_max_);
  if (a.pitch > pitch_limit_ || a.roll > roll_limit_) {
    std::ostringstream why;
    why << "pitch " << a.pitch << " rad / roll " << a.roll << " rad beyond the limits "
        << pitch_limit_ << " / " << roll_limit_ << " rad";
    r.lethal = true;
    r.reason = why.str();
  }
  return r;
}

}  // namespace tp::plugins

TP_PLUGIN(tp::CostTerm, tp::plugins::AttitudeCost, "attitude", "1.0.0",
          "pitch and roll from four settled wheel contacts, penalised near the limits")
