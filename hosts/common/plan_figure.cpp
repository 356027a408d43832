#include "plan_figure.hpp"

#include <cmath>

#include "cairo_handles.hpp"
#include "colormap.hpp"
#include "layer_info.hpp"
#include "layer_preview.hpp"
#include "plot_parts.hpp"
#include "raster_png.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/motion/primitive_sampler.hpp"

namespace tp::hosts {

namespace {

constexpr Rgb kTree{1.0, 1.0, 1.0}, kPath{0.86, 0.1, 0.12}, kStart{0.1, 0.75, 0.25},
    kGoal{1.0, 0.55, 0.0}, kSuperseded{0.55, 0.8, 1.0}, kDriven{1.0, 1.0, 1.0};

// World metres to pixels of the raster box, north up.
struct WorldToPixels {
  Box box;
  Eigen::Vector2d origin, size;
  Eigen::Vector2d operator()(double x, double y) const {
    return {box.x + (x - origin.x()) / size.x() * box.w,
            box.y + (1.0 - (y - origin.y()) / size.y()) * box.h};
  }
};

void polyline(cairo_t* cr, const WorldToPixels& to_px, const Path& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector2d p = to_px(path[i].pose.x, path[i].pose.y);
    if (i == 0)
      cairo_move_to(cr, p.x(), p.y());
    else
      cairo_line_to(cr, p.x(), p.y());
  }
}

void drawTree(cairo_t* cr, const WorldToPixels& to_px, const std::vector<Primitive>& tree) {
  setColour(cr, kTree, 0.45);
  cairo_set_line_width(cr, 0.7);
  for (const Primitive& edge : tree) {
    polyline(cr, to_px, samplePrimitive(edge, 0.25));
    cairo_stroke(cr);
  }
}

// A disc with a heading tick, for the start and goal states.
void drawState(cairo_t* cr, const WorldToPixels& to_px, const Pose2& s, const Rgb& colour) {
  const Eigen::Vector2d p = to_px(s.x, s.y);
  setColour(cr, colour);
  cairo_arc(cr, p.x(), p.y(), 5.0, 0.0, 2.0 * M_PI);
  cairo_fill_preserve(cr);
  setColour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 2.0);
  cairo_move_to(cr, p.x(), p.y());
  cairo_line_to(cr, p.x() + 12.0 * std::cos(s.yaw), p.y() - 12.0 * std::sin(s.yaw));
  cairo_stroke(cr);
}

}  // namespace

void writePlanFigure(const TerrainMap& map, const PlanFigure& f,
                     const std::filesystem::path& file) {
  const GridGeometry& g = map.geometry();
  const PreviewLayout l = previewLayout(g.nx(), g.ny());
  SurfacePtr surface = makeImageSurface(l.image.width, l.image.height);
  ContextPtr context = makeContext(surface.get());
  cairo_t* cr = context.get();
  fillBackground(cr);
  setColour(cr, kInk);
  drawFittedText(cr, l.raster_box.x, l.raster_box.y - 13, f.title, l.image.width - 32, 17, true);
  const FloatLayer& cost = map.floatLayer(layers::kCTotal);
  const ValueRange range = finiteRange(cost);
  SurfacePtr raster = renderFloatRaster(cost, l.raster, range);
  drawImage(cr, raster.get(), l.raster_box.x, l.raster_box.y);
  if (map.hasFloatLayer(kLethalLayer)) {
    SurfacePtr mask = renderMask(map.floatLayer(kLethalLayer), l.raster);
    hatchThroughMask(cr, mask.get(), l.raster_box.x, l.raster_box.y);
  }
  const WorldToPixels to_px{l.raster_box, g.origin(), g.size()};
  cairo_save(cr);
  cairo_rectangle(cr, l.raster_box.x, l.raster_box.y, l.raster_box.w, l.raster_box.h);
  cairo_clip(cr);
  drawTree(cr, to_px, f.tree);
  const double dash[] = {4.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  setColour(cr, kSuperseded);
  cairo_set_line_width(cr, 1.5);
  for (const Path& p : f.superseded) {
    polyline(cr, to_px, p);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
  setColour(cr, kPath);
  cairo_set_line_width(cr, 2.5);
  polyline(cr, to_px, f.path);
  cairo_stroke(cr);
  setColour(cr, kDriven);
  cairo_set_line_width(cr, 1.2);
  polyline(cr, to_px, f.driven);
  cairo_stroke(cr);
  drawState(cr, to_px, f.start, kStart);
  drawState(cr, to_px, f.goal, kGoal);
  cairo_restore(cr);
  std::vector<LegendEntry> legend{{kPath, "path"}};
  if (!f.tree.empty())
    legend.push_back({{0.75, 0.75, 0.75}, "tree (" + std::to_string(f.tree.size()) + " edges)"});
  if (!f.superseded.empty())
    legend.push_back({kSuperseded, "replaced (" + std::to_string(f.superseded.size()) + ")"});
  if (!f.driven.empty()) legend.push_back({{0.85, 0.85, 0.85}, "driven"});
  legend.insert(legend.end(), {{kStart, "start"}, {kGoal, "goal"}, {{1, 1, 1}, "lethal", true}});
  const double legend_h = drawLegend(cr, l.side.x, l.side.y, l.side.w, legend);
  const Box bar{l.side.x, l.side.y + legend_h + 12, 18, l.side.h - legend_h - 12};
  drawColourBar(cr, bar, range, layerInfo(layers::kCTotal).label(), BarOrientation::vertical);
  setColour(cr, kInk);
  drawFittedText(cr, l.footer.x, l.footer.y + 16, f.caption, l.footer.w, 12);
  writePng(surface.get(), file);
}

}  // namespace tp::hosts
