#pragma once

#include <optional>

#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp::plugins {

// Forward-only shortest paths of bounded curvature (Dubins), for differential-drive vehicles
// that are planned as if they could not turn on the spot, and their lattice.
class DubinsPrimitives : public PrimitiveSet {
 public:
  static ParamSchema schema();

  void configure(const PluginContext& context) override;
  double turningRadius() const override;
  bool allowsReverse() const override { return false; }
  std::optional<Primitive> steer(const Pose2& from, const Pose2& to) const override;
  double distance(const Pose2& from, const Pose2& to) const override;
  const StateLattice& lattice() const override;

 private:
  const DubinsSolver& solver() const;

  std::optional<DubinsSolver> solver_;
  std::optional<StateLattice> lattice_;
};

}  // namespace tp::plugins
