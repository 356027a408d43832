#include "dubins_primitives.hpp"

#include <stdexcept>

#include "tp/motion/primitive_set_params.hpp"
#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

ParamSchema DubinsPrimitives::schema() {
  ParamSchema s{turningRadiusParamSpec()};
  for (auto& p : latticeParamSpecs()) s.add(std::move(p));
  return s;
}

void DubinsPrimitives::configure(const PluginContext& context) {
  solver_.emplace(turningRadiusFromParams(context));
  lattice_.emplace(latticeFromParams(context, solver_->turningRadius(), false));
}

const DubinsSolver& DubinsPrimitives::solver() const {
  if (!solver_) throw std::logic_error("dubins: configure() was not called");
  return *solver_;
}

double DubinsPrimitives::turningRadius() const { return solver().turningRadius(); }

std::optional<Primitive> DubinsPrimitives::steer(const Pose2& from, const Pose2& to) const {
  return solver().primitive(from, to);
}

double DubinsPrimitives::distance(const Pose2& from, const Pose2& to) const {
  return solver().distance(from, to);
}

const StateLattice& DubinsPrimitives::lattice() const {
  if (!lattice_) throw std::logic_error("dubins: configure() was not called");
  return *lattice_;
}

}  // namespace tp::plugins

TP_PLUGIN(tp::PrimitiveSet, tp::plugins::DubinsPrimitives, "dubins", "1.0.0",
          "forward-only shortest paths with a minimum turning radius (Dubins 1957)")
