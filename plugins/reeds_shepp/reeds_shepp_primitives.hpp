#pragma once

#include <optional>

#include "tp/motion/reeds_shepp_solver.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp::plugins {

// Shortest paths of bounded curvature with forward and reverse motion (Reeds & Shepp 1990),
// for vehicles that may back up, and their lattice (with reverse primitives).
class ReedsSheppPrimitives : public PrimitiveSet {
 public:
  static ParamSchema schema();

  void configure(const PluginContext& context) override;
  double turningRadius() const override;
  bool allowsReverse() const override { return true; }
  std::optional<Primitive> steer(const Pose2& from, const Pose2& to) const override;
  double distance(const Pose2& from, const Pose2& to) const override;
  const StateLattice& lattice() const override;

 private:
  const ReedsSheppSolver& solver() const;

  std::optional<ReedsSheppSolver> solver_;
  std::optional<StateLattice> lattice_;
};

}  // namespace tp::plugins
