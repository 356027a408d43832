#pragma once

#include "tp/geometry/pose.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::attitude {

// |pitch| and |roll| [rad] (ZYX) of a body resting on four wheel contacts at (+-half_wheelbase,
// +-half_track) in the body frame, settled on the elevation layer (bilinear). NaN where a
// contact's elevation is unknown.
struct Attitude {
  double pitch = 0.0;
  double roll = 0.0;
};

Attitude settledAttitude(const FloatLayer& elevation, const GridGeometry& geometry,
                         const OrientedPose& pose, double half_wheelbase, double half_track);

// The same as tangents: tan|pitch| = |s_u| and tan|roll| = |s_v| / sqrt(1 + s_u^2), so that a
// caller comparing with limits needs no atan on the common, unpenalised path.
Attitude settledAttitudeTangents(const FloatLayer& elevation, const GridGeometry& geometry,
                                 const OrientedPose& pose, double half_wheelbase,
                                 double half_track);

}  // namespace tp::attitude
