#include "layer_stats.hpp"

#include <algorithm>
#include <cmath>

namespace tp::hosts {

nlohmann::json layerStats(const FloatLayer& layer) {
  double lo = INFINITY, hi = -INFINITY, sum = 0;
  std::size_t finite = 0, infinite = 0, unknown = 0;
  for (float v : layer.data()) {
    if (std::isnan(v))
      ++unknown;
    else if (std::isinf(v))
      ++infinite;
    else
      lo = std::min<double>(lo, v), hi = std::max<double>(hi, v), sum += v, ++finite;
  }
  const double n = double(layer.data().size());
  nlohmann::json s{{"known_fraction", 1.0 - unknown / n}, {"infinite_fraction", infinite / n}};
  if (finite) s.update({{"min", lo}, {"max", hi}, {"mean", sum / finite}});
  return s;
}

nlohmann::json mapSummary(const std::string& source, const GridGeometry& g) {
  return {{"source", source},
          {"cells", {g.nx(), g.ny()}},
          {"resolution_m", g.resolution()},
          {"origin", {g.origin().x(), g.origin().y()}}};
}

}  // namespace tp::hosts
