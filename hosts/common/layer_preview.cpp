#include "layer_preview.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "layer_info.hpp"

namespace tp::hosts {

namespace {

constexpr double kSideWidth = 200, kFooter = 26;
constexpr double kMinContentHeight = 240;  // room for a readable colour bar and its label

// "64 x 48 cells of 1 m, 4 px per cell" and the like.
std::string geometryNote(const GridGeometry& g, PixelSize raster) {
  char buf[160];
  const double cells_per_px = double(g.nx()) / raster.width;
  if (cells_per_px > 1.0)
    std::snprintf(buf, sizeof buf, "%d × %d cells of %s m; 1 px ≈ %.2f cells (nearest cell)",
                  g.nx(), g.ny(), formatValue(g.resolution()).c_str(), cells_per_px);
  else
    std::snprintf(buf, sizeof buf, "%d × %d cells of %s m; %d px per cell", g.nx(), g.ny(),
                  formatValue(g.resolution()).c_str(), int(std::lround(1.0 / cells_per_px)));
  return buf;
}

std::string percent(std::size_t count, std::size_t total) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * double(count) / double(total));
  return buf;
}

struct Canvas {
  SurfacePtr surface;
  ContextPtr cr;
};

Canvas startPreview(const PreviewLayout& l, const std::string& title, const GridGeometry& g) {
  Canvas c{makeImageSurface(l.image.width, l.image.height), nullptr};
  c.cr = makeContext(c.surface.get());
  fillBackground(c.cr.get());
  setColour(c.cr.get(), kInk);
  drawFittedText(c.cr.get(), kPageMargin, kPageMargin + 17, title, l.image.width - 2 * kPageMargin,
                 17, true);
  setFont(c.cr.get(), 12);
  drawText(c.cr.get(), l.footer.x, l.footer.y + 16, geometryNote(g, l.raster));
  return c;
}

}  // namespace

PreviewLayout previewLayout(int nx, int ny) {
  PreviewLayout l;
  l.raster = rasterPixelSize(nx, ny);
  const double content = std::max<double>(l.raster.height, kMinContentHeight);
  l.raster_box = {kPageMargin, kPageMargin + kTitleHeight, double(l.raster.width),
                  double(l.raster.height)};
  l.side = {l.raster_box.x + l.raster.width + kPageMargin, l.raster_box.y, kSideWidth, content};
  l.footer = {kPageMargin, l.raster_box.y + content + 4, l.side.x + kSideWidth - kPageMargin,
              kFooter};
  l.image = {int(l.side.x + kSideWidth + kPageMargin), int(l.footer.y + kFooter + kPageMargin / 2)};
  return l;
}

void writeFloatPreview(const TerrainMap& map, const std::string& layer,
                       const std::filesystem::path& file) {
  const FloatLayer& values = map.floatLayer(layer);
  const PreviewLayout l = previewLayout(values.nx(), values.ny());
  Canvas c = startPreview(l, layer, map.geometry());
  const ValueRange range = finiteRange(values);
  SurfacePtr image = renderFloatRaster(values, l.raster, range);
  drawImage(c.cr.get(), image.get(), l.raster_box.x, l.raster_box.y);

  const auto unknown = std::count_if(values.data().begin(), values.data().end(),
                                     [](float v) { return std::isnan(v); });
  const auto infinite = std::count_if(values.data().begin(), values.data().end(),
                                      [](float v) { return std::isinf(v); });
  std::vector<LegendEntry> extra;
  if (unknown)
    extra.push_back({kUnknownColour, "unknown " + percent(unknown, values.data().size())});
  if (infinite)
    extra.push_back({kObstacleColour, "obstacle " + percent(infinite, values.data().size())});
  const double legend_h = 20.0 * double(extra.size());
  const Box bar{l.side.x, l.side.y, 18, l.side.h - legend_h - (extra.empty() ? 0 : 8)};
  drawColourBar(c.cr.get(), bar, range, layerInfo(layer).label(), BarOrientation::vertical);
  drawLegend(c.cr.get(), l.side.x, bar.y + bar.h + 8, l.side.w, extra);
  writePng(c.surface.get(), file);
}

void writeLabelPreview(const TerrainMap& map, const std::string& layer,
                       const std::filesystem::path& file) {
  const LabelLayer& labels = map.labelLayer(layer);
  const PreviewLayout l = previewLayout(labels.nx(), labels.ny());
  Canvas c = startPreview(l, layer + ": " + layerInfo(layer).meaning, map.geometry());
  SurfacePtr image = renderLabelRaster(labels, l.raster);
  drawImage(c.cr.get(), image.get(), l.raster_box.x, l.raster_box.y);

  std::vector<std::size_t> counts(labels.legend.size() + 1, 0);  // the last one: unknown
  for (std::int32_t v : labels.data())
    ++counts[v >= 0 && std::size_t(v) < labels.legend.size() ? std::size_t(v)
                                                             : labels.legend.size()];
  std::vector<LegendEntry> entries;
  const std::size_t total = labels.data().size();
  for (std::size_t i = 0; i < labels.legend.size(); ++i)
    entries.push_back(
        {categoryColour(int(i)), labels.legend[i] + "  " + percent(counts[i], total)});
  if (counts.back())
    entries.push_back({kUnknownColour, "unknown  " + percent(counts.back(), total)});
  drawLegend(c.cr.get(), l.side.x, l.side.y, l.side.w, entries);
  writePng(c.surface.get(), file);
}

}  // namespace tp::hosts
