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
// the notation of Shkel & Lumelsky (2001). Instead of their 16-class table (or pruning words by
// bounds, whose decisions mispredict on random queries), a query solves the words exactly and
// picks the shortest without branching: the words come in mirrored pairs (a left-first and a
// right-first one), which two-lane kernels solve at once (tp/motion/paired_trig.hpp). A query
// costs one paired sincos (both headings), two paired atan2 and two paired square roots for
// the four CSC words, and, only when some outer circles are within 4 radii, one more of each
// for RLR and LRL (docs/motion-primitives.md); the same for distance() and shortestPath().
// Total and deterministic: every finite pair has an answer; nothing asserts.
class DubinsSolver {
 public:
  // Throws InputError unless the radius is finite and > 0.
  explicit DubinsSolver(double turning_radius_m);

  double turningRadius() const { return radius_; }
  DubinsPath shortestPath(const Pose2& from, const Pose2& to) const;
  // Length in m of shortestPath(), exactly.
  double distance(const Pose2& from, const Pose2& to) const;
  // The shortest path as a primitive: word "LSR" etc., segment lengths in m.
  Primitive primitive(const Pose2& from, const Pose2& to) const;
  Primitive toPrimitive(const Pose2& from, const DubinsPath& path) const;

 private:
  double radius_;
};

}  // namespace tp
