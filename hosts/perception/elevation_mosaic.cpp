#include "elevation_mosaic.hpp"

namespace tp::perception {

ElevationMosaic::ElevationMosaic(const GridGeometry& geometry, double gate)
    : geometry_(geometry),
      gate_squared_(gate * gate),
      mean_(geometry.nx(), geometry.ny(), kUnknown),
      variance_(geometry.nx(), geometry.ny(), kUnknown) {}

ElevationMosaic::Fusion ElevationMosaic::fuse(CellIndex cell, float z, float variance) {
  float& mean = mean_[cell];
  float& var = variance_[cell];
  if (std::isnan(var)) {
    mean = z;
    var = variance;
    return Fusion::initialised;
  }
  // In double: after thousands of returns the estimate's variance is tiny next to the return's.
  const double innovation = double(z) - mean;
  const double total = double(var) + variance;
  if (innovation * innovation > gate_squared_ * total) {
    if (innovation > 0) return Fusion::rejected_above;
    mean = z;
    var = variance;
    return Fusion::reset_below;
  }
  mean = float(mean + var * innovation / total);
  var = float(double(var) * variance / total);
  return Fusion::fused;
}

}  // namespace tp::perception
