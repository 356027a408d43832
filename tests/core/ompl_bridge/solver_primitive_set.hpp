#pragma once

#include <memory>

#include <ompl/base/spaces/RealVectorBounds.h>

#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/lattice_generator.hpp"
#include "tp/motion/reeds_shepp_solver.hpp"
#include "tp/ompl/primitive_state_space.hpp"

namespace tp::test {

// A primitive set straight from the solvers, so that the OMPL bridge is tested without plugins.
template <class Solver, bool kReverse>
class SolverPrimitiveSet : public PrimitiveSet {
 public:
  explicit SolverPrimitiveSet(double r)
      : solver_(r), lattice_(generateLattice({0.5, 16, 2}, r, kReverse)) {}
  void configure(const PluginContext&) override {}
  double turningRadius() const override { return solver_.turningRadius(); }
  bool allowsReverse() const override { return kReverse; }
  std::optional<Primitive> steer(const Pose2& a, const Pose2& b) const override {
    return solver_.primitive(a, b);
  }
  double distance(const Pose2& a, const Pose2& b) const override { return solver_.distance(a, b); }
  const StateLattice& lattice() const override { return lattice_; }

 private:
  Solver solver_;
  StateLattice lattice_;
};

using DubinsPrimitiveSet = SolverPrimitiveSet<DubinsSolver, false>;
using ReedsSheppPrimitiveSet = SolverPrimitiveSet<ReedsSheppSolver, true>;

// The state space over a set, bounded to [0, extent]^2.
inline std::shared_ptr<ompl_bridge::PrimitiveStateSpace> boundedSpace(
    std::shared_ptr<const PrimitiveSet> set, double extent = 100.0) {
  auto space = std::make_shared<ompl_bridge::PrimitiveStateSpace>(std::move(set));
  ompl::base::RealVectorBounds bounds(2);
  bounds.setLow(0.0);
  bounds.setHigh(extent);
  space->setBounds(bounds);
  return space;
}

}  // namespace tp::test
