#include "bicycle_primitives.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "tp/diagnostics.hpp"
#include "tp/motion/primitive_set_params.hpp"
#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

namespace {

std::string at(const PluginContext& c, const char* name) {
  const std::string w = c.params.where(name).str();
  return w.empty() ? "" : w + ": ";
}

// The parameter when it is set (> 0), else the vehicle's value when that is (> 0): the
// "0 = the vehicle's" convention of every bicycle parameter.
std::optional<double> paramOrVehicle(const PluginContext& c, const char* name, double vehicle) {
  const double given = c.params.number(name);
  if (given > 0.0) return given;
  if (vehicle > 0.0) return vehicle;
  return std::nullopt;
}

double wheelbaseOf(const PluginContext& c) {
  if (auto v = paramOrVehicle(c, "wheelbase_m", c.vehicle.wheelbase_m)) return *v;
  throw InputError(at(c, "wheelbase_m") + "wheelbase_m is 0 (use the vehicle's) but vehicle '" +
                   c.vehicle.name + "' gives no wheelbase_m; set one of them (> 0 m)");
}

// The vehicle's phi_max, or the one its R_min implies (a differential-drive vehicle file gives
// only R_min): atan(L / R_min).
double maxSteeringOf(const PluginContext& c, double wheelbase) {
  if (auto v = paramOrVehicle(c, "max_steering_angle_rad", c.vehicle.max_steering_angle_rad))
    return *v;
  if (c.vehicle.min_turning_radius_m > 0.0)
    return std::atan(wheelbase / c.vehicle.min_turning_radius_m);
  throw InputError(at(c, "max_steering_angle_rad") +
                   "max_steering_angle_rad is 0 (use the vehicle's) but vehicle '" +
                   c.vehicle.name + "' gives neither max_steering_angle_rad nor " +
                   "min_turning_radius_m; set one of them");
}

double speedOf(const PluginContext& c) {
  if (auto v = paramOrVehicle(c, "speed_mps", c.vehicle.speed_mps)) return *v;
  throw InputError(at(c, "speed_mps") + "speed_mps is 0 (use the vehicle's) but vehicle '" +
                   c.vehicle.name + "' gives no speed_mps; set one of them (> 0 m/s)");
}

}  // namespace

ParamSchema BicyclePrimitives::schema() {
  ParamSchema s{
      numberParam("wheelbase_m", 0.0, "m", 0.0, 20.0, "wheelbase L; 0 = the vehicle's"),
      numberParam("max_steering_angle_rad", 0.0, "rad", 0.0, 1.4,
                  "steering limit phi_max; 0 = the vehicle's (or atan(L / R_min) from its R_min)"),
      boolParam("reverse", false, "allow reverse motion (Reeds-Shepp geometry instead of Dubins)"),
      numberParam("speed_mps", 0.0, "m/s", 0.0, 50.0,
                  "speed that time-parameterises the arcs; 0 = the vehicle's"),
  };
  for (auto& p : latticeParamSpecs()) s.add(std::move(p));
  return s;
}

void BicyclePrimitives::configure(const PluginContext& context) {
  const double wheelbase = wheelbaseOf(context);
  model_.emplace(wheelbase, maxSteeringOf(context, wheelbase));
  reverse_ = context.params.boolean("reverse");
  speed_ = speedOf(context);
  const double r_min = model_->minTurningRadius();
  if (reverse_)
    both_ways_.emplace(r_min);
  else
    forward_.emplace(r_min);
  lattice_.emplace(latticeFromParams(context, r_min, reverse_));
}

const KinematicBicycle& BicyclePrimitives::model() const {
  if (!model_) throw std::logic_error("bicycle: configure() was not called");
  return *model_;
}

double BicyclePrimitives::turningRadius() const { return model().minTurningRadius(); }

std::optional<Primitive> BicyclePrimitives::steer(const Pose2& from, const Pose2& to) const {
  model();  // configured?
  Primitive p = reverse_ ? both_ways_->primitive(from, to) : forward_->primitive(from, to);
  p.speed_mps = speed_;
  return p;
}

double BicyclePrimitives::distance(const Pose2& from, const Pose2& to) const {
  model();
  return reverse_ ? both_ways_->distance(from, to) : forward_->distance(from, to);
}

const StateLattice& BicyclePrimitives::lattice() const {
  if (!lattice_) throw std::logic_error("bicycle: configure() was not called");
  return *lattice_;
}

}  // namespace tp::plugins

TP_PLUGIN(tp::PrimitiveSet, tp::plugins::BicyclePrimitives, "bicycle", "1.0.0",
          "kinematic bicycle arcs |phi| <= phi_max, time-parameterised, exact steering by "
          "Dubins / Reeds-Shepp geometry with R_min = L / tan(phi_max)")
