#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tp/map/grid_geometry.hpp"
#include "tp/map/layer.hpp"

namespace tp::viewer {

// The codes a quantised float layer reserves (docs/viewer.md): finite values take 0..kMaxFinite.
inline constexpr std::uint16_t kCodeUnknown = 65535;       // NaN
inline constexpr std::uint16_t kCodePlusInfinity = 65534;  // +inf: obstacle, lethal
inline constexpr std::uint16_t kCodeMinusInfinity = 65533;
inline constexpr std::uint16_t kMaxFinite = 65532;
inline constexpr std::uint8_t kLabelUnknown8 = 255;  // label layers with at most 255 classes

// A layer as the viewer stores it: row-major from the south-west cell, little-endian, every
// `stride`-th cell of the map in each direction (the cell's own value, never an average, so that
// obstacles and unknown cells stay what they are).
struct EncodedLayer {
  std::string dtype;  // "uint16" or "uint8"
  int nx = 0, ny = 0;
  int stride = 1;
  double scale = 1.0, offset = 0.0;  // value = offset + scale * code, for codes <= kMaxFinite
  double min = 0.0, max = 0.0;       // over the finite cells; 0, 0 when none is finite
  std::size_t unknown_cells = 0, plus_infinite_cells = 0, minus_infinite_cells = 0;
  std::vector<std::uint8_t> bytes;
};

// The smallest stride that keeps both sides of the stored raster within `max_side` cells.
int viewStride(int nx, int ny, int max_side);

// The geometry of the raster stored with `stride`: the same origin, cells `stride` times wider.
// Stored cell (i, j) holds map cell (i * stride, j * stride).
GridGeometry storedGeometry(const GridGeometry& g, int stride);

// Float layers are quantised linearly over their finite range into 0..kMaxFinite, so the
// reconstruction error is at most (max - min) / (2 * kMaxFinite).
EncodedLayer encodeFloatLayer(const FloatLayer& layer, int stride);
// Labels as uint8 (kLabelUnknown8 = unknown) when the legend has fewer than 255 classes, else
// as uint16 (kCodeUnknown = unknown); scale 1, offset 0.
EncodedLayer encodeLabelLayer(const LabelLayer& layer, int stride);

// The inverse of encodeFloatLayer for one code (NaN, +inf, -inf for the reserved codes).
double decodeFloat(const EncodedLayer& e, std::uint16_t code);

}  // namespace tp::viewer
