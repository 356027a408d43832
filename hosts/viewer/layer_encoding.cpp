#include "layer_encoding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tp/diagnostics.hpp"

namespace tp::viewer {

namespace {

// The stored format is little-endian whatever the host is.
void appendLittleEndian(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(std::uint8_t(v & 0xff));
  out.push_back(std::uint8_t(v >> 8));
}

template <class T, class Visit>
void forStoredCells(const Layer<T>& layer, int stride, Visit&& visit) {
  for (int iy = 0; iy < layer.ny(); iy += stride) {
    const T* row = layer.row(iy);
    for (int ix = 0; ix < layer.nx(); ix += stride) visit(row[ix]);
  }
}

int storedCount(int n, int stride) { return (n + stride - 1) / stride; }

}  // namespace

int viewStride(int nx, int ny, int max_side) {
  if (max_side < 1)
    throw InputError("viewer: max_side must be >= 1, got " + std::to_string(max_side));
  const int side = std::max(nx, ny);
  return std::max(1, (side + max_side - 1) / max_side);
}

GridGeometry storedGeometry(const GridGeometry& g, int stride) {
  return GridGeometry(g.origin(), g.resolution() * stride, storedCount(g.nx(), stride),
                      storedCount(g.ny(), stride));
}

EncodedLayer encodeFloatLayer(const FloatLayer& layer, int stride) {
  EncodedLayer e;
  e.dtype = "uint16";
  e.stride = stride;
  e.nx = storedCount(layer.nx(), stride);
  e.ny = storedCount(layer.ny(), stride);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  forStoredCells(layer, stride, [&](float v) {
    if (std::isnan(v))
      ++e.unknown_cells;
    else if (std::isinf(v))
      ++(v > 0 ? e.plus_infinite_cells : e.minus_infinite_cells);
    else
      lo = std::min<double>(lo, v), hi = std::max<double>(hi, v);
  });
  if (lo <= hi) e.min = lo, e.max = hi;
  e.offset = e.min;
  e.scale = (e.max - e.min) / kMaxFinite;
  const double inverse = e.scale > 0 ? 1.0 / e.scale : 0.0;
  e.bytes.reserve(std::size_t(e.nx) * e.ny * 2);
  forStoredCells(layer, stride, [&](float v) {
    std::uint16_t code;
    if (std::isnan(v))
      code = kCodeUnknown;
    else if (std::isinf(v))
      code = v > 0 ? kCodePlusInfinity : kCodeMinusInfinity;
    else
      code =
          std::uint16_t(std::lround(std::clamp((v - e.offset) * inverse, 0.0, double(kMaxFinite))));
    appendLittleEndian(e.bytes, code);
  });
  return e;
}

EncodedLayer encodeLabelLayer(const LabelLayer& layer, int stride) {
  EncodedLayer e;
  const int classes = int(layer.legend.size());
  const bool narrow = classes < kLabelUnknown8;
  e.dtype = narrow ? "uint8" : "uint16";
  e.stride = stride;
  e.nx = storedCount(layer.nx(), stride);
  e.ny = storedCount(layer.ny(), stride);
  e.max = std::max(0, classes - 1);
  e.bytes.reserve(std::size_t(e.nx) * e.ny * (narrow ? 1 : 2));
  forStoredCells(layer, stride, [&](std::int32_t v) {
    const bool known = v >= 0 && v < classes;
    if (!known) ++e.unknown_cells;
    if (narrow)
      e.bytes.push_back(known ? std::uint8_t(v) : kLabelUnknown8);
    else
      appendLittleEndian(e.bytes, known ? std::uint16_t(v) : kCodeUnknown);
  });
  return e;
}

double decodeFloat(const EncodedLayer& e, std::uint16_t code) {
  switch (code) {
    case kCodeUnknown:
      return std::numeric_limits<double>::quiet_NaN();
    case kCodePlusInfinity:
      return std::numeric_limits<double>::infinity();
    case kCodeMinusInfinity:
      return -std::numeric_limits<double>::infinity();
    default:
      return e.offset + e.scale * code;
  }
}

}  // namespace tp::viewer
