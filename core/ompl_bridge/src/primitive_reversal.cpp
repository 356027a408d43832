#include "tp/ompl/primitive_reversal.hpp"

#include <algorithm>

#include "tp/motion/primitive_sampler.hpp"

namespace tp::ompl_bridge {

Primitive reversedPrimitive(const Primitive& p) {
  Primitive r;
  r.start = primitiveEnd(p);
  r.speed_mps = p.speed_mps;
  r.segments.assign(p.segments.rbegin(), p.segments.rend());
  for (PrimitiveSegment& s : r.segments) {
    s.length = -s.length;
    r.word += s.type;
    r.word += s.length < 0.0 ? '-' : '+';
  }
  return r;
}

}  // namespace tp::ompl_bridge
