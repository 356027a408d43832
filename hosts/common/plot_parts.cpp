#include "plot_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tp::hosts {

namespace {

constexpr int kHatchTile = 8;  // px between stripes (along x)

// A repeating tile with one diagonal stripe; the corner pieces make neighbouring tiles join.
SurfacePtr hatchTile() {
  SurfacePtr tile = makeImageSurface(kHatchTile, kHatchTile);
  ContextPtr c = makeContext(tile.get());
  cairo_set_operator(c.get(), CAIRO_OPERATOR_CLEAR);
  cairo_paint(c.get());
  cairo_set_operator(c.get(), CAIRO_OPERATOR_OVER);
  cairo_set_source_rgba(c.get(), 0, 0, 0, 0.9);
  cairo_set_line_width(c.get(), 1.6);
  const double n = kHatchTile;
  for (double offset : {-n, 0.0, n}) {
    cairo_move_to(c.get(), offset - 1, n + 1);
    cairo_line_to(c.get(), offset + n + 1, -1);
  }
  cairo_stroke(c.get());
  return tile;
}

void withHatchSource(cairo_t* cr) {
  SurfacePtr tile = hatchTile();
  cairo_pattern_t* pattern = cairo_pattern_create_for_surface(tile.get());
  cairo_pattern_set_extend(pattern, CAIRO_EXTEND_REPEAT);
  cairo_set_source(cr, pattern);
  cairo_pattern_destroy(pattern);  // the context holds its own reference
}

cairo_pattern_t* viridisGradient(double x0, double y0, double x1, double y1) {
  cairo_pattern_t* g = cairo_pattern_create_linear(x0, y0, x1, y1);
  constexpr int kStops = 16;  // the colormap is piecewise linear with 16 pieces: exact
  for (int k = 0; k <= kStops; ++k) {
    const Rgb c = viridis(double(k) / kStops);
    cairo_pattern_add_color_stop_rgb(g, double(k) / kStops, c.r, c.g, c.b);
  }
  return g;
}

}  // namespace

void setFont(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double textWidth(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

void drawText(cairo_t* cr, double x, double y, const std::string& text, Align align) {
  const double w = textWidth(cr, text);
  const double left = align == Align::left ? x : align == Align::centre ? x - w / 2 : x - w;
  cairo_move_to(cr, left, y);
  cairo_show_text(cr, text.c_str());
}

void drawFittedText(cairo_t* cr, double x, double y, const std::string& text, double max_width,
                    double size, bool bold, Align align) {
  setFont(cr, size, bold);
  const double w = textWidth(cr, text);
  if (w > max_width && w > 0) setFont(cr, std::max(0.6 * size, size * max_width / w), bold);
  drawText(cr, x, y, text, align);
}

std::string formatValue(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void fillBackground(cairo_t* cr, const Rgb& colour) {
  setColour(cr, colour);
  cairo_paint(cr);
}

void setColour(cairo_t* cr, const Rgb& c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void drawImage(cairo_t* cr, cairo_surface_t* image, double x, double y) {
  cairo_save(cr);
  cairo_set_source_surface(cr, image, x, y);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
  setColour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x - 0.5, y - 0.5, cairo_image_surface_get_width(image) + 1.0,
                  cairo_image_surface_get_height(image) + 1.0);
  cairo_stroke(cr);
}

void drawColourBar(cairo_t* cr, const Box& bar, ValueRange range, const std::string& label,
                   BarOrientation orientation) {
  const bool vertical = orientation == BarOrientation::vertical;
  cairo_pattern_t* g = vertical ? viridisGradient(0, bar.y + bar.h, 0, bar.y)
                                : viridisGradient(bar.x, 0, bar.x + bar.w, 0);
  cairo_set_source(cr, g);
  cairo_rectangle(cr, bar.x, bar.y, bar.w, bar.h);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
  setColour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, bar.x - 0.5, bar.y - 0.5, bar.w + 1, bar.h + 1);
  cairo_stroke(cr);
  setFont(cr, 12);
  const std::string lo = "min " + formatValue(range.lo), hi = "max " + formatValue(range.hi);
  if (vertical) {
    const double tx = bar.x + bar.w + 5;
    drawText(cr, tx, bar.y + 10, hi);
    drawText(cr, tx, bar.y + bar.h, lo);
    // The label runs up along the bar, right of the numbers.
    cairo_save(cr);
    cairo_translate(cr, tx + 78, bar.y + bar.h / 2);
    cairo_rotate(cr, -M_PI / 2);
    drawFittedText(cr, 0, 0, label, bar.h, 13, false, Align::centre);
    cairo_restore(cr);
    return;
  }
  const double ty = bar.y + bar.h + 14;
  drawText(cr, bar.x, ty, lo, Align::left);
  drawText(cr, bar.x + bar.w, ty, hi, Align::right);
  drawFittedText(cr, bar.x + bar.w / 2, ty + 16, label, bar.w, 13, false, Align::centre);
}

void hatchThroughMask(cairo_t* cr, cairo_surface_t* mask, double x, double y) {
  cairo_save(cr);
  withHatchSource(cr);
  cairo_mask_surface(cr, mask, x, y);
  cairo_restore(cr);
}

void drawHatchSwatch(cairo_t* cr, const Box& box) {
  cairo_save(cr);
  withHatchSource(cr);
  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  cairo_fill(cr);
  cairo_restore(cr);
}

double drawLegend(cairo_t* cr, double x, double y, double width,
                  const std::vector<LegendEntry>& entries) {
  constexpr double kSwatch = 14, kLine = 20;
  double row = y;
  for (const auto& e : entries) {
    setColour(cr, e.colour);
    cairo_rectangle(cr, x, row, kSwatch, kSwatch);
    cairo_fill(cr);
    if (e.hatched) drawHatchSwatch(cr, {x, row, kSwatch, kSwatch});
    setColour(cr, kInk);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, x + 0.5, row + 0.5, kSwatch - 1, kSwatch - 1);
    cairo_stroke(cr);
    drawFittedText(cr, x + kSwatch + 6, row + 11.5, e.name, width - kSwatch - 6, 12);
    row += kLine;
  }
  return row - y;
}

}  // namespace tp::hosts
