#include "raster_png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "colormap.hpp"

namespace tp::hosts {

namespace {

// The cell under the centre of pixel (px, py); pixel row 0 is the north edge, cell row 0 the
// south edge.
template <class T>
const T& cellUnder(const Layer<T>& layer, PixelSize size, int px, int py) {
  const int ix = std::min(layer.nx() - 1, int((px + 0.5) * layer.nx() / size.width));
  const int iy = std::min(layer.ny() - 1, int((py + 0.5) * layer.ny() / size.height));
  return layer(ix, layer.ny() - 1 - iy);
}

std::uint32_t opaque(const Rgb& c) {
  auto byte = [](double v) { return std::uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  return 0xff000000u | byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

// Fills an ARGB32 surface pixel by pixel; `colour(px, py)` returns a packed opaque pixel.
template <class F>
SurfacePtr paint(PixelSize size, F colour) {
  SurfacePtr s = makeImageSurface(size.width, size.height);
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int py = 0; py < size.height; ++py) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(py) * stride);
    for (int px = 0; px < size.width; ++px) row[px] = colour(px, py);
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

}  // namespace

PixelSize rasterPixelSize(int nx, int ny, int max_side, int min_side) {
  const int side = std::max(nx, ny);
  if (side > max_side) {
    const double scale = double(max_side) / side;
    return {std::max(1, int(std::lround(nx * scale))), std::max(1, int(std::lround(ny * scale)))};
  }
  const int factor = std::max(1, min_side / side);
  return {nx * factor, ny * factor};
}

ValueRange finiteRange(const FloatLayer& layer) {
  double lo = INFINITY, hi = -INFINITY;
  for (float v : layer.data())
    if (std::isfinite(v)) lo = std::min<double>(lo, v), hi = std::max<double>(hi, v);
  if (lo > hi) return {0.0, 1.0};
  return {lo, hi};
}

SurfacePtr renderFloatRaster(const FloatLayer& layer, PixelSize size, ValueRange range) {
  const double span = range.hi - range.lo;
  return paint(size, [&](int px, int py) {
    const float v = cellUnder(layer, size, px, py);
    if (std::isnan(v)) return opaque(kUnknownColour);
    if (std::isinf(v)) return opaque(kObstacleColour);
    return opaque(viridis(span > 0 ? (v - range.lo) / span : 0.5));
  });
}

SurfacePtr renderLabelRaster(const LabelLayer& layer, PixelSize size) {
  return paint(size, [&](int px, int py) {
    const std::int32_t v = cellUnder(layer, size, px, py);
    return opaque(v < 0 ? kUnknownColour : categoryColour(v));
  });
}

SurfacePtr renderMask(const FloatLayer& layer, PixelSize size) {
  SurfacePtr s = makeImageSurface(size.width, size.height, CAIRO_FORMAT_A8);
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int py = 0; py < size.height; ++py)
    for (int px = 0; px < size.width; ++px)
      data[std::size_t(py) * stride + px] = cellUnder(layer, size, px, py) > 0.5f ? 255 : 0;
  cairo_surface_mark_dirty(s.get());
  return s;
}

}  // namespace tp::hosts
