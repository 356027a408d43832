#pragma once

#include <array>

#include "tp/geometry/pose.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// The six words of Dubins (1957): two arcs of the minimum radius joined by a straight or by a
// third arc, driven forward.
enum class DubinsWord { LSL, RSR, RSL, LSR, RLR, LRL };

const char* toString(DubinsWord word);
// The letters of `word`, one per segment: 'L', 'S' or 'R'.
std::array<char, 3> segmentTypes(DubinsWord word);

// A Dubins path in units of the turning radius: arc angles in rad and the middle straight's
// length divided by the radius.
struct DubinsPath {
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> lengths{};

  double length() const { return lengths[0] + lengths[1] + lengths[2]; }
};

// Shortest forward paths of bounded curvature between two poses. Written from Dubins (1957) and
// the notation of Shkel & Lumelsky (2001); instead of their 16-class table it prunes words by
// closed-form lengths and lower bounds (docs/motion-primitives.md), so that a query costs two
// sincos, five square roots and usually one atan2. Total and deterministic: every finite pair
// has an answer; nothing asserts.
class DubinsSolver {
 public:
  // Throws InputError unless the radius is finite and > 0.
  explicit DubinsSolver(double turning_radius_m);

  double turningRadius() const { return radius_; }
  DubinsPath shortestPath(const Pose2& from, const Pose2& to) const;
  // Length in m of shortestPath(); cheaper (no segment angles are computed).
  double distance(const Pose2& from, const Pose2& to) const;
  // The shortest path as a primitive: word "LSR" etc., segment lengths in m.
  Primitive primitive(const Pose2& from, const Pose2& to) const;
  Primitive toPrimitive(const Pose2& from, const DubinsPath& path) const;

 private:
  double radius_;
};

}  // namespace tp
