#pragma once

#include "tp/geometry/pose.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// Dense samples along a primitive, for costs, collision checks and drawing: poses with arc
// length s (|arc length| from the start), the segment's curvature, and the reverse flag. Each
// segment is cut into equal steps of at most `max_step` m, so that both ends of every segment
// are samples (curvature changes there); the first sample is the start and the last is the
// exact end. A sample at a segment boundary carries the curvature of the segment it starts.
// Yaw is wrapped into [-pi, pi). Throws std::invalid_argument unless max_step is finite > 0.
Path samplePrimitive(const Primitive& primitive, double max_step);
// The same into `out` (cleared first), reusing its storage: no allocation once it is large
// enough, which keeps sampling inside the per-tick budget.
void samplePrimitive(const Primitive& primitive, double max_step, Path& out);

// The pose at the end of the primitive, integrated in closed form.
Pose2 primitiveEnd(const Primitive& primitive);
// The pose at arc length s in [0, length()] (|arc length| from the start); std::out_of_range
// outside it.
Pose2 primitivePoseAt(const Primitive& primitive, double s);

}  // namespace tp
