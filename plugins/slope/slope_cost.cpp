#include "slope_cost.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

namespace {
constexpr const char* kLethalLayer = "lethal_slope";

// d h / d(axis) at index i of a line of n samples spaced `step`: centred where both neighbours
// are known, one-sided where only one is, NaN where neither is.
template <class At>
double derivative(At at, int i, int n, double step) {
  const double here = at(i);
  const double prev = i > 0 ? at(i - 1) : NAN;
  const double next = i + 1 < n ? at(i + 1) : NAN;
  if (!std::isnan(prev) && !std::isnan(next)) return (next - prev) / (2.0 * step);
  if (!std::isnan(next)) return (next - here) / step;
  if (!std::isnan(prev)) return (here - prev) / step;
  return NAN;
}
}  // namespace

ParamSchema SlopeCost::schema() {
  return {
      numberParam("tau_slope", 1.0, "1", 1e-6, 100.0,
                  "saturation of the slope cost: c_slope = min(|grad h|, tau_slope)"),
      numberParam("lethal_slope_rad", 0.7, "rad", 0.0, 1.5,
                  "a cell steeper than this is lethal (atan |grad h| > lethal_slope_rad)"),
      integerParam("fit_window_cells", 0, 0, 50,
                   "0: centred differences over the neighbouring cells (the paper's); k > 0: "
                   "the gradient of the least-squares plane over the (2k+1) x (2k+1) cells "
                   "around the cell (about the vehicle's length), which averages out the "
                   "elevation noise of a LiDAR mosaic"),
  };
}

void SlopeCost::configure(const PluginContext& context) {
  tau_ = context.params.number("tau_slope");
  lethal_gradient_ = std::tan(context.params.number("lethal_slope_rad"));
  window_ = int(context.params.integer("fit_window_cells"));
  fit_ = window_ > 0;
  window_ = std::max(window_, 1);
}

void SlopeCost::write(double g2, bool unknown, float& cost, float& lethal) const {
  cost = unknown ? kUnknown : float(std::min(std::sqrt(g2), tau_));
  lethal = !unknown && g2 > lethal_gradient_ * lethal_gradient_ ? 1.0f : 0.0f;
}

// h = a + b x + c y by least squares over the known cells of the window (x, y in cells from
// the centre): exact on planes, and it needs no special case at borders or next to unknown
// cells. Fewer than three known cells, or all on a line: unknown.
void SlopeCost::fitCell(const FloatLayer& h, int ix, int iy, double step, FloatLayer& cost,
                        FloatLayer& lethal) const {
  const int k = window_;
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sh = 0, sxh = 0, syh = 0;
  for (int dy = std::max(-k, -iy); dy <= k && iy + dy < h.ny(); ++dy)
    for (int dx = std::max(-k, -ix); dx <= k && ix + dx < h.nx(); ++dx) {
      const double v = h(ix + dx, iy + dy);
      if (std::isnan(v)) continue;
      n += 1, sx += dx, sy += dy, sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
      sh += v, sxh += dx * v, syh += dy * v;
    }
  // Centred moments: the slope solves [[cxx cxy] [cxy cyy]] (b c) = (cxh cyh).
  const double cxx = sxx - sx * sx / std::max(n, 1.0), cyy = syy - sy * sy / std::max(n, 1.0);
  const double cxy = sxy - sx * sy / std::max(n, 1.0);
  const double cxh = sxh - sx * sh / std::max(n, 1.0), cyh = syh - sy * sh / std::max(n, 1.0);
  const double det = cxx * cyy - cxy * cxy;
  const bool unknown = std::isnan(h(ix, iy)) || n < 3 || !(det > 1e-9 * (cxx + cyy) * (cxx + cyy));
  const double b = unknown ? 0 : (cyy * cxh - cxy * cyh) / det / step;
  const double c = unknown ? 0 : (cxx * cyh - cxy * cxh) / det / step;
  write(b * b + c * c, unknown, cost(ix, iy), lethal(ix, iy));
}

CostTermLayers SlopeCost::layers() const {
  // fuse weight alpha_fuse = 1.5 (SPEC §3): c_total = 1.5 c_slope + c_soil
  return {
      {layers::kElevation}, {layers::kCSlope, kLethalLayer}, kLethalLayer, layers::kCSlope, 1.5};
}

void SlopeCost::updateCell(const FloatLayer& h, int ix, int iy, double step, FloatLayer& cost,
                           FloatLayer& lethal) const {
  const double gx = derivative([&](int i) { return double(h(i, iy)); }, ix, h.nx(), step);
  const double gy = derivative([&](int j) { return double(h(ix, j)); }, iy, h.ny(), step);
  const double g2 = gx * gx + gy * gy;
  // Unknown here, or no known neighbour along an axis: the slope is not observable.
  write(g2, std::isnan(h(ix, iy)) || std::isnan(g2), cost(ix, iy), lethal(ix, iy));
}

