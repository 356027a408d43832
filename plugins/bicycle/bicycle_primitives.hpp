#pragma once

#include <optional>

#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/kinematic_bicycle.hpp"
#include "tp/motion/reeds_shepp_solver.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp::plugins {

// Kinematic bicycle (Ackermann) primitives: constant-steering arcs |phi| <= phi_max with
// wheelbase L, time-parameterised at the vehicle's speed. Between two states the shortest
// motion is the Dubins (forward only) or Reeds-Shepp (reverse: true) geometry with
// R_min = L / tan(phi_max); segment i is driven with steering atan(kappa_i L) for
// |length_i| / speed seconds.
class BicyclePrimitives : public PrimitiveSet {
 public:
  static ParamSchema schema();

  void configure(const PluginContext& context) override;
  double turningRadius() const override;
  bool allowsReverse() const override { return reverse_; }
  std::optional<Primitive> steer(const Pose2& from, const Pose2& to) const override;
  double distance(const Pose2& from, const Pose2& to) const override;
  const StateLattice& lattice() const override;

  const KinematicBicycle& model() const;
  double speed() const { return speed_; }

 private:
  std::optional<KinematicBicycle> model_;
  bool reverse_ = false;
  double speed_ = 0.0;
  std::optional<DubinsSolver> forward_;
  std::optional<ReedsSheppSolver> both_ways_;
  std::optional<StateLattice> lattice_;
};

}  // namespace tp::plugins
