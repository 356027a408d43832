#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "colormap.hpp"
#include "raster_png.hpp"

namespace tp::hosts {

// The pieces every figure is made of, drawn with Cairo's toy text API (one sans font, no
// layout engine: the labels here are single lines).
struct Box {
  double x = 0, y = 0, w = 0, h = 0;
};

// The page of a figure: its margin and the height of its title line, in pixels.
inline constexpr double kPageMargin = 16, kTitleHeight = 30;

enum class Align { left, centre, right };

void setFont(cairo_t* cr, double size, bool bold = false);
double textWidth(cairo_t* cr, const std::string& text);
// Draws `text` with its baseline at y, in the current colour.
void drawText(cairo_t* cr, double x, double y, const std::string& text, Align align = Align::left);
// Like drawText, but first shrinks the font (down to 60%) until the text fits in max_width.
void drawFittedText(cairo_t* cr, double x, double y, const std::string& text, double max_width,
                    double size, bool bold = false, Align align = Align::left);
// "1.23", "1.2e+04": three significant digits.
std::string formatValue(double v);

void fillBackground(cairo_t* cr, const Rgb& colour = {1, 1, 1});
void setColour(cairo_t* cr, const Rgb& c, double alpha = 1.0);
// Paints `image` with its top-left corner at (x, y) and a thin frame around it.
void drawImage(cairo_t* cr, cairo_surface_t* image, double x, double y);

// A viridis bar over `range`, vertical (low at the bottom) or horizontal (low on the left), with
// the min and max labelled at its ends and `label` (meaning and unit) beside it.
enum class BarOrientation { vertical, horizontal };
void drawColourBar(cairo_t* cr, const Box& bar, ValueRange range, const std::string& label,
                   BarOrientation orientation);

// Diagonal stripes through `mask` (an A8 surface placed at x, y): marks cells without hiding
// their colour.
void hatchThroughMask(cairo_t* cr, cairo_surface_t* mask, double x, double y);
// A small square in the hatching, for legends.
void drawHatchSwatch(cairo_t* cr, const Box& box);

struct LegendEntry {
  Rgb colour;
  std::string name;
  bool hatched = false;  // the swatch is drawn hatched over `colour`
};
// One entry a line, a swatch then the name, top-left at (x, y); names shrink to fit `width`.
// Returns the height used.
double drawLegend(cairo_t* cr, double x, double y, double width,
                  const std::vector<LegendEntry>& entries);

}  // namespace tp::hosts
