#pragma once

#include "tp/plugins/primitive_set.hpp"

namespace tp::ompl_bridge {

// The same curve driven the other way: from the primitive's end back to its start, segments in
// reverse order with their lengths negated and their curvatures kept (heading changes by
// curvature x signed length, so each segment undoes itself). The word is rebuilt from the
// segments with + / - for forward / reverse.
Primitive reversedPrimitive(const Primitive& primitive);

}  // namespace tp::ompl_bridge
