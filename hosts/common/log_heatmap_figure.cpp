#include "log_heatmap_figure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tp/map/layer.hpp"

namespace tp::hosts {

namespace {

constexpr Box kPlot{110, 92, kLogHeatMapPlotSize.width, kLogHeatMapPlotSize.height};
constexpr double kTick = 6, kMinorTick = 3;

double fraction(const LogAxis& a, double v) {
  return (std::log10(v) - std::log10(a.lo)) / (std::log10(a.hi) - std::log10(a.lo));
}
// Pixel position of a value, clamped to the plot's edge (so that 0 lands on the left edge).
double toX(const LogAxis& a, double v) {
  const double f = v > 0 ? std::clamp(fraction(a, v), 0.0, 1.0) : 0.0;
  return kPlot.x + f * kPlot.w;
}
double toY(const LogAxis& a, double v) {
  const double f = v > 0 ? std::clamp(fraction(a, v), 0.0, 1.0) : 0.0;
  return kPlot.y + kPlot.h - f * kPlot.h;
}

// "10" with the exponent raised and smaller, centred on (x, y_baseline) or right-aligned.
void drawPowerOfTen(cairo_t* cr, double x, double y, int exponent, Align align) {
  setFont(cr, 13);
  const std::string e = std::to_string(exponent);
  const double base_w = textWidth(cr, "10");
  setFont(cr, 9);
  const double total = base_w + textWidth(cr, e);
  const double left = align == Align::centre ? x - total / 2 : x - total;
  setFont(cr, 13);
  drawText(cr, left, y, "10");
  setFont(cr, 9);
  drawText(cr, left + base_w, y - 6, e);
}

// Decade ticks labelled 10^k and unlabelled minor ticks at 2..9 x 10^k.
void drawAxisTicks(cairo_t* cr, const LogAxis& a, bool horizontal) {
  cairo_set_line_width(cr, 1.0);
  for (int k = int(std::floor(std::log10(a.lo))); k <= int(std::ceil(std::log10(a.hi))); ++k)
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, k);
      if (v < a.lo * (1 - 1e-9) || v > a.hi * (1 + 1e-9)) continue;
      const double len = m == 1 ? kTick : kMinorTick;
      if (horizontal) {
        const double px = toX(a, v), py = kPlot.y + kPlot.h;
        cairo_move_to(cr, px, py), cairo_line_to(cr, px, py + len);
        if (m == 1) drawPowerOfTen(cr, px, py + 22, k, Align::centre);
      } else {
        const double px = kPlot.x, py = toY(a, v);
        cairo_move_to(cr, px, py), cairo_line_to(cr, px - len, py);
        if (m == 1) drawPowerOfTen(cr, px - 9, py + 5, k, Align::right);
      }
      cairo_stroke(cr);
    }
}

void drawAxes(cairo_t* cr, const LogHeatMap& m) {
  setColour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, kPlot.x - 0.5, kPlot.y - 0.5, kPlot.w + 1, kPlot.h + 1);
  cairo_stroke(cr);
  drawAxisTicks(cr, m.x, true);
  drawAxisTicks(cr, m.y, false);
  setFont(cr, 14);
  drawText(cr, kPlot.x + kPlot.w / 2, kPlot.y + kPlot.h + 48, m.x.label, Align::centre);
  cairo_save(cr);
  cairo_translate(cr, kPlot.x - 62, kPlot.y + kPlot.h / 2);
  cairo_rotate(cr, -M_PI / 2);
  drawText(cr, 0, 0, m.y.label, Align::centre);
  cairo_restore(cr);
}

FloatLayer toLayer(const LogHeatMap& m, const std::vector<double>& values) {
  FloatLayer layer(m.nx, m.ny, 0.0f);
  std::transform(values.begin(), values.end(), layer.data().begin(),
                 [](double v) { return float(v); });
  return layer;
}

Box pointBox(const LogHeatMap& m, const HeatMapPoint& p) {
  constexpr double r = 9;
  return {toX(m.x, p.x) - r, toY(m.y, p.y) - r, 2 * r, 2 * r};
}

bool overlaps(const Box& a, const Box& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

bool inside(const Box& a, const Box& outer) {
  return a.x >= outer.x && a.y >= outer.y && a.x + a.w <= outer.x + outer.w &&
         a.y + a.h <= outer.y + outer.h;
}

void drawMarker(cairo_t* cr, const LogHeatMap& m, const HeatMapPoint& p) {
  const Box b = pointBox(m, p);
  const double t = (p.value - m.range.lo) / std::max(1e-12, m.range.hi - m.range.lo);
  cairo_new_path(cr);  // the toy text API leaves a current point behind
  cairo_arc(cr, b.x + b.w / 2, b.y + b.h / 2, 7, 0, 2 * M_PI);
  setColour(cr, viridis(t));
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 2.5);
  setColour(cr, {1, 1, 1});
  cairo_stroke_preserve(cr);
  cairo_set_line_width(cr, 1.2);
  setColour(cr, kInk);
  cairo_stroke(cr);
}

