#pragma once

#include <ompl/base/spaces/SE2StateSpace.h>
#include <memory>

#include "tp/geometry/pose.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp::ompl_bridge {

// SE(2) with the distance and interpolation of a TerrainPlanner primitive set, so that every
// OMPL planner runs on our exact steering and never on OMPL's own Dubins / Reeds-Shepp code
// (whose assertions abort the process on some tangent-aligned pairs in OMPL 1.5.2).
//
// Honest about the metric: a set that reverses (Reeds-Shepp) has a symmetric distance that is
// a metric, and its interpolation is made exactly symmetric by always steering in one canonical
// direction; a forward-only set (Dubins) is neither symmetric nor a metric, so OMPL planners
// that need those properties (RRTXstatic checks reversed edges) can tell.
class PrimitiveStateSpace : public ompl::base::SE2StateSpace {
 public:
  // `primitives` must be configured; it is shared so that it outlives the space.
  explicit PrimitiveStateSpace(std::shared_ptr<const PrimitiveSet> primitives);

  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  bool hasSymmetricDistance() const override;
  bool hasSymmetricInterpolate() const override;
  bool isMetricSpace() const override;
  // OMPL's checks minus the ones a curvature-bounded metric cannot pass (as for OMPL's Dubins
  // space: interpolation is not a geodesic split, distance is not bounded by the extent).
  void sanityChecks() const override;

  const PrimitiveSet& primitives() const { return *primitives_; }
  // The primitive that interpolate() drives from `from` to `to`, as steered: for a set that
  // reverses it may start at `to` (canonical direction, see steersCanonically()). Its poses,
  // and so its admissibility and J, do not depend on the direction it is driven.
  Primitive primitive(const ompl::base::State* from, const ompl::base::State* to) const;
  // The same motion in driving order: starts at `from` (exactly) and ends at `to`.
  Primitive drivenPrimitive(const ompl::base::State* from, const ompl::base::State* to) const;

  static Pose2 pose(const ompl::base::State* state);
  static void setPose(ompl::base::State* state, const Pose2& pose);

 private:
  bool steersCanonically(const Pose2& a, const Pose2& b) const;

  std::shared_ptr<const PrimitiveSet> primitives_;
};

}  // namespace tp::ompl_bridge
