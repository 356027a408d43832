#include "reeds_shepp_primitives.hpp"

#include <stdexcept>

#include "tp/motion/primitive_set_params.hpp"
#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

ParamSchema ReedsSheppPrimitives::schema() {
  ParamSchema s{turningRadiusParamSpec()};
  for (auto& p : latticeParamSpecs()) s.add(std::move(p));
  return s;
}

void ReedsSheppPrimitives::configure(const PluginContext& context) {
  solver_.emplace(turningRadiusFromParams(context));
  lattice_.emplace(latticeFromParams(context, solver_->turningRadius(), true));
}

const ReedsSheppSolver& ReedsSheppPrimitives::solver() const {
  if (!solver_) throw std::logic_error("reeds_shepp: configure() was not called");
  return *solver_;
}

double ReedsSheppPrimitives::turningRadius() const { return solver().turningRadius(); }

std::optional<Primitive> ReedsSheppPrimitives::steer(const Pose2& from, const Pose2& to) const {
  return solver().primitive(from, to);
}

double ReedsSheppPrimitives::distance(const Pose2& from, const Pose2& to) const {
  return solver().distance(from, to);
}

const StateLattice& ReedsSheppPrimitives::lattice() const {
  if (!lattice_) throw std::logic_error("reeds_shepp: configure() was not called");
  return *lattice_;
}

}  // namespace tp::plugins

TP_PLUGIN(
    tp::PrimitiveSet, tp::plugins::ReedsSheppPrimitives, "reeds_shepp", "1.0.0",
    "shortest paths forward and in reverse with a minimum turning radius (Reeds & Shepp 1990)")