// The first place right, left, above or below the marker that stays in the plot and clear of
// every marker and label placed so far (the last candidate if none is).
Box placeLabel(const Box& marker, double w, const std::vector<Box>& taken) {
  constexpr double h = 16, gap = 3;
  const double cx = marker.x + marker.w / 2, cy = marker.y + marker.h / 2;
  const Box candidates[] = {{marker.x + marker.w + gap, cy - h / 2, w, h},
                            {marker.x - gap - w, cy - h / 2, w, h},
                            {cx - w / 2, marker.y - gap - h, w, h},
                            {cx - w / 2, marker.y + marker.h + gap, w, h},
                            {marker.x + marker.w + gap, marker.y - h, w, h},
                            {marker.x + marker.w + gap, marker.y + marker.h, w, h}};
  for (const Box& c : candidates) {
    bool free = inside(c, kPlot);
    for (const Box& t : taken) free = free && !overlaps(c, t);
    if (free) return c;
  }
  return candidates[0];
}

// Black text in a white outline: readable on every colour of the map.
void drawHaloText(cairo_t* cr, const Box& at, const std::string& text) {
  cairo_new_path(cr);
  cairo_move_to(cr, at.x, at.y + 12);
  cairo_text_path(cr, text.c_str());
  setColour(cr, {1, 1, 1}, 0.9);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke(cr);
  setColour(cr, kInk);
  drawText(cr, at.x, at.y + 12, text);
}

void drawPoints(cairo_t* cr, const LogHeatMap& m) {
  std::vector<Box> taken;
  for (const auto& p : m.points) drawMarker(cr, m, p), taken.push_back(pointBox(m, p));
  setFont(cr, 12, true);
  for (const auto& p : m.points) {
    const Box at = placeLabel(pointBox(m, p), textWidth(cr, p.label), taken);
    drawHaloText(cr, at, p.label);
    taken.push_back(at);
  }
}

}  // namespace

double logAxisCentre(const LogAxis& a, int i, int n) {
  const double l0 = std::log10(a.lo), l1 = std::log10(a.hi);
  return std::pow(10.0, l0 + (i + 0.5) / n * (l1 - l0));
}

void writeLogHeatMap(const LogHeatMap& m, const std::filesystem::path& file) {
  if (m.nx < 1 || m.ny < 1 || m.values.size() != std::size_t(m.nx) * m.ny ||
      (!m.hatched.empty() && m.hatched.size() != m.values.size()))
    throw std::logic_error("writeLogHeatMap: the grid does not match nx x ny");
  SurfacePtr surface = makeImageSurface(kLogHeatMapSize.width, kLogHeatMapSize.height);
  ContextPtr c = makeContext(surface.get());
  cairo_t* cr = c.get();
  fillBackground(cr);
  setColour(cr, kInk);
  drawFittedText(cr, 16, 34, m.title, kLogHeatMapSize.width - 32, 18, true);
  drawFittedText(cr, 16, 58, m.subtitle, kLogHeatMapSize.width - 32, 13);

  const FloatLayer values = toLayer(m, m.values);
  const PixelSize plot = kLogHeatMapPlotSize;
  SurfacePtr image = renderFloatRaster(values, plot, m.range);
  drawImage(cr, image.get(), kPlot.x, kPlot.y);
  if (!m.hatched.empty()) {
    const FloatLayer mask = toLayer(m, std::vector<double>(m.hatched.begin(), m.hatched.end()));
    SurfacePtr a8 = renderMask(mask, plot);
    hatchThroughMask(cr, a8.get(), kPlot.x, kPlot.y);
  }
  drawAxes(cr, m);
  drawPoints(cr, m);

  const Box bar{kPlot.x + kPlot.w + 24, kPlot.y, 18, kPlot.h};
  drawColourBar(cr, bar, m.range, m.value_label, BarOrientation::vertical);
  if (!m.hatch_label.empty())
    drawLegend(cr, kPlot.x, kPlot.y + kPlot.h + 62, kPlot.w, {{{1, 1, 1}, m.hatch_label, true}});
  setColour(cr, kInk);
  drawFittedText(cr, 16, kLogHeatMapSize.height - 14, m.note, kLogHeatMapSize.width - 32, 12);
  writePng(surface.get(), file);
}

}  // namespace tp::hosts
