#include "fusion_figure.hpp"

#include <algorithm>

#include "layer_info.hpp"

namespace tp::hosts {

namespace {

constexpr double kGap = 28, kFormula = 22, kPanelTitle = 24;
constexpr double kBarGap = 10, kBar = 14, kBarText = 40, kLegend = 66, kNote = 24;
constexpr int kPanelMaxSide = 560, kPanelMinWidth = 300;

struct Layout {
  PixelSize raster;
  double panel_w = 0;
  double panels_y = 0;
  PixelSize image;
};

Layout layoutFor(int nx, int ny) {
  Layout l;
  l.raster = rasterPixelSize(nx, ny, kPanelMaxSide);
  l.panel_w = std::max(l.raster.width, kPanelMinWidth);
  l.panels_y = kPageMargin + kTitleHeight + kFormula;
  const double h = l.panels_y + kPanelTitle + l.raster.height + kBarGap + kBar + kBarText +
                   kLegend + kNote + kPageMargin / 2;
  l.image = {int(2 * kPageMargin + 3 * l.panel_w + 2 * kGap), int(h)};
  return l;
}

void drawMissingPanel(cairo_t* cr, const Box& box, const std::string& layer) {
  setColour(cr, kUnknownColour, 0.35);
  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  cairo_fill(cr);
  setColour(cr, kInk);
  drawFittedText(cr, box.x + box.w / 2, box.y + box.h / 2,
                 "no layer '" + layer + "': no cost term writes it", box.w - 8, 13, false,
                 Align::centre);
}

// Draws one panel: its title, the raster, its colour bar. Returns false if the layer is missing.
bool drawPanel(cairo_t* cr, const TerrainMap& map, const std::string& layer,
               const std::string& title, const Layout& l, double x) {
  setColour(cr, kInk);
  drawFittedText(cr, x, l.panels_y + 16, title, l.panel_w, 15, true);
  const double img_x = x + (l.panel_w - l.raster.width) / 2, img_y = l.panels_y + kPanelTitle;
  if (!map.hasFloatLayer(layer)) {
    drawMissingPanel(cr, {img_x, img_y, double(l.raster.width), double(l.raster.height)}, layer);
    return false;
  }
  const FloatLayer& values = map.floatLayer(layer);
  const ValueRange range = finiteRange(values);
  SurfacePtr image = renderFloatRaster(values, l.raster, range);
  drawImage(cr, image.get(), img_x, img_y);
  const Box bar{x, img_y + l.raster.height + kBarGap, l.panel_w, kBar};
  drawColourBar(cr, bar, range, layerInfo(layer).label(), BarOrientation::horizontal);
  return true;
}

}  // namespace

PixelSize fusionFigureSize(int nx, int ny) { return layoutFor(nx, ny).image; }

void writeFusionFigure(const TerrainMap& map, const FusionFigure& f,
                       const std::filesystem::path& file) {
  const GridGeometry& g = map.geometry();
  const Layout l = layoutFor(g.nx(), g.ny());
  SurfacePtr surface = makeImageSurface(l.image.width, l.image.height);
  ContextPtr c = makeContext(surface.get());
  cairo_t* cr = c.get();
  fillBackground(cr);
  setColour(cr, kInk);
  drawFittedText(cr, kPageMargin, kPageMargin + 18,
                 "Cost map construction: soil and slope fuse into C_total",
                 l.image.width - 2 * kPageMargin, 18, true);
  drawFittedText(cr, kPageMargin, kPageMargin + kTitleHeight + 14, f.formula,
                 l.image.width - 2 * kPageMargin, 14);

  const double x0 = kPageMargin, dx = l.panel_w + kGap;
  drawPanel(cr, map, f.soil_layer, "(a) soil cost " + f.soil_layer, l, x0);
  drawPanel(cr, map, f.slope_layer, "(b) slope cost " + f.slope_layer, l, x0 + dx);
  const double x2 = x0 + 2 * dx;
  if (drawPanel(cr, map, f.total_layer, "(c) fused cost " + f.total_layer, l, x2) &&
      map.hasFloatLayer(f.lethal_layer)) {
    SurfacePtr mask = renderMask(map.floatLayer(f.lethal_layer), l.raster);
    hatchThroughMask(cr, mask.get(), x2 + (l.panel_w - l.raster.width) / 2,
                     l.panels_y + kPanelTitle);
  }
  const double legend_y = l.panels_y + kPanelTitle + l.raster.height + kBarGap + kBar + kBarText;
  drawLegend(cr, x2, legend_y, l.panel_w,
             {{kObstacleColour, "obstacle (C_total = +inf)"},
              {{1, 1, 1}, "lethal: C_total ≥ C_high or a term's hard limit", true},
              {kUnknownColour, "unknown"}});
  setColour(cr, kInk);
  drawFittedText(cr, kPageMargin, l.image.height - kPageMargin / 2 - 8, f.note,
                 l.image.width - 2 * kPageMargin, 12);
  writePng(surface.get(), file);
}

}  // namespace tp::hosts
