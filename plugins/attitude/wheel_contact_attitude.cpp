#include "wheel_contact_attitude.hpp"

#include <cmath>

namespace tp::attitude {

namespace {

// Bilinear height at continuous cell-centre coordinates (u, v) known to lie inside the map's
// centre grid: the per-pose hot path, without the general sampler's clamping.
double interiorBilinear(const FloatLayer& h, double u, double v) {
  const int i = int(u), j = int(v);
  const double fu = u - i, fv = v - j;
  const float* r0 = h.row(j) + i;
  const float* r1 = h.row(j + 1) + i;
  return (r0[0] * (1 - fu) + r0[1] * fu) * (1 - fv) + (r1[0] * (1 - fu) + r1[1] * fu) * fv;
}

}  // namespace

Attitude settledAttitudeTangents(const FloatLayer& h, const GridGeometry& g,
                                 const OrientedPose& oriented, double half_wheelbase,
                                 double half_track) {
  const Pose2& p = oriented.pose;
  const double c = oriented.cos_yaw, s = oriented.sin_yaw;
  const double inv = g.inverseResolution();
  const double cu = (p.x - g.origin().x()) * inv - 0.5, cv = (p.y - g.origin().y()) * inv - 0.5;
  const double reach = (half_wheelbase + half_track) * inv;  // contacts are within this
  const bool interior = cu - reach >= 0.0 && cv - reach >= 0.0 && cu + reach < g.nx() - 1.0 &&
                        cv + reach < g.ny() - 1.0;
  auto contact = [&](double u, double v) {
    const double dx = u * c - v * s, dy = u * s + v * c;
    if (interior) return interiorBilinear(h, cu + dx * inv, cv + dy * inv);
    return TerrainMap::sampleBilinear(h, g, {p.x + dx, p.y + dy});
  };
  const double fl = contact(half_wheelbase, half_track), fr = contact(half_wheelbase, -half_track);
  const double rl = contact(-half_wheelbase, half_track),
               rr = contact(-half_wheelbase, -half_track);
  // Least-squares plane z = s_u u + s_v v + z0 through the symmetric rectangle of contacts:
  // the normal equations decouple, giving these slopes along and across the heading.
  const double s_u = ((fl + fr) - (rl + rr)) / (4.0 * half_wheelbase);
  const double s_v = ((fl + rl) - (fr + rr)) / (4.0 * half_track);
  // Body x = heading projected on the plane: pitch = atan(s_u). Roll about that axis:
  // tan(beta) = s_v / sqrt(1 + s_u^2) (SPEC §3; the naive atan(dh / T) is wrong when pitched).
  return {std::abs(s_u), std::abs(s_v) / std::sqrt(1.0 + s_u * s_u)};
}

Attitude settledAttitude(const FloatLayer& h, const GridGeometry& g, const OrientedPose& p,
                         double half_wheelbase, double half_track) {
  const Attitude t = settledAttitudeTangents(h, g, p, half_wheelbase, half_track);
  return {std::atan(t.pitch), std::atan(t.roll)};
}

}  // namespace tp::attitude
