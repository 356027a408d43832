#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "tp/geometry/pose.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// The last metres the vehicle drove forward, as knots a few centimetres apart. The ground it
// covered was drivable a moment ago, so retracing it in reverse is the recovery of a vehicle
// that has driven into a pocket it cannot turn out of (Nav2's "back up" behaviour, but along
// the known trail instead of blind into the sensor's rear sector).
class DrivenTrail {
 public:
  // Keeps about `length_m` of trail; knots are at least `spacing_m` apart.
  explicit DrivenTrail(double length_m, double spacing_m = 0.1);

  // The vehicle's pose this control cycle. Only forward motion extends the trail, so that
  // backing up along it does not lay a new one.
  void observe(const Pose2& vehicle);
  void clear();
  // Metres of trail behind the last knot.
  double length() const;

  // A reverse motion from `vehicle` back along the trail by about `distance_m` (at least
  // half of it, else none): one arc per knot, each tangent to the pose it leaves and through
  // the next knot back, so the primitive is exact and stays within millimetres of the trail.
  std::optional<Primitive> backtrack(const Pose2& vehicle, double distance_m) const;
  // Forgets the trail beyond the knot where `motion` (a backtrack() result) ends: the vehicle
  // is going back there, and the trail goes on growing from it.
  void cutBackTo(const Primitive& motion);

 private:
  struct Knot {
    Pose2 pose;
    double s;  // arc length along the trail
  };
  double length_m_, spacing_m_;
  std::deque<Knot> knots_;
  std::optional<Pose2> last_;
};

}  // namespace tp