// On a whole window of known cells the plane's gradient is separable: b = sum dx h / sum dx^2
// and c = sum dy h / sum dy^2, so per row two column sums over the window's rows (of h and of
// dy h) and two short passes along x give it in ~4(2k+1) operations a cell, which the compiler
// vectorises. A NaN in the window shows up in the sums: that cell, and the cells within k of
// the border, take the general fit.
void SlopeCost::fitRegion(const FloatLayer& h, const CellRegion& region, double step,
                          FloatLayer& cost, FloatLayer& lethal) const {
  const int k = window_, nx = h.nx(), ny = h.ny();
  const double side = 2 * k + 1;
  const float inv = float(1.0 / (side * k * (k + 1) * (2 * k + 1) / 3.0 * step));
  const float tau = float(tau_), lethal2 = float(lethal_gradient_ * lethal_gradient_);
  const int x0 = std::max(region.ix0, k), x1 = std::min(region.ix1, nx - k);
  std::vector<float> column(std::size_t(std::max(0, x1 - x0 + 2 * k))),
      moment(column.size());  // sum over dy of h, and of dy h
  for (int iy = region.iy0; iy < region.iy1; ++iy) {
    const bool inner = iy >= k && iy + k < ny && x0 < x1;
    if (inner) {
      std::fill(column.begin(), column.end(), 0.0f);
      std::fill(moment.begin(), moment.end(), 0.0f);
      for (int dy = -k; dy <= k; ++dy) {
        const float* row = h.row(iy + dy) + x0 - k;
        for (std::size_t i = 0; i < column.size(); ++i) {
          column[i] += row[i];
          moment[i] += float(dy) * row[i];
        }
      }
      float *out = cost.row(iy), *dead = lethal.row(iy);
      for (int ix = x0; ix < x1; ++ix) {
        const std::size_t c = std::size_t(ix - x0 + k);
        float bx = 0.0f, cy = 0.0f;
        for (int dx = -k; dx <= k; ++dx) {
          bx += float(dx) * column[c + dx];
          cy += moment[c + dx];
        }
        bx *= inv, cy *= inv;
        const float g2 = bx * bx + cy * cy;
        out[ix] = std::min(std::sqrt(g2), tau);
        dead[ix] = g2 > lethal2 ? 1.0f : 0.0f;
      }
      for (int ix = x0; ix < x1; ++ix)
        if (std::isnan(out[ix])) fitCell(h, ix, iy, step, cost, lethal);
    }
    for (int ix = region.ix0; ix < region.ix1; ++ix)
      if (!inner || ix < x0 || ix >= x1) fitCell(h, ix, iy, step, cost, lethal);
  }
}

void SlopeCost::update(TerrainMap& map, const CellRegion& region) {
  const FloatLayer& h = map.floatLayer(layers::kElevation);
  FloatLayer& cost = map.addFloatLayer(layers::kCSlope);
  FloatLayer& lethal = map.addFloatLayer(kLethalLayer, 0.0f);
  const double step = map.geometry().resolution();
  if (fit_) {
    fitRegion(h, region, step, cost, lethal);
    return;
  }
  const float inv2 = float(0.5 / step), tau = float(tau_);
  const float lethal2 = float(lethal_gradient_ * lethal_gradient_);
  const int nx = h.nx(), ny = h.ny();
  for (int iy = region.iy0; iy < region.iy1; ++iy) {
    const int x0 = std::max(region.ix0, 1), x1 = std::min(region.ix1, nx - 1);
    if (iy > 0 && iy + 1 < ny) {
      // Interior: branch-free centred differences the compiler vectorises; a NaN anywhere in
      // the stencil shows up in g2 or h and is redone by the exact per-cell rule below.
      const float *row = h.row(iy), *below = h.row(iy - 1), *above = h.row(iy + 1);
      float *out = cost.row(iy), *dead = lethal.row(iy);
      for (int ix = x0; ix < x1; ++ix) {
        const float gx = (row[ix + 1] - row[ix - 1]) * inv2, gy = (above[ix] - below[ix]) * inv2;
        const float g2 = gx * gx + gy * gy;
        out[ix] = std::min(std::sqrt(g2), tau);
        dead[ix] = g2 > lethal2 ? 1.0f : 0.0f;
      }
      for (int ix = x0; ix < x1; ++ix)
        if (std::isnan(out[ix]) || std::isnan(row[ix])) updateCell(h, ix, iy, step, cost, lethal);
      if (region.ix0 == 0) updateCell(h, 0, iy, step, cost, lethal);
      if (region.ix1 == nx) updateCell(h, nx - 1, iy, step, cost, lethal);
    } else {
      for (int ix = region.ix0; ix < region.ix1; ++ix) updateCell(h, ix, iy, step, cost, lethal);
    }
  }
}

}  // namespace tp::plugins

TP_PLUGIN(tp::CostTerm, tp::plugins::SlopeCost, "slope", "1.0.0",
          "slope magnitude from centred differences, saturated at tau_slope")
