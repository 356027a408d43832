#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tp/geometry/pose.hpp"
#include "tp/plugins/plugin_context.hpp"

namespace tp {

// One constant-curvature piece of a primitive: curvature in 1/m (+ left, - right, 0 straight)
// and signed arc length in m (negative = driven in reverse).
struct PrimitiveSegment {
  char type = 'S';  // 'L', 'S' or 'R'
  double curvature = 0.0;
  double length = 0.0;
};

// An exact steering primitive between two states: the start pose plus its segments. Every
// primitive set in this project produces sequences of constant-curvature segments, so sampling,
// costing and drawing are shared code in core.
struct Primitive {
  Pose2 start;
  std::string word;  // "LSR", "L+R-L+", "S", ...
  std::vector<PrimitiveSegment> segments;
  // > 0: the primitive is driven at this speed, so segment i takes |length| / speed_mps seconds
  // (bicycle); 0: purely geometric.
  double speed_mps = 0.0;

  double length() const;  // total |arc length|
};

class StateLattice;

// Motion model plugin (Dubins, Reeds–Shepp, bicycle). Lifecycle: configure() once.
class PrimitiveSet {
 public:
  virtual ~PrimitiveSet();  // out of line: the vtable lives in tp_core

  virtual void configure(const PluginContext& context) = 0;
  virtual double turningRadius() const = 0;
  virtual bool allowsReverse() const = 0;
  // The exact shortest primitive from `from` to `to`, or nullopt if none exists.
  virtual std::optional<Primitive> steer(const Pose2& from, const Pose2& to) const = 0;
  // The length in m of steer(from, to) (+inf if none) without building it: the metric of
  // nearest-neighbour searches and of the OMPL state space adapter.
  virtual double distance(const Pose2& from, const Pose2& to) const = 0;
  // The lattice made at configure() (tp/motion/state_lattice.hpp): lattice states, and the
  // successors and predecessors of each, for lattice planners such as D* Lite.
  virtual const StateLattice& lattice() const = 0;
};

}  // namespace tp
