#include "terrain_contact.hpp"

#include <cmath>

namespace tp::sim {

TerrainContact settle(const TerrainMap& map, const std::string& elevation_layer,
                      const Vehicle& vehicle, const Pose2& pose) {
  TerrainContact c;
  const FloatLayer& h = map.floatLayer(elevation_layer);
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  const double hl = 0.5 * vehicle.wheelbase_m, ht = 0.5 * vehicle.track_m;
  const double u[4] = {hl, hl, -hl, -hl}, v[4] = {ht, -ht, ht, -ht};
  c.known = true;
  for (int i = 0; i < 4; ++i) {
    c.wheels[i] = {pose.x + u[i] * cy - v[i] * sy, pose.y + u[i] * sy + v[i] * cy};
    c.wheel_z[i] = TerrainMap::sampleBilinear(h, map.geometry(), c.wheels[i]);
    if (!std::isfinite(c.wheel_z[i])) c.known = false;
  }
  if (!c.known) return c;
  // Four points on a rectangle: the least-squares plane z = z0 + a u + b v is exact in closed
  // form (the residual is the same twist at every corner).
  const auto& w = c.wheel_z;
  const double a = ((w[0] + w[1]) - (w[2] + w[3])) / (4.0 * hl);
  const double b = ((w[0] + w[2]) - (w[1] + w[3])) / (4.0 * ht);
  c.z = 0.25 * (w[0] + w[1] + w[2] + w[3]);
  c.pitch = -std::atan(a);
  c.roll = std::atan(b / std::sqrt(1.0 + a * a));
  return c;
}

}  // namespace tp::sim
