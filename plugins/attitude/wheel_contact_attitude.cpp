#include "wheel_contact_attitude.hpp"

#include <cmath>

namespace tp::attitude {

Attitude settledAttitude(const FloatLayer& h, const GridGeometry& g, const Pose2& p,
                         double half_wheelbase, double half_track) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  auto contact = [&](double u, double v) {
    return TerrainMap::sampleBilinear(h, g, {p.x + u * c - v * s, p.y + u * s + v * c});
  };
  const double fl = contact(half_wheelbase, half_track), fr = contact(half_wheelbase, -half_track);
  const double rl = contact(-half_wheelbase, half_track), rr = contact(-half_wheelbase, -half_track);
  // Least-squares plane z = s_u u + s_v v + z0 through the symmetric rectangle of contacts:
  // the normal equations decouple, giving these slopes along and across the heading.
  const double s_u = ((fl + fr) - (rl + rr)) / (4.0 * half_wheelbase);
  const double s_v = ((fl + rl) - (fr + rr)) / (4.0 * half_track);
  // Body x = heading projected on the plane: pitch = atan(s_u). Roll about that axis:
  // tan(beta) = s_v / sqrt(1 + s_u^2) (SPEC §3; the naive atan(dh / T) is wrong when pitched).
  return {std::atan(std::abs(s_u)), std::atan(std::abs(s_v) / std::sqrt(1.0 + s_u * s_u))};
}

}  // namespace tp::attitude
