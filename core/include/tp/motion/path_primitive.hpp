#pragma once

#include <cstddef>

#include "tp/geometry/pose.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// Samples [from, to] of a dense path as one primitive: each run of samples with the same
// curvature and direction becomes one segment. A path made by sampling primitives
// (samplePrimitive) comes back exactly, since a sample carries the curvature of the motion
// that follows it, so the edge evaluator can price and check any stretch of a returned path.
Primitive primitiveAlong(const Path& path, std::size_t from, std::size_t to);

}  // namespace tp
