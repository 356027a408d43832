#pragma once

#include <string>
#include <vector>

#include "tp/map/grid_geometry.hpp"
#include "tp/map/layer.hpp"

namespace tp {

// How a raster is brought onto another grid. The arithmetic is GDAL's (its warper), not ours.
// NaN (unknown) cells never contribute to a known one: a result cell is either NaN or a
// weighted mean of known source cells (for `cubic` the weights may be negative, so it can
// overshoot the source range a little near steep edges, as cubic convolution always does).
enum class Resampling { nearest, bilinear, cubic, average };

const char* toString(Resampling r);
std::vector<std::string> resamplingNames();
// Throws InputError naming the value and the choices.
Resampling parseResampling(const std::string& name);

// `src` lies on `from`; the result lies on `to`. Cells of `to` outside `from` become NaN.
FloatLayer resampleLayer(const FloatLayer& src, const GridGeometry& from, const GridGeometry& to,
                         Resampling how);
// Labels are categories, so there is only one sensible way: nearest. Cells outside `from`
// become kUnknownLabel; the legend is kept.
LabelLayer resampleLabels(const LabelLayer& src, const GridGeometry& from, const GridGeometry& to);

}  // namespace tp
