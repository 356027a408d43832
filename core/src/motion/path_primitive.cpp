#include "tp/motion/path_primitive.hpp"

#include <stdexcept>

namespace tp {

Primitive primitiveAlong(const Path& path, std::size_t from, std::size_t to) {
  if (from > to || to >= path.size())
    throw std::out_of_range("primitiveAlong: samples [" + std::to_string(from) + ", " +
                            std::to_string(to) + "] of a path of " + std::to_string(path.size()));
  Primitive p;
  p.start = path[from].pose;
  p.word = "path";
  for (std::size_t i = from; i < to; ++i) {
    const PathSample& a = path[i];
    const double ds = (path[i + 1].s - a.s) * (a.reverse ? -1.0 : 1.0);
    if (ds == 0.0) continue;
    const bool same = !p.segments.empty() && p.segments.back().curvature == a.curvature &&
                      (p.segments.back().length < 0) == (ds < 0);
    if (same) {
      p.segments.back().length += ds;
      continue;
    }
    const char type = a.curvature > 0 ? 'L' : a.curvature < 0 ? 'R' : 'S';
    p.segments.push_back({type, a.curvature, ds});
  }
  return p;
}

}  // namespace tp
